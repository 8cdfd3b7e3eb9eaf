#!/usr/bin/env bash
# fiatlux spec init --from: drafts a spec from each bundled reference solution, then checks that
# solution under the draft; the draft's names must be the bundled spec's.
set -u
bin=$1 src=$2
source "$src/tests/e2e/expect.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
ref="$src/shaders/reference"
lo="$src/shaders/learnopengl"
conv="$src/tests/conventions"

# semantic -> name of every uniform and attribute in two specs, and the schema, compared in Python.
same_names() {
  /usr/bin/python3 - "$1" "$2" "$src/specs/schema/fiatlux-spec.schema.json" <<'PY'
import json, sys
import jsonschema
def names(s):
    out = {}
    for sec in ("attributes", "transforms"):
        for k, v in s[sec].items():
            out[f"{sec}.{k}"] = (v["name"], v["type"], v.get("location"))
    out["material"] = s["material"].get("name")
    for k, v in s["material"]["members"].items():
        out[f"material.{k}"] = (v.get("name"), v.get("type"), v.get("constant"))
    for kind, l in s["lights"].items():
        out[f"lights.{kind}"] = (l.get("name"), json.dumps(l.get("array")))
        for k, v in l["members"].items():
            out[f"lights.{kind}.{k}"] = (v.get("name"), v.get("type"), v.get("constant"))
    return out
draft, bundled = (json.load(open(p)) for p in sys.argv[1:3])
jsonschema.Draft202012Validator(json.load(open(sys.argv[3]))).validate(draft)
a, b = names(draft), names(bundled)
for k in sorted(set(a) | set(b)):
    if a.get(k) != b.get(k):
        print(f"  {k}: drafted {a.get(k)}, bundled {b.get(k)}")
assert a == b, "the drafted names differ from the bundled spec's"
assert list(draft)[:4] == ["spec_version", "name", "description", "glsl"], list(draft)
PY
}
names_ok() {
  if same_names "$1" "$2"; then passes=$((passes + 1)); else echo "FAIL: names of $1 vs $2"; fails=$((fails + 1)); fi
}

gl=1
if ! "$bin" check "$ref/shader.vert" "$ref/shader.frag" >"$tmp/probe.txt" 2>&1 && grep -q "needs a GL driver" "$tmp/probe.txt"; then
  echo "NOTE: no GL driver on this machine: the checks under the drafts are skipped"; gl=0
fi

# The drafts alone (no GL needed).
expect 0 "drafted $tmp/cse167.json" -- "$bin" spec init --no-check --from "$ref/shader.vert" "$ref/shader.frag" --like cse167 --out "$tmp/cse167.json"
names_ok "$tmp/cse167.json" "$src/specs/cse167.json"
expect 0 "guess: conventions.ambient_attenuated" -- "$bin" spec init --no-check --from "$lo/shader.vert" "$lo/shader.frag" --out "$tmp/lo-inferred.json"
names_ok "$tmp/lo-inferred.json" "$src/specs/learnopengl.json"
expect 0 "" -- "$bin" spec init --no-check --from "$lo/shader.vert" "$lo/shader.frag" --like learnopengl --out "$tmp/lo.json"
names_ok "$tmp/lo.json" "$src/specs/learnopengl.json"
/usr/bin/python3 - "$tmp/lo-inferred.json" "$src/specs/learnopengl.json" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: inferred conventions"; fails=$((fails + 1)); }
import json, sys
d, b = (json.load(open(p)) for p in sys.argv[1:3])
for k in ("directional_dir", "cutoff_units", "cone", "attenuation", "ambient_attenuated", "ambient_cut_by_cone", "specular"):
    assert d["conventions"][k] == b["conventions"][k], (k, d["conventions"][k], b["conventions"][k])
PY
# Default output is stdout, the spec alone.
"$bin" spec init --no-check --from "$ref/shader.vert" "$ref/shader.frag" --like cse167 2>/dev/null >"$tmp/stdout.json"
/usr/bin/python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["material"]["name"] == "material"' "$tmp/stdout.json" \
  && passes=$((passes + 1)) || { echo "FAIL: spec on stdout"; fails=$((fails + 1)); }

