#!/usr/bin/env bash
# What a failing check costs against a passing one: `fiatlux check` of every pair of the mutant
# corpus (tests/mutants, found by glob) and of the reference solution, RUNS interleaved rounds
# (each round runs every pair once, in the same order), the median wall seconds of each; then
# the slowest mutant's median over the reference's. The diagnosis is bounded by work (a budget of
# hypotheses, diagnose.cc), so the ratio measures its cost, not the machine's load.
# Usage: bench/diagnosis_cost.sh [BIN] [QUALITY]   (RUNS=5 by default)
set -euo pipefail
bin=${1:-build/fiatlux}
quality=${2:-standard}
runs=${RUNS:-5}
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/fiatlux-diag.XXXXXX")
trap 'rm -rf "$work"' EXIT
pairs=("$src/shaders/reference")
for d in "$src"/tests/mutants/*/; do
  [[ -f "$d/shader.vert" && -f "$d/shader.frag" ]] && pairs+=("${d%/}")
done
for ((r = 0; r < runs; ++r)); do
  for p in "${pairs[@]}"; do
    t0=$(date +%s.%N)
    "$bin" check --quality "$quality" "$p/shader.vert" "$p/shader.frag" >/dev/null 2>&1 || true
    t1=$(date +%s.%N)
    echo "$(basename "$p") $(echo "$t1 - $t0" | bc -l)" >>"$work/times"
  done
done
/usr/bin/python3 - "$work/times" "$quality" "$runs" <<'PY'
import statistics, sys
times = {}
for line in open(sys.argv[1]):
    name, t = line.split()
    times.setdefault(name, []).append(float(t))
med = {k: statistics.median(v) for k, v in times.items()}
ref = med.pop("reference")
fails = {k: v for k, v in med.items() if not k.startswith("correct_")}
worst = max(fails, key=fails.get)
print(f"## diagnosis cost at {sys.argv[2]} ({sys.argv[3]} interleaved rounds, median seconds)\n")
print("| pair | median s | x reference |\n| --- | ---: | ---: |")
print(f"| reference | {ref:.3f} | 1.00 |")
for k in sorted(fails, key=fails.get, reverse=True):
    print(f"| {k} | {fails[k]:.3f} | {fails[k] / ref:.2f} |")
print(f"\nslowest failing check: {worst}, {fails[worst]:.3f} s = {fails[worst] / ref:.2f}x the reference "
      f"(median of the mutants: {statistics.median(fails.values()) / ref:.2f}x)")
PY
