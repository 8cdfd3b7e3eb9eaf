#!/usr/bin/env bash
# The hostile corpus mixed with the normal one: the batch finishes within
# timeout × hostile / jobs + slack, every submission has a result, each hostile one a clear error or
# fail, the normal ones their right verdict; a rerun grades nothing and changes nothing.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/grade
rm -rf "$work"; mkdir -p "$work"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
"$here/make_corpus.sh" "$src" "$work/class" all
total=$(ls "$work/class" | wc -l)
hostile=$(ls "$work/class" | grep -c '^hostile_')
timeout=5 jobs=2
start=$(date +%s.%N)
"$bin" grade --submissions "$work/class" --out "$work/out" --jobs $jobs --timeout $timeout \
  --format text,junit 2>"$work/progress.txt" >"$work/table.txt"
elapsed=$(echo "$(date +%s.%N) - $start" | bc)
# Slack: the normal submissions (under 1.5 s each on a loaded 2-CPU machine) and 20 s.
bound=$(( timeout * hostile / jobs + (total - hostile) * 3 / 2 / jobs + 20 ))
echo "graded $total submissions ($hostile hostile) in ${elapsed}s (bound ${bound}s)"
cat "$work/table.txt"
(( $(echo "$elapsed < $bound" | bc) )) || { echo "FAIL: over the bound"; exit 1; }
/usr/bin/python3 "$here/compare.py" expect "$work/class" "$work/out"
/usr/bin/python3 "$here/compare.py" complete "$work/out" "$total"
for d in "$work/class"/*/; do
  n=$(basename "$d")
  [[ -f $work/out/$n/report.txt && -f $work/out/$n/junit.xml ]] || { echo "FAIL: $n lacks a format"; exit 1; }
done
grep -q "did not finish drawing within the $timeout s limit" "$work/out/hostile_infinite_loop/report.txt" || { echo "FAIL: text"; exit 1; }
# The student's shader never finished drawing: their fail (not the grader's error), scored 0, with
# the lint record that came before the draws kept.
/usr/bin/python3 - "$work/out/hostile_infinite_loop/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["verdict"] == "fail" and "error" not in r, (r["verdict"], r.get("error"))
assert r["draw_limit_s"] == 5 and "loop that never ends" in r["fail_reason"], r.get("fail_reason")
assert r["score"] == 0 and r["max_score"] > 0 and "lint" in r
print("ok: a shader that never finishes drawing fails, keeps its lint and scores 0 of", r["max_score"])
PY
# No child outlives the batch.
if pgrep -f "grade-one .*$work/class" >/dev/null; then echo "FAIL: children left running"; exit 1; fi
# A rerun skips everything and writes the same summary.
cp "$work/out/summary.json" "$work/summary.before"
"$bin" grade --submissions "$work/class" --out "$work/out" --timeout $timeout --format text,junit 2>"$work/rerun.txt" >/dev/null
grep -q "$total already graded, 0 to grade" "$work/rerun.txt" || { cat "$work/rerun.txt"; echo "FAIL: rerun regraded"; exit 1; }
cmp "$work/summary.before" "$work/out/summary.json" || { echo "FAIL: summary changed"; exit 1; }
# A changed submission is stale and regraded; --force regrades everything.
echo "// edited" >> "$work/class/reference/shader.frag"
"$bin" grade --submissions "$work/class" --out "$work/out" --timeout $timeout --format text 2>"$work/rerun2.txt" >/dev/null
grep -q "$((total - 1)) already graded, 1 to grade" "$work/rerun2.txt" || { cat "$work/rerun2.txt"; echo "FAIL: stale result kept"; exit 1; }
echo "PASS"