# Then the check of the same solution under each draft, by spec init itself and by fiatlux check.
if [[ $gl -eq 1 ]]; then
  expect 0 "check: pass" -- "$bin" spec init --from "$ref/shader.vert" "$ref/shader.frag" --like cse167 --out "$tmp/c2.json"
  expect 0 " terms pass, 0 fail" -- "$bin" check --spec "$tmp/cse167.json" "$ref/shader.vert" "$ref/shader.frag"
  expect 0 "check: pass" -- "$bin" spec init --from "$lo/shader.vert" "$lo/shader.frag" --out "$tmp/l2.json"
  expect 0 " terms pass, 0 fail" -- "$bin" check --spec "$tmp/lo-inferred.json" "$lo/shader.vert" "$lo/shader.frag"
  expect 0 " terms pass, 0 fail" -- "$bin" check --spec "$tmp/lo.json" "$lo/shader.vert" "$lo/shader.frag"
  # A solution whose law no name tells (1/(c d) with one attenuation member): the draft's guess
  # (1/(c d^2)) fails the check, which then settles the law the solution uses.
  expect 0 'conventions.attenuation = "inverse_c_d", not "inverse_c_d2"' -- "$bin" spec init --from "$conv/inverse_c_d/correct/shader.vert" "$conv/inverse_c_d/correct/shader.frag" --out "$tmp/m.json"
  # Legacy GLSL's built-ins and GLSL ES: the draft names gl_Vertex, gl_ModelViewMatrix, ... and
  # the versions and profile of the shader's own family.
  for c in legacy/correct_120 legacy/correct_110_ftransform glsl_es/correct_100 glsl_es/correct_300es; do
    expect 0 "check: pass" -- "$bin" spec init --from "$conv/$c/shader.vert" "$conv/$c/shader.frag" --out "$tmp/family.json"
  done
  expect 0 "attributes.position is the built-in gl_Vertex" -- "$bin" spec init --no-check --from "$conv/legacy/correct_110_ftransform/shader.vert" "$conv/legacy/correct_110_ftransform/shader.frag" --out "$tmp/family.json"
  /usr/bin/python3 -c 'import json,sys; g=json.load(open(sys.argv[1]))["glsl"]; assert g == {"versions": [110, 120, 130]}, g' "$tmp/family.json" \
    && passes=$((passes + 1)) || { echo "FAIL: legacy versions"; fails=$((fails + 1)); }
  # LearnOpenGL's basic lighting: one object colour, one light colour with ambient and specular
  # strengths, the shininess hard-coded, no attenuation (the corpus spec writes the same as the
  # quadratic law's 1, 0, 0).
  expect 0 "check: pass" -- "$bin" spec init --from "$conv/constants/correct/shader.vert" "$conv/constants/correct/shader.frag" --out "$tmp/basic.json"
  expect 0 "lights.point.ambient is 0.1 × 'lightColor'" -- "$bin" spec init --from "$conv/constants/correct/shader.vert" "$conv/constants/correct/shader.frag" --out "$tmp/basic.json"
  # A solution no convention explains (the diffuse term unclamped): the check fails and says which
  # terms.
  expect 1 "check: FAIL: under the draft the solution fails" -- "$bin" spec init --from "$src/tests/mutants/diffuse_unclamped/shader.vert" "$src/tests/mutants/diffuse_unclamped/shader.frag" --out "$tmp/m.json"
  expect 1 "diffuse (mistake diffuse_unclamped)" -- "$bin" spec init --from "$src/tests/mutants/diffuse_unclamped/shader.vert" "$src/tests/mutants/diffuse_unclamped/shader.frag" --out "$tmp/m.json"
fi

# Every course's interface (tests/conventions): material maps and samplers outside the model,
# vec4s, int flags and a vec3 of coefficients, the transforms' products, lighting in view space.
# Each draft names what the corpus spec names and the solution passes under it; where the text
# misleads a convention, the check settles it and says so.
for c in textures vec4_components transforms transforms_view flat flat_arrays shared_color fixed_uniforms uniform_block light_type constant_shininess view_space inverse_c_d; do
  expect 0 "drafted $tmp/$c.json" -- "$bin" spec init --no-check --from "$conv/$c/correct/shader.vert" "$conv/$c/correct/shader.frag" --out "$tmp/$c.json"
  names_ok "$tmp/$c.json" "$conv/$c/spec.json"
  if [[ $gl -eq 1 ]]; then
    expect 0 "check: pass" -- "$bin" spec init --from "$conv/$c/correct/shader.vert" "$conv/$c/correct/shader.frag" --out "$tmp/$c-checked.json"
  fi
