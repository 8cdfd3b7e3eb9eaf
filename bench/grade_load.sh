#!/usr/bin/env bash
# Load independence of a class's grades: the class of tests/grade/grade_load.sh (the slowest
# submissions to diagnose, NaN output, a shader that never finishes drawing, a correct pair) graded
# with --jobs 1 on an idle machine and with --jobs 2 beside two busy processes; the script
# compares the summaries (they must be identical) and this prints each run's wall time. The
# grades do not move; only the time does.
# Usage: bench/grade_load.sh [BIN]
set -euo pipefail
bin=$(realpath "${1:-build/fiatlux}")
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/fiatlux-load.XXXXXX")
trap 'rm -rf "$work"' EXIT
echo "## grade load independence"
t0=$(date +%s.%N)
bash "$src/tests/grade/grade_load.sh" "$bin" "$src" "$work/run" | tail -4
t1=$(date +%s.%N)
echo "both gradings and the comparison: $(echo "$t1 - $t0" | bc -l | cut -c1-6) s"
for d in alone loaded; do
  python3 - "$work/run/$d" "$d" <<'PY'
import json, os, sys
out, name = sys.argv[1], sys.argv[2]
walls = []
for s in sorted(os.listdir(out)):
    p = os.path.join(out, s, "report.json")
    if os.path.isfile(p):
        walls.append((s, json.load(open(p))["timings"].get("wall_ms", 0) / 1000))
print(f"{name}: " + ", ".join(f"{s} {w:.2f} s" for s, w in walls))
PY
done
