#!/usr/bin/python3
"""The speed/accuracy trade of `fiatlux check --quality`: for each level, the median check time per
submission, peak memory, the mutant corpus's detection and naming rates and false failures on the
correct variants, measured on tests/mutants/ in one run. Writes a table to stdout and a plot to
docs/quality.svg. Usage: bench/quality.py [build/fiatlux]"""
import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parent.parent
binary = sys.argv[1] if len(sys.argv) > 1 else str(root / "build/fiatlux")
levels = ["quick", "standard", "thorough"]
cases = []
for d in sorted((root / "tests/mutants").iterdir()):
    frag = d / "shader.frag"
    if not frag.exists():
        continue
    header = frag.read_text().splitlines()[1]
    m = re.search(r"fiatlux-mutant: term=(\w+) mistake=(\w+)", header)
    if m:
        cases.append((d, m.group(1), m.group(2)))
    elif "fiatlux-correct" in header:
        cases.append((d, None, None))

rows = {}
with tempfile.TemporaryDirectory() as tmp:
    out = pathlib.Path(tmp) / "r.json"
    for q in levels:
        times, rss, detected, named, mutants, false_fail, correct = [], [], 0, 0, 0, 0, 0
        for d, term, mistake in cases:
            cmd = ["/usr/bin/time", "-f", "%e %M", binary, "check", "--quality", q, "--json",
                   str(out), str(d / "shader.vert"), str(d / "shader.frag")]
            p = subprocess.run(cmd, capture_output=True, text=True)
            wall, kb = p.stderr.strip().splitlines()[-1].split()
            times.append(float(wall))
            rss.append(int(kb))
            r = json.loads(out.read_text())
            if term is None:
                correct += 1
                false_fail += r["verdict"] != "pass"
                continue
            mutants += 1
            t = next(t for t in r["terms"] if t["id"] == term)
            if t["status"] == "fail":
                detected += 1
                if mistake in t.get("diagnosis", {}).get("mistakes", []):
                    named += 1
        rows[q] = dict(median_s=statistics.median(times), peak_mb=max(rss) / 1024,
                       detected=detected, named=named, mutants=mutants,
                       false_fail=false_fail, correct=correct)

print("| quality | median check (s) | peak memory (MB) | mutants detected | named right | false failures |")
print("|---|---|---|---|---|---|")
for q in levels:
    r = rows[q]
    print(f"| {q} | {r['median_s']:.2f} | {r['peak_mb']:.0f} | {r['detected']}/{r['mutants']} | "
          f"{r['named']}/{r['mutants']} | {r['false_fail']}/{r['correct']} |")

# A small bar chart: time per level, with the naming rate written on each bar.
w, h, pad = 480, 260, 50
tmax = max(r["median_s"] for r in rows.values()) * 1.2
bars = []
for i, q in enumerate(levels):
    r = rows[q]
    bh = (h - 2 * pad) * r["median_s"] / tmax
    x = pad + i * 130 + 20
    y = h - pad - bh
    bars.append(f'<rect x="{x}" y="{y:.1f}" width="80" height="{bh:.1f}" fill="#4a7bd0"/>'
                f'<text x="{x + 40}" y="{h - pad + 18}" text-anchor="middle">{q}</text>'
                f'<text x="{x + 40}" y="{y - 6:.1f}" text-anchor="middle">{r["median_s"]:.2f} s, '
                f'{r["named"]}/{r["mutants"]} named</text>')
svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" '
       f'font-size="12"><rect width="100%" height="100%" fill="white"/>'
       f'<text x="{w / 2}" y="20" text-anchor="middle" font-size="14">fiatlux check: median time '
       f'per submission by quality</text>'
       f'<line x1="{pad}" y1="{h - pad}" x2="{w - pad}" y2="{h - pad}" stroke="black"/>'
       + "".join(bars) + "</svg>\n")
(root / "docs/quality.svg").write_text(svg)
print(f"{len(cases)} submissions per level; plot: docs/quality.svg")
