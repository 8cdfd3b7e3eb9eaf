#!/usr/bin/env bash
# autograder/prairielearn/grade.sh against temporary folders laid out like PrairieLearn's /grade
# (FIATLUX_PL_ROOT): student/, tests/ (with the question's spec.json), results/results.json.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
export FIATLUX_BIN=$bin FIATLUX_TIMEOUT=3
layout() {  # layout NAME FROM: /grade with FROM's pair in student/
  local r=$work/$1
  mkdir -p "$r/student" "$r/tests" "$r/results" "$r/data"
  [[ -n $2 ]] && cp "$2"/shader.vert "$2"/shader.frag "$r/student/"
  cp "$src/specs/cse167.json" "$r/tests/spec.json"
  echo "$r"
}
run() { FIATLUX_PL_ROOT=$1 "$src/autograder/prairielearn/grade.sh" >"$1/log.txt" 2>&1; }
check() {
  /usr/bin/python3 - "$1/results/results.json" "$2" <<'PY'
import json, os, sys
d = json.load(open(sys.argv[1]))
assert os.path.getsize(sys.argv[1]) <= 1000000, "over PrairieLearn's 1 MB"
assert isinstance(d["gradable"], bool) and 0 <= d["score"] <= 1, d.get("score")
for t in d.get("tests", []):
    assert {"name", "points", "max_points"} <= set(t), t
assert eval(sys.argv[2]), (sys.argv[2], d["score"], d["gradable"], d.get("message", "")[:300])
print("ok:", sys.argv[1].split("/")[-3], "score", d["score"], "gradable", d["gradable"])
PY
}
r=$(layout correct "$src/shaders/reference"); run "$r"
check "$r" 'd["gradable"] and d["score"] == 1 and d["tests"]'
r=$(layout failing "$src/tests/mutants/diffuse_unclamped"); run "$r"
check "$r" 'd["gradable"] and 0 < d["score"] < 1 and "diffuse_unclamped" in json.dumps(d)'
r=$(layout hanging "$src/tests/grade/hostile/infinite_loop"); run "$r"
check "$r" 'd["score"] == 0 and "did not finish drawing within the 3 s limit" in json.dumps(d)'
printf 'SECRET-TOKEN-do-not-show\n' > "$work/secret.txt"
r=$(layout symlink "$src/shaders/reference"); ln -sf "$work/secret.txt" "$r/student/shader.frag"; run "$r"
check "$r" 'd["score"] == 0 and "shader.frag is a symbolic link: submit the file itself" in d["message"] and "SECRET" not in json.dumps(d)'
r=$(layout fifo "$src/shaders/reference"); rm "$r/student/shader.frag"; mkfifo "$r/student/shader.frag"; run "$r"
check "$r" 'd["score"] == 0 and "shader.frag is a FIFO" in d["message"]'
r=$(layout empty ""); run "$r"
check "$r" 'd["score"] == 0'
echo "PASS"