done
expect 0 "guess: attributes.texcoord is 'aTexCoords'" -- "$bin" spec init --no-check --from "$conv/textures/correct/shader.vert" "$conv/textures/correct/shader.frag" --out "$tmp/t.json"
expect 0 "guess: set.shadowMap = 1" -- "$bin" spec init --no-check --from "$conv/textures/correct/shader.vert" "$conv/textures/correct/shader.frag" --out "$tmp/t.json"
expect 0 "holds (constant, linear, quadratic) in x, y, z" -- "$bin" spec init --no-check --from "$conv/vec4_components/correct/shader.vert" "$conv/vec4_components/correct/shader.frag" --out "$tmp/v.json"
expect 0 "guess: material: flat, as plain uniforms" -- "$bin" spec init --no-check --from "$conv/flat_arrays/correct/shader.vert" "$conv/flat_arrays/correct/shader.frag" --out "$tmp/f.json"
if [[ $gl -eq 1 ]]; then
  # One struct of every kind, its kinds numbered 2, 0, 1: the check finds which value is which.
  lt="$conv/light_type/correct_switch"
  sed -e 's/#define DIRECTIONAL 0/#define DIRECTIONAL 2/' -e 's/#define POINT 1/#define POINT 0/' -e 's/#define SPOT 2/#define SPOT 1/' "$lt/shader.frag" >"$tmp/typed.frag"
  expect 0 "guess: lights.directional: its selector value is 2" -- "$bin" spec init --from "$lt/shader.vert" "$tmp/typed.frag" --out "$tmp/typed.json"
  expect 0 "check: pass" -- "$bin" spec init --from "$lt/shader.vert" "$tmp/typed.frag" --out "$tmp/typed.json"
  # A mode switch and a toggle outside the model: the check finds the values the lighting needs.
  expect 0 "guess: set.mode = 3" -- "$bin" spec init --from "$conv/fixed_uniforms/correct/shader.vert" "$conv/fixed_uniforms/correct/shader.frag" --out "$tmp/fx.json"
  expect 0 "conventions.ambient_attenuated = false, not true: the solution fails under the text's reading and passes under this one (checked)" -- "$bin" spec init --from "$conv/vec4_components/correct/shader.vert" "$conv/vec4_components/correct/shader.frag" --out "$tmp/v2.json"
fi

# What cannot be mapped: exit 1, each missing entry named; the draft is still written.
cat >"$tmp/mvp.vert" <<'G'
#version 330 core
layout(location = 0) in vec3 vin;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(vin, 1.0); }
G
cat >"$tmp/mvp.frag" <<'G'
#version 330 core
uniform vec3 tint;
out vec4 c;
void main() { c = vec4(tint, 1.0); }
G
expect 1 "missing: transforms.eye" -- "$bin" spec init --from "$tmp/mvp.vert" "$tmp/mvp.frag" --out "$tmp/mvp.json"
/usr/bin/python3 -c 'import json,sys; t=json.load(open(sys.argv[1]))["transforms"]; assert t["mvp"]["name"] == "mvp" and "model" not in t, t' "$tmp/mvp.json" \
  && passes=$((passes + 1)) || { echo "FAIL: the mvp product is not drafted"; fails=$((fails + 1)); }
expect 1 "missing: lights:" -- "$bin" spec init --from "$tmp/mvp.vert" "$tmp/mvp.frag" --out "$tmp/mvp.json"
[[ -s $tmp/mvp.json ]] && passes=$((passes + 1)) || { echo "FAIL: no partial draft written"; fails=$((fails + 1)); }
expect 1 "missing: lights.point.attenuation" -- "$bin" spec init --from "$lo/shader.vert" "$lo/shader.frag" --like cse167 --out "$tmp/wrong.json"

# Bad input: exit 2, the file and position named.
expect 2 "cannot read vertex shader" -- "$bin" spec init --from "$tmp/none.vert" "$ref/shader.frag"
printf '#version 330 core\nout vec4 c;\nvoid main() { c = vec4(undeclared, 1.0); }\n' >"$tmp/bad.frag"
expect 2 "bad.frag:3:" -- "$bin" spec init --from "$ref/shader.vert" "$tmp/bad.frag"
expect 2 "" -- "$bin" spec init --from "$ref/shader.vert"
expect 2 "" -- "$bin" spec init --from "$ref/shader.vert" "$ref/shader.frag" --like phong101
finish
