#!/usr/bin/env bash
# Two builds of fiatlux side by side: `check` of the reference solution and of a few mutants with
# each binary, RUNS interleaved rounds (old, new, old, new, ... so the machine's load falls on
# both alike), the median wall seconds of each and the ratio new / old. For "no slowdown" claims
# of a change that should not touch the check's cost.
# Usage: bench/compare_bins.sh OLD_BIN NEW_BIN [QUALITY]   (RUNS=5 by default)
set -euo pipefail
old=$1 new=$2 quality=${3:-standard}
runs=${RUNS:-5}
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/fiatlux-cmp.XXXXXX")
trap 'rm -rf "$work"' EXIT
pairs=("$src/shaders/reference" "$src/tests/mutants/attenuation_linear"
       "$src/tests/mutants/specular_unclamped" "$src/tests/mutants/cutoff_cosine")
for ((r = 0; r < runs; ++r)); do
  for p in "${pairs[@]}"; do
    for which in old new; do
      bin=$old; [[ $which == new ]] && bin=$new
      t0=$(date +%s.%N)
      "$bin" check --quality "$quality" "$p/shader.vert" "$p/shader.frag" >/dev/null 2>&1 || true
      t1=$(date +%s.%N)
      echo "$(basename "$p") $which $(echo "$t1 - $t0" | bc -l)" >>"$work/times"
    done
  done
done
/usr/bin/python3 - "$work/times" "$quality" "$runs" <<'PY'
import statistics, sys
t = {}
for line in open(sys.argv[1]):
    name, which, s = line.split()
    t.setdefault((name, which), []).append(float(s))
print(f"## old vs new at {sys.argv[2]} ({sys.argv[3]} interleaved rounds, median seconds)\n")
print("| pair | old | new | new / old |\n| --- | ---: | ---: | ---: |")
for name in dict.fromkeys(k[0] for k in t):
    o, n = statistics.median(t[(name, "old")]), statistics.median(t[(name, "new")])
    print(f"| {name} | {o:.3f} | {n:.3f} | {n / o:.2f} |")
PY
