#!/usr/bin/python3
"""Validates every bundled spec against specs/schema/fiatlux-spec.schema.json, and checks that the
schema rejects what the loader rejects (so the two cannot drift apart silently)."""
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "specs/schema/fiatlux-spec.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

failures = 0
specs = sorted((root / "specs").glob("*.json")) + sorted((root / "tests/conventions").glob("*/spec.json"))
assert specs, "no specs found"
for path in specs:
    errors = list(validator.iter_errors(json.loads(path.read_text())))
    for e in errors:
        print(f"{path}: {'/'.join(map(str, e.path))}: {e.message}")
    failures += len(errors)

base = json.loads((root / "specs/cse167.json").read_text())
bad = [
    ("unknown top-level key", lambda s: s.update({"convention": {}})),
    ("wrong type", lambda s: s.update({"spec_version": "1"})),
    ("missing member", lambda s: s["lights"]["point"]["members"].pop("diffuse")),
    ("missing attenuation", lambda s: s["lights"]["point"]["members"].pop("attenuation")),
    ("quadratic law without its coefficients", lambda s: s["conventions"].update({"attenuation": "quadratic"})),
    ("smooth cone without outer_cutoff", lambda s: s["conventions"].update({"cone": "smooth"})),
    ("global ambient without its uniform", lambda s: s["conventions"].update({"ambient": "global"})),
    ("missing eye in world space", lambda s: s["transforms"].pop("eye")),
    ("unknown convention value", lambda s: s["conventions"].update({"specular": "cook_torrance"})),
    ("bad GLSL type", lambda s: s["transforms"]["eye"].update({"type": "vec33"})),
    ("member type the model cannot use", lambda s: s["material"]["members"]["shininess"].update({"type": "vec3"})),
    ("a light colour as a texture", lambda s: s["lights"]["point"]["members"]["diffuse"].update({"type": "sampler2D"})),
    ("a vertex input outside the model without its value", lambda s: s["attributes"].update({"color": {"name": "aColor", "type": "vec3"}})),
    ("a component of a float", lambda s: s["lights"]["point"]["members"]["attenuation"].update({"component": 1})),
    ("unknown variant", lambda s: s["accepted_variants"].append("reflect_by_foot")),
    ("unknown scoring", lambda s: s.update({"scoring": "per_student"})),
    ("unknown partial credit", lambda s: s.update({"partial": "pixels"})),
    ("rounding without partial credit", lambda s: s.update({"partial_round_to": 0.5})),
    ("zero rounding step", lambda s: s.update({"partial": "samples", "partial_round_to": 0})),
    ("unknown rounding", lambda s: s.update({"partial": "samples", "partial_rounding": "sideways"})),
    ("scale on a position", lambda s: s["lights"]["point"]["members"]["position"].update({"scale": 2})),
    ("zero scale", lambda s: s["material"]["members"]["diffuse"].update({"scale": 0})),
    ("times not an identifier", lambda s: s["material"]["members"]["diffuse"].update({"times": "2x"})),
    ("constant position", lambda s: s["lights"]["point"]["members"].update({"position": {"constant": 1}})),
    ("constant with a name", lambda s: s["material"]["members"].update({"shininess": {"constant": 32, "name": "s"}})),
    ("zero constant shininess", lambda s: s["material"]["members"].update({"shininess": {"constant": 0}})),
    ("constant colour of two numbers", lambda s: s["material"]["members"].update({"specular": {"constant": [1, 2]}})),
    ("fit on a colour constant", lambda s: s["material"]["members"].update({"specular": {"constant": 1, "fit": True}})),
    ("set value a string", lambda s: s.update({"set": {"mode": "phong"}})),
    ("set name not an identifier", lambda s: s.update({"set": {"2x": 1}})),
    ("set value of five numbers", lambda s: s.update({"set": {"v": [1, 2, 3, 4, 5]}})),
    ("no way to clip space", lambda s: s["transforms"].pop("projection")),
    ("world-space lighting without the model matrix",
     lambda s: s["transforms"].update({"mvp": s["transforms"].pop("model")})),
    ("a mat3 model matrix", lambda s: s["transforms"]["model"].update({"type": "mat3"})),
    ("a vec3 normal matrix", lambda s: s["transforms"].update({"normal_matrix": {"name": "n", "type": "vec3"}})),
    ("fixed-function light past GL_LIGHT7", lambda s: s["lights"]["point"].update({"name": "gl_LightSource[8]"})),
    ("highp term that is no term", lambda s: s.update({"highp_terms": ["shine"]})),
]
def flat(s):
    s["material"].pop("name")
    s["lights"]["directional"].pop("name")
    s["lights"]["directional"]["members"] = {
        "direction": {"name": "lightDir", "type": "vec3"},
        "ambient": {"name": "lightColor", "type": "vec3", "scale": 0.1, "times": "intensity"},
        "diffuse": {"name": "lightColor", "type": "vec3", "times": "intensity"},
        "specular": {"constant": [0.5, 0.5, 0.5]}}
    s["material"]["members"].update({"shininess": {"constant": 32, "fit": True}})
    s["lights"]["point"]["members"].update({"attenuation": {"constant": 1}})
    s.update({"set": {"mode": 3, "useTexture": False, "tint": [1, 1, 1]}})
    s["scenes"]["part1"]["set"] = {"mode": 1}


