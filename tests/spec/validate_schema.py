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
specs = sorted((root / "specs").glob("*.json"))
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
    ("member type the model cannot use", lambda s: s["material"]["members"]["shininess"].update({"type": "int"})),
    ("unknown variant", lambda s: s["accepted_variants"].append("reflect_by_foot")),
    ("unknown scoring", lambda s: s.update({"scoring": "per_student"})),
    ("unknown partial credit", lambda s: s.update({"partial": "pixels"})),
    ("rounding without partial credit", lambda s: s.update({"partial_round_to": 0.5})),
    ("zero rounding step", lambda s: s.update({"partial": "samples", "partial_round_to": 0})),
    ("unknown rounding", lambda s: s.update({"partial": "samples", "partial_rounding": "sideways"})),
]
good = [
    ("per term scoring", lambda s: s.update({"scoring": "per_term"})),
    ("partial credit rounded", lambda s: s.update({"partial": "samples", "partial_round_to": 0.5,
                                                   "partial_rounding": "nearest"})),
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
