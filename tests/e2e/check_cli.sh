#!/usr/bin/env bash
# fiatlux check from the command line: exit codes, the text summary, the JSON shape.
set -u
bin=$1 src=$2
source "$src/tests/e2e/expect.sh"
ref="$src/shaders/reference"
mut="$src/tests/mutants"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

if ! "$bin" check "$ref/shader.vert" "$ref/shader.frag" >"$tmp/probe.txt" 2>&1 && grep -q "needs a GL driver" "$tmp/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
expect 0 " terms pass, 0 fail" -- "$bin" check "$ref/shader.vert" "$ref/shader.frag"
expect 0 " terms pass, 0 fail" -- "$bin" check --backend osmesa "$ref/shader.vert" "$ref/shader.frag"
expect 1 "mistake diffuse_unclamped" -- "$bin" check "$mut/diffuse_unclamped/shader.vert" "$mut/diffuse_unclamped/shader.frag"
expect 1 "your light falls off as d^-1.00, the model says d^-2" -- \
  "$bin" check "$mut/attenuation_linear/shader.vert" "$mut/attenuation_linear/shader.frag"
# GLSL ES in an OpenGL ES context, legacy GLSL in a compatibility one, as the spec's versions say;
# shaders read where web courses keep them. OSMesa has no ES: the check's error, never a fail.
es="$src/tests/conventions/glsl_es"
expect 0 "(egl, OpenGL ES 3." -- "$bin" check --quality quick --spec "$es/spec.json" --extract js "$src/tests/combined/webgl2.js"
expect 0 " terms pass, 0 fail" -- "$bin" check --quality quick --spec "$es/spec.json" --extract html "$src/tests/combined/webgl1.html"
expect 3 "OSMesa gives no OpenGL ES context" -- "$bin" check --quality quick --backend osmesa --spec "$es/spec.json" "$es/correct_300es/shader.vert" "$es/correct_300es/shader.frag"
expect 0 "(Compatibility Profile)" -- "$bin" check --quality quick --spec "$src/tests/conventions/legacy/spec.json" "$src/tests/conventions/legacy/correct_120/shader.vert" "$src/tests/conventions/legacy/correct_120/shader.frag"
expect 0 " terms pass, 0 fail" -- "$bin" check --quality quick "$src/tests/combined/ifdef_stages.glsl"
# Lint findings are reported, but only the output decides: the slides' pair is rendered and fails
# because the driver rejects it, not because of the lint.
expect 1 "[varying-bool]" -- "$bin" check "$src/shaders/examples/seed-slides/shader.vert" "$src/shaders/examples/seed-slides/shader.frag"
# GLSL 4.60 on a driver that stops at 4.50: compiled at 4.50 when nothing newer is used (a note),
# the check's error (exit 3, never a fail) when the shaders need 4.60.
v460="$mut/correct_version_460_inverse_view"
expect 0 "so they were compiled as #version 450" -- "$bin" check "$v460/shader.vert" "$v460/shader.frag"
sed 's/vWorldPos = w.xyz;/vWorldPos = w.xyz + vec3(0.0 * float(gl_BaseInstance));/' "$v460/shader.vert" >"$tmp/base_instance.vert"
grep -q gl_BaseInstance "$tmp/base_instance.vert" || { echo "FAIL: the 4.60 edit did not apply"; fails=$((fails + 1)); }
if "$bin" check "$tmp/base_instance.vert" "$v460/shader.frag" 2>&1 | grep -q "so they were compiled as"; then
  echo "FAIL: a 4.60-only built-in was compiled at 4.50"; fails=$((fails + 1))
else
  expect 3 "supports GLSL up to 450" -- "$bin" check "$tmp/base_instance.vert" "$v460/shader.frag"
fi
# A uniform the shaders never declare is a warning, linked from the failing term it may explain:
# a world-space shader without an eye uniform that takes v from the origin fails specular.
sed -e 's/^uniform vec3 eye;//' -e 's/normalize(eye - fragPos)/normalize(-fragPos)/' "$ref/shader.frag" >"$tmp/no_eye.frag"
"$bin" check --json "$tmp/no_eye.json" "$ref/shader.vert" "$tmp/no_eye.frag" >/dev/null
/usr/bin/python3 - "$tmp/no_eye.json" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: lint warning linked to the failing term"; fails=$((fails + 1)); }
import json, sys
d = json.load(open(sys.argv[1]))
assert d["verdict"] == "fail", d["verdict"]
lint = d["lint"]["diagnostics"]
assert d["lint"]["errors"] == 0, lint
spec = next(t for t in d["terms"] if t["id"] == "specular")
assert spec["status"] == "fail"
refs = [lint[i] for i in spec.get("lint_refs", [])]
assert any(r["rule"] == "uniform-missing" and "'vec3 eye'" in r["message"] for r in refs), refs
assert any("may be explained by warning uniform-missing" in n for n in spec["notes"]), spec["notes"]
diffuse = next(t for t in d["terms"] if t["id"] == "diffuse")
assert diffuse["status"] == "pass" and "lint_refs" not in diffuse, diffuse
PY
expect 2 "" -- "$bin" check --backend vulkan "$ref/shader.vert" "$ref/shader.frag"
expect 2 "cannot read fragment shader" -- "$bin" check "$ref/shader.vert" "$tmp/none.frag"

