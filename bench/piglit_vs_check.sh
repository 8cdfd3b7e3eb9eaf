#!/usr/bin/env bash
# `fiatlux check` against piglit's shader_runner running the same float probes of the same pair
# (shaders/reference): bench/piglit_test.cc writes a shader_test with the check's point probes
# (same uniforms, same points, every decidable sample probed as a float with its own tolerance).
# Interleaved in one run, each a fresh process; medians and ratios. piglit is installed here when
# missing (Debian's package, about 2 GB: a benchmark peer, never a dependency of fiatlux).
#   fiatlux quick:     fiatlux check --quality quick (lint + the point probes at 16x16 + scoring)
#   piglit 16:         shader_runner on the same point probes, Mesa's default JIT
#   piglit 16 nopt:    the same with GALLIVM_PERF=nopt, fiatlux's JIT setting
#   fiatlux standard:  fiatlux check (32x32 point probes, mesh probes, pairs, the cost line)
#   piglit 32 nopt:    shader_runner on the 32x32 point probes, nopt
set -euo pipefail
bin=${1:-build/fiatlux}
gen=${2:-build/bench/fiatlux_bench_piglit}
runs=${RUNS:-15}
sr=/usr/lib/x86_64-linux-gnu/piglit/bin/shader_runner
if [[ ! -x $sr ]]; then
  echo "piglit is not installed: installing Debian's piglit for this benchmark (apt-get, ~2 GB)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends piglit >/dev/null
fi
spec=specs/cse167.json vs=shaders/reference/shader.vert fs=shaders/reference/shader.frag
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$gen" "$spec" "$vs" "$fs" 16 >"$tmp/quick.shader_test" 2>"$tmp/gen16"
"$gen" "$spec" "$vs" "$fs" 32 >"$tmp/standard.shader_test" 2>"$tmp/gen32"
# Headless: piglit's surfaceless EGL platform, rendering into the test's own RGBA32F texture
# (-fbo); no shader cache, as fiatlux runs (a warm cache would skip the JIT).
run_piglit() {  # FILE [ENV...]
  local file=$1; shift
  env PIGLIT_PLATFORM=surfaceless_egl MESA_SHADER_CACHE_DISABLE=true "$@" "$sr" "$file" -auto -fbo
}
for f in quick standard; do
  out=$(run_piglit "$tmp/$f.shader_test" 2>&1 || true)
  grep -q '"result": "pass"' <<<"$out" || { echo "piglit does not pass the $f test:"; tail -5 <<<"$out"; exit 1; }
done
"$bin" check --quality quick "$vs" "$fs" >/dev/null || { echo "fiatlux check fails the reference"; exit 1; }
ns() { date +%s%N; }
declare -A t
modes=("fiatlux quick" "piglit 16" "piglit 16 nopt" "fiatlux standard" "piglit 32 nopt")
for ((i = 0; i < runs; i++)); do
  for mode in "${modes[@]}"; do
    t0=$(ns)
    case $mode in
      "fiatlux quick") "$bin" check --quality quick "$vs" "$fs" >/dev/null ;;
      "piglit 16") run_piglit "$tmp/quick.shader_test" >/dev/null 2>&1 ;;
      "piglit 16 nopt") run_piglit "$tmp/quick.shader_test" GALLIVM_PERF=nopt >/dev/null 2>&1 ;;
      "fiatlux standard") "$bin" check "$vs" "$fs" >/dev/null ;;
      "piglit 32 nopt") run_piglit "$tmp/standard.shader_test" GALLIVM_PERF=nopt >/dev/null 2>&1 ;;
    esac
    t1=$(ns)
    t[$mode]+="$(( (t1 - t0) / 1000 )) "
  done
done
median() { printf '%s\n' $1 | sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
ms() { echo "$(median "${t[$1]}")/1000" | bc -l; }
printf '| command | what it checks | median (ms) |\n|---|---|---|\n'
printf '| fiatlux check --quality quick | lint, 16x16 point probes, scoring, diagnosis | %.1f |\n' "$(ms "fiatlux quick")"
printf '| shader_runner (16x16 test) | %s | %.1f |\n' "$(cat "$tmp/gen16")" "$(ms "piglit 16")"
printf '| shader_runner (16x16 test), GALLIVM_PERF=nopt | the same | %.1f |\n' "$(ms "piglit 16 nopt")"
printf '| fiatlux check (standard) | lint, 32x32 point probes, mesh probes, pairs, cost | %.1f |\n' "$(ms "fiatlux standard")"
printf '| shader_runner (32x32 test), GALLIVM_PERF=nopt | %s | %.1f |\n' "$(cat "$tmp/gen32")" "$(ms "piglit 32 nopt")"
r() { echo "$(median "${t[$1]}")/$(median "${t[$2]}")" | bc -l; }
printf 'ratios: fiatlux quick / piglit 16 = %.2f, / piglit 16 nopt = %.2f; fiatlux standard / piglit 32 nopt = %.2f\n' \
  "$(r "fiatlux quick" "piglit 16")" "$(r "fiatlux quick" "piglit 16 nopt")" "$(r "fiatlux standard" "piglit 32 nopt")"
echo "$runs runs each, interleaved, fresh processes, EGL surfaceless (piglit: surfaceless_egl -auto -fbo)"
