#!/usr/bin/env bash
# Times `fiatlux lint` on the reference pair against `glslangValidator -l -q` on the same pair,
# interleaved in one run (so both see the same machine state). Prints medians and the ratio.
set -euo pipefail
bin=${1:-build/fiatlux}
runs=${RUNS:-41}
ref=shaders/reference
ns() { date +%s%N; }
a=(); b=()
for ((i = 0; i < runs; i++)); do
  t0=$(ns); "$bin" lint "$ref/shader.vert" "$ref/shader.frag" >/dev/null; t1=$(ns)
  glslangValidator -l -q "$ref/shader.vert" "$ref/shader.frag" >/dev/null; t2=$(ns)
  a+=($(( (t1 - t0) / 1000 ))); b+=($(( (t2 - t1) / 1000 )))
done
median() { printf '%s\n' "$@" | sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
ma=$(median "${a[@]}"); mb=$(median "${b[@]}")
printf '| command | median (ms) |\n|---|---|\n'
printf '| fiatlux lint (compile + reflect + spec check) | %.1f |\n' "$(echo "$ma/1000" | bc -l)"
printf '| glslangValidator -l -q | %.1f |\n' "$(echo "$mb/1000" | bc -l)"
printf 'ratio fiatlux/glslangValidator: %.2f (target <= 1.0), %d runs each, interleaved\n' \
  "$(echo "$ma/$mb" | bc -l)" "$runs"