def mvp(s):
    s["transforms"] = {"model": {"name": "uModel", "type": "mat4"}, "mvp": {"name": "uMVP", "type": "mat4"},
                       "normal_matrix": {"name": "uNormal", "type": "mat3"}, "eye": {"name": "eye", "type": "vec3"}}


def modelview(s):
    s["transforms"] = {"modelview": {"name": "mv", "type": "mat4"}, "projection": {"name": "p", "type": "mat4"},
                       "view_normal_matrix": {"name": "nm", "type": "mat4"}}
    s["conventions"]["light_space"] = "view"


good = [
    ("model, MVP and a normal matrix", mvp),
    ("modelview and projection, lit in view space", modelview),
    ("flat uniforms, shared colours, constants and fixed uniforms", flat),
    ("per term scoring", lambda s: s.update({"scoring": "per_term"})),
    ("a term required at highp", lambda s: s.update({"highp_terms": ["specular", "spot"]})),
    ("a fixed-function light's instance name", lambda s: s["lights"]["spot"].update({"name": "gl_LightSource[1]"})),
    ("partial credit rounded", lambda s: s.update({"partial": "samples", "partial_round_to": 0.5,
                                                   "partial_rounding": "nearest"})),
]
# A light's own conventions (specs/README.md, "Laws per light"); the loader's side is
# tests/unit/spec/spec_loader_test.cc, LightConventionsAgreeWithTheSchema.
def own(kind, conventions):
    return lambda s: s["lights"][kind].update({"conventions": conventions})


def spot_without_attenuation(s):
    s["lights"]["spot"]["members"].pop("attenuation")
    s["lights"]["spot"]["members"]["outer_cutoff"] = {"name": "outer", "type": "float"}
    s["lights"]["spot"]["conventions"] = {"attenuation": "none", "cone": "smooth", "cutoff_units": "cosine"}


def point_quadratic(s):
    s["lights"]["point"]["members"].pop("attenuation")
    for k in ("constant", "linear", "quadratic"):
        s["lights"]["point"]["members"][k] = {"name": k, "type": "float"}
    s["lights"]["point"]["conventions"] = {"attenuation": "quadratic", "ambient_attenuated": True}


bad += [
    ("spec-wide key in a light's own conventions", own("point", {"specular": "blinn_phong"})),
    ("cone key in a point light's own conventions", own("point", {"cone": "smooth"})),
    ("directional light's own conventions", own("directional", {"attenuation": "none"})),
    ("light whose own law is none keeping its attenuation member", own("point", {"attenuation": "none"})),
    ("light whose own quadratic law lacks its coefficients", own("point", {"attenuation": "quadratic"})),
    ("spot whose own smooth cone lacks outer_cutoff", own("spot", {"cone": "smooth"})),
    ("spec-wide none law with attenuation members", lambda s: s["conventions"].update({"attenuation": "none"})),
]
good += [
    ("a spot without attenuation and its own smooth cone", spot_without_attenuation),
    ("a point light with its own quadratic law", point_quadratic),
]
for what, edit in good:
    spec = json.loads(json.dumps(base))
    edit(spec)
    for e in validator.iter_errors(spec):
        print(f"schema rejects a spec with {what}: {e.message}")
        failures += 1
for what, edit in bad:
    spec = json.loads(json.dumps(base))
    edit(spec)
    if validator.is_valid(spec):
        print(f"schema accepts a spec with a {what}")
        failures += 1

print(f"{len(specs)} specs checked, {len(bad)} bad specs rejected: {failures} failed")
sys.exit(1 if failures else 0)
