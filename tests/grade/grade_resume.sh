#!/usr/bin/env bash
# Nothing lost: kill -9 of the parent mid-run, then a rerun, ends with the same summary as an
# uninterrupted run, and the same reports (timings aside: grading is deterministic). SIGINT stops
# cleanly: exit 130, no child left, nothing half-written, the summary lists what is pending.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/grade
rm -rf "$work"; mkdir -p "$work/class" "$work/tmp"
export TMPDIR=$work/tmp  # the children's folders, to see what a kill -9 leaves
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
"$here/make_corpus.sh" "$src" "$work/all" all
for n in reference mutant_blinn_phong mutant_ambient_missing mutant_cutoff_degrees mutant_gouraud \
         mutant_correct_clamped mutant_light_dir_sign mutant_spot_dir_sign hostile_empty \
         hostile_infinite_loop hostile_garbage; do
  mv "$work/all/$n" "$work/class/"
done
rm -rf "$work/all"
total=$(ls "$work/class" | wc -l)
args=(grade --submissions "$work/class" --jobs 2 --timeout 6 --format text)  # room for a loaded machine
reports() { find "$1" -name report.json 2>/dev/null | wc -l; }
no_children() {
  sleep 0.3
  if pgrep -f "grade-one .*$work/class" >/dev/null; then echo "FAIL: $1: children left running"; exit 1; fi
}
# Waits until $2 results exist under $1 (at most 60 s).
wait_for() { for _ in $(seq 600); do (( $(reports "$1") >= $2 )) && return 0; sleep 0.1; done; echo "FAIL: no progress"; exit 1; }

"$bin" "${args[@]}" --out "$work/a" 2>/dev/null >/dev/null
/usr/bin/python3 "$here/compare.py" complete "$work/a" "$total"

# kill -9 of the parent after 3 results.
"$bin" "${args[@]}" --out "$work/b" 2>/dev/null >/dev/null &
pid=$!
wait_for "$work/b" 3
kill -9 $pid; wait $pid 2>/dev/null || true
no_children "kill -9"  # PR_SET_PDEATHSIG took the children with it
/usr/bin/python3 "$here/compare.py" whole "$work/b"
done_before=$(reports "$work/b")
(( done_before < total )) || { echo "FAIL: the run ended before the kill"; exit 1; }
ls -d "$TMPDIR/fiatlux-grade.$pid."* >/dev/null || { echo "FAIL: no temporary folder of the killed run"; exit 1; }
"$bin" "${args[@]}" --out "$work/b" 2>"$work/b.progress" >/dev/null
if ls -d "$TMPDIR/fiatlux-grade.$pid."* >/dev/null 2>&1; then echo "FAIL: the killed run's folder stayed"; exit 1; fi
grep -q "$done_before already graded" "$work/b.progress" || { cat "$work/b.progress"; echo "FAIL: rerun did not resume"; exit 1; }
/usr/bin/python3 "$here/compare.py" same-summary "$work/a" "$work/b"
/usr/bin/python3 "$here/compare.py" same-reports "$work/a" "$work/b"
if find "$work/b" -name '.fiatlux-tmp.*' | grep -q .; then echo "FAIL: temporaries left"; exit 1; fi

# SIGINT after 2 results.
"$bin" "${args[@]}" --out "$work/c" 2>"$work/c.progress" >/dev/null &
pid=$!
wait_for "$work/c" 2
kill -INT $pid
rc=0; wait $pid || rc=$?
(( rc == 130 )) || { echo "FAIL: SIGINT exit status $rc, expected 130"; exit 1; }
no_children "SIGINT"
/usr/bin/python3 "$here/compare.py" whole "$work/c"
if find "$work/c" -name '.fiatlux-tmp.*' | grep -q .; then echo "FAIL: SIGINT left temporaries"; exit 1; fi
/usr/bin/python3 - "$work/c/summary.json" "$(reports "$work/c")" "$total" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
done, total = int(sys.argv[2]), int(sys.argv[3])
assert len(s["students"]) == done and s["class"]["graded"] == done, (len(s["students"]), done)
assert len(s["pending"]) == total - done and s["class"]["students"] == total
print(f"ok: the interrupted summary lists {done} graded, {total - done} pending")
PY
"$bin" "${args[@]}" --out "$work/c" 2>/dev/null >/dev/null
/usr/bin/python3 "$here/compare.py" same-summary "$work/a" "$work/c"
/usr/bin/python3 "$here/compare.py" same-reports "$work/a" "$work/c"

# SIGTERM while a child hangs (timeout 60 s): the run stops at once (exit 143), the hung child is
# killed, nothing is written for it.
mkdir -p "$work/hang"; cp -r "$work/class/hostile_infinite_loop" "$work/hang/"
"$bin" grade --submissions "$work/hang" --out "$work/d" --timeout 60 2>/dev/null >/dev/null &
pid=$!
for _ in $(seq 100); do pgrep -f "grade-one .*$work/hang" >/dev/null && break; sleep 0.1; done
sleep 0.5
t0=$(date +%s.%N)
kill -TERM $pid
rc=0; wait $pid || rc=$?
took=$(echo "$(date +%s.%N) - $t0" | bc)
(( rc == 143 )) || { echo "FAIL: SIGTERM exit status $rc, expected 143"; exit 1; }
(( $(echo "$took < 3" | bc) )) || { echo "FAIL: SIGTERM took ${took}s"; exit 1; }
if pgrep -f "grade-one .*$work/hang" >/dev/null; then echo "FAIL: SIGTERM left the hung child"; exit 1; fi
[[ ! -e $work/d/hostile_infinite_loop/report.json ]] || { echo "FAIL: a result for a killed child"; exit 1; }
echo "ok: SIGTERM stopped the run in ${took}s, the hung child killed"
echo "PASS"