"$bin" check --json "$tmp/r.json" "$mut/blinn_phong/shader.vert" "$mut/blinn_phong/shader.frag" >/dev/null
/usr/bin/python3 - "$tmp/r.json" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: check JSON"; fails=$((fails + 1)); }
import json, sys
d = json.load(open(sys.argv[1]))
assert d["verdict"] == "fail", d["verdict"]
assert set(d) >= {"verdict", "lint", "terms", "mistakes", "notes", "renderer", "timings"}
assert "blinn_phong" in d["mistakes"], d["mistakes"]
spec = next(t for t in d["terms"] if t["id"] == "specular")
assert spec["status"] == "fail" and spec["failed"] > 0
for key in ("samples", "failed", "undecidable", "max_abs_error", "worst", "diagnosis"):
    assert key in spec, key
assert spec["diagnosis"]["mistake"] == "blinn_phong"
assert len(spec["worst"]["expected"]) == 3
assert d["renderer"]["renderer"], d["renderer"]
PY
"$bin" check --json - "$ref/shader.vert" "$ref/shader.frag" >"$tmp/p.json"
/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["verdict"]=="pass" and d["mistakes"]==[]' "$tmp/p.json" \
  && passes=$((passes + 1)) || { echo "FAIL: --json -"; fails=$((fails + 1)); }
# Scenes: the part-1 solution passes part 1 and is told what part 2 needs.
# --serial: everything on one thread, the same terms and numbers (timings aside).
for pair in "$ref" "$mut/attenuation_linear"; do
  "$bin" check --json "$tmp/two.json" "$pair/shader.vert" "$pair/shader.frag" >/dev/null
  "$bin" check --serial --json "$tmp/one.json" "$pair/shader.vert" "$pair/shader.frag" >/dev/null
  /usr/bin/python3 - "$tmp/one.json" "$tmp/two.json" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: --serial differs ($pair)"; fails=$((fails + 1)); }
import json, sys
one, two = (json.load(open(f)) for f in sys.argv[1:3])
for d in (one, two):
    d.pop("timings"); d.pop("cost", None)
assert one["terms"], "no terms"
assert one == two, [k for k in one if one[k] != two.get(k)]
PY
done
# An output that is 0, NaN or one colour everywhere is said first, in one sentence, for every term.
sed 's/color = vec4(result, 1.0);/color = vec4(0.0 * result, 1.0);/' "$ref/shader.frag" >"$tmp/zero.frag"
expect 1 "your output is 0 everywhere" -- "$bin" check "$ref/shader.vert" "$tmp/zero.frag"
sed 's/color = vec4(result, 1.0);/color = vec4(result * sqrt(-1.0 - material.shininess), 1.0);/' "$ref/shader.frag" >"$tmp/nan.frag"
expect 1 "your shader writes NaN (or infinity) everywhere" -- "$bin" check "$ref/shader.vert" "$tmp/nan.frag"
sed 's/color = vec4(result, 1.0);/color = vec4(1.0, 0.0, 1.0, 1.0);/' "$ref/shader.frag" >"$tmp/magenta.frag"
expect 1 "your output is the same colour everywhere" -- "$bin" check "$ref/shader.vert" "$tmp/magenta.frag"
# The diagnosis is bounded by work, not time: the same JSON alone and beside a busy machine.
una="$mut/ambient_uses_kd"
"$bin" check --json "$tmp/alone.json" "$una/shader.vert" "$una/shader.frag" >/dev/null
busy=()
for _ in 1 2 3 4; do (while :; do :; done) & busy+=($!); done
"$bin" check --json "$tmp/loaded.json" "$una/shader.vert" "$una/shader.frag" >/dev/null
kill "${busy[@]}" 2>/dev/null; wait "${busy[@]}" 2>/dev/null
/usr/bin/python3 - "$tmp/alone.json" "$tmp/loaded.json" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: the diagnosis depends on the load"; fails=$((fails + 1)); }
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    d.pop("timings"); d.pop("cost", None)
assert a["verdict"] == "fail"
assert any(t.get("diagnosis") for t in a["terms"]), "no diagnosis to compare"
assert a == b, [k for k in a if a[k] != b.get(k)]
PY
p1="$src/shaders/reference-part1"
expect 0 "scene: part1" -- "$bin" check --scene part1 "$p1/shader.vert" "$p1/shader.frag"
expect 1 "scene 'part2' provides uniform struct 'pointLight'" -- "$bin" check --scene part2 "$p1/shader.vert" "$p1/shader.frag"
expect 2 "no scene 'final'" -- "$bin" check --scene final "$p1/shader.vert" "$p1/shader.frag"
finish
