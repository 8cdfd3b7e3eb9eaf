#!/usr/bin/env bash
# A grade never depends on the machine's load: the same class graded with --jobs 1 on an idle
# machine and with --jobs 2 beside two busy processes (more runnable work than CPUs) gives an
# identical summary.csv and summary.json and byte-identical reports apart from their timings. The
# class holds the submissions that are slowest to diagnose (failing terms no catalogued mistake
# explains, NaN output), a shader that never finishes drawing, and a correct pair.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/grade
rm -rf "$work"; mkdir -p "$work/class"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
cp -r "$src/shaders/reference" "$work/class/reference"
for m in specular_uses_light_diffuse ambient_uses_kd attenuation_on_ambient normals_in_view_space; do
  mkdir -p "$work/class/$m"; cp "$src/tests/mutants/$m"/shader.* "$work/class/$m/"
done
for h in nan_output infinite_loop; do
  mkdir -p "$work/class/$h"; cp "$here/hostile/$h"/shader.* "$work/class/$h/"
done
# A generous wall-clock limit: the burners and the other tests take most of the CPUs, and the endless
# loop must still reach 4 s of draw time (CPU time on llvmpipe) before it.
args=(--submissions "$work/class" --timeout 4 --wall-limit 300 --format text --quiet)
"$bin" grade "${args[@]}" --out "$work/alone" --jobs 1 || { echo "FAIL: --jobs 1 exited $?"; exit 1; }
burners=()
for _ in 1 2; do ( while :; do :; done ) & burners+=($!); done
trap 'kill "${burners[@]}" 2>/dev/null || true' EXIT
"$bin" grade "${args[@]}" --out "$work/loaded" --jobs 2 || { echo "FAIL: --jobs 2 exited $?"; exit 1; }
kill "${burners[@]}" 2>/dev/null || true
cat "$work/alone/summary.csv"
/usr/bin/python3 "$here/compare.py" same-summary "$work/alone" "$work/loaded"
/usr/bin/python3 "$here/compare.py" identical "$work/alone" "$work/loaded"
# Nothing in the class may end as the grader's error: each verdict is the student's.
if grep -q ",error," "$work/alone/summary.csv"; then echo "FAIL: an error verdict"; exit 1; fi
grep -q "^infinite_loop,.*fail" "$work/alone/summary.csv" || { echo "FAIL: the endless loop is not a fail"; exit 1; }
echo "PASS"
