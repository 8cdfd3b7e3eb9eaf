#!/usr/bin/env bash
# Cost that grows with size, not its square: `fiatlux lint` of the reference pair with 1x, 10x and
# 100x the unused uniforms (20, 200, 2000 `uniform float u_N;` added to the fragment shader), and
# with a spec of 1x, 10x and 100x the scenes (500, 5000, 50000: each grading child loads the whole
# spec). For each series: the seconds (best of REPEAT runs), and the growth exponent from 10x to
# 100x (log10 of the time ratio: 1 is linear, 2 quadratic). Usage: bench/growth.sh [BIN]
#
# Recorded on the project's 2-vCPU machine (load average about 4, REPEAT=3), seconds:
#   unused uniforms 20 / 200 / 2000:   0.074 / 0.135 / 4.581  (exponent 1.53: frontend/reflect.cc
#                                      matched each uniform against every line), then, with one
#                                      index of declarations per file: 0.192 / 0.101 / 0.101 under a
#                                      load of 3 (a build beside it); 20000 uniforms lint in 1.0 s
#   spec scenes 500 / 5000 / 50000:    0.089 / 0.109 / 0.482  (0.65: the lint's fixed cost dominates)
#   the same scenes before spec_reader indexed its line starts: 5000 in 0.53 s, 50000 in 45.9 s
#   (each scene's position counted from the start of a one-line spec: quadratic).
set -euo pipefail
bin=${1:-build/fiatlux}
src=$(cd "$(dirname "$0")/.." && pwd)
repeat=${REPEAT:-3}
work=$(mktemp -d "${TMPDIR:-/tmp}/fiatlux-growth.XXXXXX")
trap 'rm -rf "$work"' EXIT
ref=$src/shaders/reference
best() {  # best wall seconds of $repeat runs of the command
  local b=""
  for _ in $(seq "$repeat"); do
    local t0 t1
    t0=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; t1=$(date +%s.%N)
    b=$(echo "$t1 - $t0" | bc -l | awk -v b="$b" '{ if (b == "" || $1 < b) print $1; else print b }')
  done
  printf '%.3f' "$b"
}
/usr/bin/python3 - "$ref" "$src/specs/cse167.json" "$work" <<'PY'
import json, sys
ref, spec_path, work = sys.argv[1:]
frag = open(ref + "/shader.frag").read()
head, rest = frag.split("\n", 1)  # after #version
for scale, n in (("1x", 20), ("10x", 200), ("100x", 2000)):
    decls = "".join(f"uniform float u_{i};\n" for i in range(n))
    open(f"{work}/uniforms_{scale}.frag", "w").write(head + "\n" + decls + rest)
spec = json.load(open(spec_path))
for scale, n in (("1x", 500), ("10x", 5000), ("100x", 50000)):
    s = dict(spec)
    s["scenes"] = {f"stage_{i}": {"lights": {"point": 1}}
                   for i in range(n)}
    # Compact: 50000 scenes stay under the 4 MiB spec limit (docs/LIMITS.md).
    json.dump(s, open(f"{work}/scenes_{scale}.json", "w"), separators=(",", ":"))
PY
echo "## growth: 1x, 10x, 100x (best of $repeat, seconds)"
echo
echo "| series | 1x | 10x | 100x | exponent 10x→100x |"
echo "| --- | ---: | ---: | ---: | ---: |"
row() {
  local name=$1 a=$2 b=$3 c=$4
  local e
  e=$(echo "l($c / $b) / l(10)" | bc -l)
  printf '| %s | %s | %s | %s | %.2f |\n' "$name" "$a" "$b" "$c" "$e"
}
t=()
for s in 1x 10x 100x; do t+=("$(best "$bin" lint "$ref/shader.vert" "$work/uniforms_$s.frag")"); done
row "unused uniforms (20, 200, 2000): lint" "${t[@]}"
t=()
for s in 1x 10x 100x; do t+=("$(best "$bin" lint --spec "$work/scenes_$s.json" "$ref/shader.vert" "$ref/shader.frag")"); done
row "spec scenes (500, 5000, 50000): lint" "${t[@]}"
