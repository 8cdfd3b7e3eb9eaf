#!/usr/bin/env bash
# Reports are deterministic: two gradings of the same submissions at --quality standard (where the
# fragment shader's cost is measured) give byte-identical report.json apart from its timings object,
# and byte-identical report.txt and prairielearn.json; the measured cost lives in timings.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/grade
rm -rf "$work"; mkdir -p "$work/class"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
cp -r "$src/shaders/reference" "$work/class/reference"
for m in blinn_phong diffuse_unclamped; do
  mkdir -p "$work/class/$m"; cp "$src/tests/mutants/$m"/shader.* "$work/class/$m/"
done
for run in 1 2; do
  "$bin" grade --submissions "$work/class" --out "$work/out$run" --jobs 2 --timeout 30 \
    --format text,prairielearn --quiet || { echo "FAIL: run $run exited $?"; exit 1; }
done
/usr/bin/python3 "$here/compare.py" identical "$work/out1" "$work/out2"
/usr/bin/python3 "$here/compare.py" same-summary "$work/out1" "$work/out2"
echo "PASS"
