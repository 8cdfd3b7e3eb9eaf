#!/usr/bin/env bash
# autograder/gradescope/run_autograder against temporary folders laid out like Gradescope's
# /autograder (FIATLUX_AUTOGRADER_ROOT): a failing pair, a correct pair inside a folder, a pair that
# hangs, an empty upload. Each gets a results.json in Gradescope's format.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
export FIATLUX_BIN=$bin FIATLUX_TIMEOUT=3
layout() {  # layout NAME FROM [SUBFOLDER]: /autograder with FROM's pair in submission/[SUBFOLDER]
  local r=$work/$1
  mkdir -p "$r/submission/${3:-}" "$r/results" "$r/source"
  [[ -n $2 ]] && cp "$2"/shader.vert "$2"/shader.frag "$r/submission/${3:-}"
  echo "$r"
}
run() { FIATLUX_AUTOGRADER_ROOT=$1 "$src/autograder/gradescope/run_autograder" >"$1/log.txt" 2>&1; }
check() {  # check ROOT PYTHON-CONDITION (d: results.json, full: its total)
  /usr/bin/python3 - "$1/results/results.json" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert isinstance(d["score"], (int, float)) and isinstance(d["tests"], list), d
for t in d["tests"]:
    assert {"name", "score", "max_score"} <= set(t), t
full = sum(t["max_score"] for t in d["tests"])
assert eval(sys.argv[2]), (sys.argv[2], d["score"], full, d.get("output", "")[:300])
print("ok:", sys.argv[1].split("/")[-3], d["score"], "of", full)
PY
}
r=$(layout failing "$src/tests/mutants/blinn_phong"); run "$r"
check "$r" 'full > 0 and 0 < d["score"] < full and "blinn_phong" in json.dumps(d)'
[[ -f $r/results/fiatlux-report.json ]] || { echo "FAIL: no fiatlux-report.json"; exit 1; }
r=$(layout nested "$src/shaders/reference" hw3/shaders); run "$r"
check "$r" 'full > 0 and d["score"] == full'
r=$(layout hanging "$src/tests/grade/hostile/infinite_loop"); run "$r"
check "$r" 'd["score"] == 0 and full > 0 and "did not finish drawing within the 3 s limit" in json.dumps(d)'
r=$(layout empty ""); run "$r"
check "$r" 'd["score"] == 0 and "cannot read" in json.dumps(d)'
# A link in the upload is refused and nothing it points at is read: a symbolic link to a grader-side
# secret, and (on one file system) a hard link to a file outside the upload.
printf 'SECRET-TOKEN-do-not-show\n' > "$work/secret.txt"
r=$(layout symlink "$src/shaders/reference"); ln -sf "$work/secret.txt" "$r/submission/shader.frag"; run "$r"
check "$r" 'd["score"] == 0 and "shader.frag is a symbolic link: submit the file itself" in d["output"] and "SECRET" not in json.dumps(d)'
r=$(layout hardlink "$src/shaders/reference"); rm "$r/submission/shader.frag"
cp "$src/shaders/reference/shader.frag" "$work/theirs.frag"; ln "$work/theirs.frag" "$r/submission/shader.frag"; run "$r"
check "$r" 'd["score"] == 0 and "shader.frag is a hard link to a file outside the submission" in d["output"]'
# The course's spec in the bundle (source/spec.json) is the one used.
r=$(layout spec "$src/shaders/reference")
/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["files"]={"vertex":"v.glsl","fragment":"f.glsl"}; json.dump(d,open(sys.argv[2],"w"))' \
  "$src/specs/cse167.json" "$r/source/spec.json"
mv "$r/submission/shader.vert" "$r/submission/v.glsl"; mv "$r/submission/shader.frag" "$r/submission/f.glsl"
run "$r"
check "$r" 'full > 0 and d["score"] == full'
# The bundle, unpacked the way Gradescope does (zip in source/, run_autograder copied to the root):
# run_autograder finds fiatlux and the spec inside the bundle.
r=$work/bundle
mkdir -p "$r/source" "$r/submission" "$r/results"
"$src/autograder/gradescope/make_bundle.sh" "$work/bundle.zip" "$src/specs/cse167.json" >/dev/null
/usr/bin/python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' "$work/bundle.zip" "$r/source"
for f in setup.sh run_autograder fiatlux/autograder/common.sh fiatlux/specs/cse167.json spec.json; do
  [[ -f $r/source/$f ]] || { echo "FAIL: the bundle lacks $f"; exit 1; }
done
cp "$r/source/run_autograder" "$r/run_autograder"; chmod +x "$r/run_autograder"
cp "$src/tests/mutants/light_on_ignored"/shader.* "$r/submission/"
FIATLUX_AUTOGRADER_ROOT=$r "$r/run_autograder" >"$r/log.txt" 2>&1
check "$r" '0 < d["score"] < full and "light_on_ignored" in json.dumps(d)'
echo "PASS"
