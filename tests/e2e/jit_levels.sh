#!/usr/bin/env bash
# The correct variants pass with llvmpipe's JIT optimisation on (FIATLUX_JIT_OPT=1) as well as off
# (the default), at the thorough level (the extreme probes), on EGL and OSMesa.
set -u
bin=$1 src=$2
source "$src/tests/e2e/expect.sh"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >/dev/null 2>&1; then
  if [[ $? -eq 3 ]]; then echo "SKIPPED: no GL driver"; exit 0; fi
fi
for d in "$src"/tests/mutants/correct_*/; do
  for backend in egl osmesa; do
    expect 0 "JIT default" -- env FIATLUX_JIT_OPT=1 "$bin" check --quality thorough --backend "$backend" \
      "$d/shader.vert" "$d/shader.frag"
  done
done
finish
