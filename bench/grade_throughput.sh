#!/usr/bin/env bash
# Throughput of `fiatlux grade`: N generated submissions (default 200: the reference pair and the
# mutant corpus, cycled) graded with --jobs 1 and --jobs 2, submissions per second and the ratio.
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
printf '| jobs | seconds | submissions/s | CPU s/submission |\n| ---: | ---: | ---: | ---: |\n'
declare -A rate best cpu
for ((rep = 0; rep < ${REPEAT:-1}; rep++)); do
  for jobs in 1 2; do
    rm -rf "$work/out$jobs"
    start=$(date +%s.%N)
    /usr/bin/time -f '%U %S' -o "$work/time$jobs" "$bin" grade --submissions "$work/class" \
      --out "$work/out$jobs" --jobs "$jobs" --timeout 60 --quality "$quality" --quiet
    secs=$(echo "$(date +%s.%N) - $start" | bc -l)
    if [[ -z ${best[$jobs]:-} ]] || (( $(echo "$secs < ${best[$jobs]}" | bc -l) )); then
      best[$jobs]=$secs
      cpu[$jobs]=$(awk -v n="$n" '{print ($1 + $2) / n}' "$work/time$jobs")
    fi
  done
done
for jobs in 1 2; do
  rate[$jobs]=$(echo "$n / ${best[$jobs]}" | bc -l)
  printf '| %d | %.1f | %.2f | %.3f |\n' "$jobs" "${best[$jobs]}" "${rate[$jobs]}" "${cpu[$jobs]}"
done
printf 'ratio (jobs 2 / jobs 1): %.2fx\n' "$(echo "${rate[2]} / ${rate[1]}" | bc -l)"
cmp -s "$work/out1/summary.json" "$work/out2/summary.json" && echo "summaries of the two runs: identical" \
  || echo "summaries of the two runs: DIFFERENT"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
