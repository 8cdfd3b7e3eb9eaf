#!/usr/bin/env bash
# The probe harness against the bare driver floor for the same pair, interleaved in one run, each
# measurement a fresh process (llvmpipe's JIT is per process): medians and ratios.
#   floor:   context + compile + link + one point draw + readback (depth test on: llvmpipe then
#            compiles one fragment function, not two); floor-nodepth: the same draw without it
#   points:  the same + every point probe (one draw each, same pipeline state)
#   harness: points + the mesh probes, their capture pass drawn beside (harness/capture.h), as the
#            check does; harness-inline: the capture pass drawn after the points, on one thread
#   check:   fiatlux check end to end (lint, all probes, scoring, diagnosis, cost line);
#            check-serial: the same on one thread (CheckOptions::parallel off)
set -euo pipefail
bin=${1:-build/bench/fiatlux_bench_floor}
runs=${RUNS:-15}
spec=specs/cse167.json vs=shaders/reference/shader.vert fs=shaders/reference/shader.frag
declare -A t
for ((i = 0; i < runs; i++)); do
  for mode in floor floor-nodepth points harness harness-inline check check-serial; do
    t[$mode]+="$("$bin" "$mode" "$spec" "$vs" "$fs") "
  done
done
median() { printf '%s\n' $1 | sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
f=$(median "${t[floor]}")
printf '| mode | median (ms) | ratio to floor |\n|---|---|---|\n'
for mode in floor floor-nodepth points harness harness-inline check check-serial; do
  m=$(median "${t[$mode]}")
  printf '| %s | %.1f | %.2f |\n' "$mode" "$m" "$(echo "$m/$f" | bc -l)"
done
echo "$runs runs each, interleaved, EGL surfaceless, default Mesa settings"
