#!/usr/bin/env bash
# Throughput of `fiatlux grade`: N generated submissions (default 200: the reference pair and the
# mutant corpus, cycled) graded with --jobs 1 and --jobs 2, each with and without --serial (each
# check on one thread, no second GL context), submissions per second and the ratios.
#   bench/grade_throughput.sh [BIN] [N]      (docs/GRADING.md records a run)
# REPEAT=R runs each R times, alternating, and keeps the fastest: on a shared machine, the run the
# other load disturbed least. QUALITY=quick|standard|thorough (default standard).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/fiatlux} n=${2:-200} quality=${QUALITY:-standard}
work=$(mktemp -d "${TMPDIR:-/tmp}/fiatlux-grade-bench.XXXXXX"); trap 'rm -rf "$work"' EXIT
pairs=(shaders/reference)
for m in tests/mutants/*/; do [[ -f $m/shader.vert && -f $m/shader.frag ]] && pairs+=("${m%/}"); done
for ((i = 0; i < n; i++)); do
  d=$work/class/$(printf 'student%03d' "$i")
  mkdir -p "$d"
  cp "${pairs[i % ${#pairs[@]}]}"/shader.vert "${pairs[i % ${#pairs[@]}]}"/shader.frag "$d/"
done
printf '\n## grade throughput: --jobs 1 against --jobs 2\n'
echo "$n submissions (${#pairs[@]} distinct pairs), quality $quality, $(nproc) CPUs," \
  "best of ${REPEAT:-1}, load before $(cut -d' ' -f1-3 /proc/loadavg)"
# CPU s/submission (user + system of the parent and every child) shows whether a slower --jobs 2
# is the machine being busy (the same CPU per submission) or the grader (more).
printf '| jobs | check | seconds | submissions/s | CPU s/submission |\n'
printf '| ---: | --- | ---: | ---: | ---: |\n'
declare -A rate best cpu
configs=(1 2 1s 2s)  # "s": --serial
for ((rep = 0; rep < ${REPEAT:-1}; rep++)); do
  for c in "${configs[@]}"; do
    jobs=${c%s} serial=()
    [[ $c == *s ]] && serial=(--serial)
    rm -rf "$work/out$c"
    start=$(date +%s.%N)
    /usr/bin/time -f '%U %S' -o "$work/time$c" "$bin" grade --submissions "$work/class" \
      --out "$work/out$c" --jobs "$jobs" --timeout 60 --quality "$quality" --quiet "${serial[@]}"
    secs=$(echo "$(date +%s.%N) - $start" | bc -l)
    if [[ -z ${best[$c]:-} ]] || (( $(echo "$secs < ${best[$c]}" | bc -l) )); then
      best[$c]=$secs
      cpu[$c]=$(awk -v n="$n" '{print ($1 + $2) / n}' "$work/time$c")
    fi
  done
done
for c in "${configs[@]}"; do
  rate[$c]=$(echo "$n / ${best[$c]}" | bc -l)
  printf '| %d | %s | %.1f | %.2f | %.3f |\n' "${c%s}" "$([[ $c == *s ]] && echo serial || echo two threads)" \
    "${best[$c]}" "${rate[$c]}" "${cpu[$c]}"
done
printf 'ratio (jobs 2 / jobs 1): %.2fx; serial / two threads: jobs 1 %.2fx, jobs 2 %.2fx\n' \
  "$(echo "${rate[2]} / ${rate[1]}" | bc -l)" "$(echo "${rate[1s]} / ${rate[1]}" | bc -l)" \
  "$(echo "${rate[2s]} / ${rate[2]}" | bc -l)"
same=identical
for c in 2 1s 2s; do cmp -s "$work/out1/summary.json" "$work/out$c/summary.json" || same=DIFFERENT; done
echo "summaries of the four runs: $same"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
