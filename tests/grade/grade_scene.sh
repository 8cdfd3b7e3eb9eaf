#!/usr/bin/env bash
# `grade --scene`: a class graded on one stage of the assignment. The stage-1 solution (only
# dirLight declared) passes part1 with every point and fails part2 with a finding that names the
# missing pointLight; the full reference passes both; an unknown scene stops before any child runs.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work/class"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
cp -r "$src/shaders/reference-part1" "$work/class/stage1"
cp -r "$src/shaders/reference" "$work/class/full"
summary() {  # name → "verdict score/total" from summary.json
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1] + "/summary.json"))["students"]
for r in rows:
    if r["name"] == sys.argv[2]:
        print(r["verdict"], r["score"], r["max_score"])
        break
else:
    sys.exit("no row for " + sys.argv[2])
PY
}
"$bin" grade --submissions "$work/class" --out "$work/part1" --scene part1 --jobs 2 --quiet
"$bin" grade --submissions "$work/class" --out "$work/part2" --scene part2 --jobs 2 --quiet
read -r v1 s1 t1 < <(summary "$work/part1" stage1)
read -r v2 s2 t2 < <(summary "$work/part2" stage1)
read -r vf sf tf < <(summary "$work/part2" full)
[[ $v1 == pass && $s1 == "$t1" ]] || { echo "FAIL: stage 1 under part1: $v1 $s1/$t1"; exit 1; }
[[ $vf == pass && $sf == "$tf" ]] || { echo "FAIL: the full reference under part2: $vf $sf/$tf"; exit 1; }
[[ $v2 == fail ]] || { echo "FAIL: stage 1 under part2 should fail, got $v2"; exit 1; }
grep -q "pointLight" "$work/part2/stage1/report.json" \
  || { echo "FAIL: the part2 report does not name pointLight"; exit 1; }
grep -q '"scene": *"part1"' "$work/part1/stage1/report.json" \
  || { echo "FAIL: the report does not name the scene"; exit 1; }
set +e
"$bin" grade --submissions "$work/class" --out "$work/nope" --scene nope --quiet 2>"$work/err.txt"
rc=$?
set -e
[[ $rc == 2 ]] || { echo "FAIL: unknown scene: exit $rc, expected 2"; exit 1; }
grep -q "nope" "$work/err.txt" || { echo "FAIL: the error does not name the scene"; cat "$work/err.txt"; exit 1; }
echo "grade --scene: part1 $v1 $s1/$t1, part2 $v2 $s2/$t2 (full reference $vf $sf/$tf)"
