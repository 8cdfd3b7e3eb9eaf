#!/usr/bin/env bash
# `grade` on a WebGL class: each submission one JavaScript module holding both shaders (the spec's
# "files": {"both": "main.js", "extract": "js"}), GLSL ES 3.00 in an OpenGL ES context. The
# correct module passes with every point; the one dividing by c·d fails attenuation, named, with
# the finding at the module's own line; a submission without the file is that student's error.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work/class/good" "$work/class/linear" "$work/class/empty"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
/usr/bin/python3 - "$src/tests/conventions/glsl_es/spec.json" "$work/spec.json" <<'PY'
import json, sys
spec = json.load(open(sys.argv[1]))
spec["files"] = {"both": "main.js", "extract": "js"}
json.dump(spec, open(sys.argv[2], "w"), indent=2)
PY
cp "$src/tests/combined/webgl2.js" "$work/class/good/main.js"
sed 's|/ (pointLight.attenuation \* d \* d);|/ (pointLight.attenuation * d);|' "$src/tests/combined/webgl2.js" >"$work/class/linear/main.js"
cmp -s "$work/class/good/main.js" "$work/class/linear/main.js" && { echo "FAIL: the mutant edit did not apply"; exit 1; }
"$bin" grade --spec "$work/spec.json" --submissions "$work/class" --out "$work/out" --quality quick --jobs 2 --quiet || true
/usr/bin/python3 - "$work/out" <<'PY'
import json, sys
out = sys.argv[1]
rows = {r["name"]: r for r in json.load(open(out + "/summary.json"))["students"]}
good, linear, empty = rows["good"], rows["linear"], rows["empty"]
assert good["verdict"] == "pass" and good["score"] == good["max_score"], good
assert linear["verdict"] == "fail", linear
report = json.load(open(out + "/linear/report.json"))
text = json.dumps(report)
assert "attenuation_linear" in text, "the mistake is not named"
assert "OpenGL ES" in text, "not rendered in an OpenGL ES context"
assert empty["verdict"] == "error", empty
print("grade_web: pass / fail (attenuation_linear) / error as expected")
PY
