#!/usr/bin/env bash
# Sharding for real: three `fiatlux grade --shard i/3` runs under GNU parallel (as a Slurm array or
# a Kubernetes Indexed Job would run them), then `fiatlux merge`: the shards are disjoint, cover the
# class, and the merged summary is the one a single run writes.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/grade
rm -rf "$work"; mkdir -p "$work/class"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
"$here/make_corpus.sh" "$src" "$work/all" all
for n in reference mutant_blinn_phong mutant_ambient_missing mutant_cutoff_cosine mutant_correct_clamped \
         mutant_diffuse_unclamped mutant_light_on_ignored hostile_empty hostile_missing_fragment; do
  mv "$work/all/$n" "$work/class/"
done
rm -rf "$work/all"
total=$(ls "$work/class" | wc -l)
common=(--submissions "$work/class" --timeout 5 --format text --quiet)
"$bin" grade "${common[@]}" --jobs 2 --out "$work/single"

if command -v parallel >/dev/null; then
  parallel --will-cite --halt now,fail=1 -j 2 "$bin" grade "${common[@]}" --jobs 1 --shard {}/3 --out "$work/shard{}" ::: 0 1 2
else  # scripts/install-deps installs GNU parallel; without it the same runs, from bash
  echo "note: GNU parallel is not installed: running the shards with bash jobs"
  for i in 0 1 2; do "$bin" grade "${common[@]}" --jobs 1 --shard $i/3 --out "$work/shard$i" & done
  wait
fi
"$bin" merge "$work/shard0" "$work/shard1" "$work/shard2" --out "$work/merged" >"$work/merge.txt"
cat "$work/merge.txt"
/usr/bin/python3 - "$work" "$total" <<'PY'
import json, os, sys
work, total = sys.argv[1], int(sys.argv[2])
seen = {}
for i in range(3):
    s = json.load(open(os.path.join(work, f"shard{i}", "summary.json")))
    for row in s["students"]:
        assert row["name"] not in seen, f"{row['name']} in shards {seen[row['name']]} and {i}"
        seen[row["name"]] = i
assert len(seen) == total, (len(seen), total)
print(f"ok: 3 disjoint shards cover the {total} submissions:",
      [sum(1 for v in seen.values() if v == i) for i in range(3)])
PY
/usr/bin/python3 "$here/compare.py" same-summary "$work/single" "$work/merged"
/usr/bin/python3 "$here/compare.py" same-reports "$work/single" "$work/merged"
grep -q "graded $total of $total" "$work/merge.txt" || { echo "FAIL: merge table"; exit 1; }
# A shard name that is not I/N is refused.
if "$bin" grade "${common[@]}" --shard 3/3 --out "$work/bad" 2>/dev/null; then echo "FAIL: --shard 3/3"; exit 1; fi
echo "PASS"
