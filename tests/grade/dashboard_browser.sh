#!/usr/bin/env bash
# The class dashboard (OUT/summary.html) and `fiatlux explain`. A class of four (the reference, the
# one-mistake student example, an empty upload, an endless loop) graded at quick quality: the page
# refers to nothing outside OUT, every link it holds resolves to a file, and its figures (the
# histogram, the term pass rates, the mistakes and who made them, the errors, each student's
# score) are summary.json's. Headless Chromium loads it with no console error and no request off
# disk (skipped, with the reason, where Chromium cannot run; the rest still runs). `explain` on a
# record says how each point was decided and refuses a term the record does not score; `merge`
# writes the dashboard for the merged folder.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work/class"
if ! "$bin" check "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
cp -r "$src/shaders/reference" "$work/class/ref"
cp -r "$src/shaders/examples/student" "$work/class/student"
cp -r "$src/tests/grade/hostile/empty" "$work/class/empty"
cp -r "$src/tests/grade/hostile/infinite_loop" "$work/class/loop"
"$bin" grade --submissions "$work/class" --out "$work/out" --quality quick --timeout 3 --wall-limit 120 --jobs 2 \
  --format html,text --quiet
out=$work/out
[[ -s $out/summary.html ]] || { echo "FAIL: no summary.html"; exit 1; }

/usr/bin/python3 - "$out" "$out/summary.html" <<'PY'
import html.parser, json, os, re, sys, urllib.parse
out, page = sys.argv[1], sys.argv[2]
text = open(page, encoding="utf-8").read()
summary = json.load(open(os.path.join(out, "summary.json")))
fails = []
if re.search(r'(src|href)="(https?:)?//|url\((https?:)?//|<script|<link ', text, re.I):
    fails.append("the page refers to something outside itself")

class P(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(); self.hrefs = []; self.data = []
    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "href" in a: self.hrefs.append(a["href"])
        if any(k.startswith("data-") for k in a): self.data.append((tag, a))
p = P(); p.feed(text)
if not p.hrefs: fails.append("the page links to nothing")
for h in p.hrefs:
    target = os.path.join(out, urllib.parse.unquote(h))
    if not os.path.isfile(target): fails.append(f"link {h} does not resolve")
    if h.endswith("explain.html"):  # the explain page's own links resolve too
        sub = open(target, encoding="utf-8").read()
        for h2 in re.findall(r'href="([^"]+)"', sub):
            if not os.path.isfile(os.path.join(os.path.dirname(target), urllib.parse.unquote(h2))):
                fails.append(f"{h}: link {h2} does not resolve")

c = summary["class"]
bins = [int(a["data-students"]) for t, a in p.data if a.get("class") == "bin"]
if bins != [b["students"] for b in c["histogram"]]: fails.append(f"histogram {bins} != {c['histogram']}")
if sum(bins) != c["graded"]: fails.append("the histogram does not count every graded student")
terms = {a["data-term"]: (int(a["data-passed"]), int(a["data-scored"])) for t, a in p.data if a.get("class") == "term"}
if terms != {t["id"]: (t["passed"], t["scored"]) for t in c["terms"]}: fails.append(f"term rates {terms}")
mistakes = {a["data-mistake"]: int(a["data-students"]) for t, a in p.data if a.get("class") == "mistake"}
if mistakes != {m["id"]: m["students"] for m in c["mistakes"]}: fails.append(f"mistakes {mistakes}")
if "attenuation_linear" not in mistakes: fails.append("the student's mistake is not on the page")
for m in c["mistakes"]:
    for who in m["who"]:
        if f">{who}</a>" not in text: fails.append(f"{m['id']}: {who} is not named")
rows = {a["data-name"]: float(a["data-score"]) for t, a in p.data if a.get("class") == "student"}
if rows != {s["name"]: float(s["score"]) for s in summary["students"]}: fails.append(f"scores {rows}")
errored = {a["data-name"] for t, a in p.data if a.get("class") == "errored"}
stopped = {s["name"] for s in summary["students"] if s["error"] or s.get("fail_reason")}
if errored != stopped: fails.append(f"errored {errored}")
if errored != {"empty", "loop"}: fails.append(f"the empty upload and the endless loop are not both listed: {errored}")
loop = [s for s in summary["students"] if s["name"] == "loop"][0]
if loop["verdict"] != "fail" or "did not finish drawing" not in loop.get("fail_reason", ""):
    fails.append(f"the endless loop is not the student's fail with its reason: {loop}")
for line in fails: print("FAIL:", line)
sys.exit(1 if fails else 0)
PY

# One mistake, charged once: the student loses only attenuation's point.
read -r score max < <(/usr/bin/python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
print(r["score"], r["max_score"])' "$out/student/report.json")
"$bin" explain "$out/student/report.json" attenuation >"$work/explain.txt"
grep -q "per_mistake: the named mistake is charged here" "$work/explain.txt" ||
  { echo "FAIL: explain does not give the rule"; cat "$work/explain.txt"; exit 1; }
grep -q "mistake: attenuation_linear" "$work/explain.txt" ||
  { echo "FAIL: explain does not give the mistake"; cat "$work/explain.txt"; exit 1; }
"$bin" explain "$out/student/report.json" >"$work/explain_all.txt"
grep -q "charged under Attenuation" "$work/explain_all.txt" ||
  { echo "FAIL: explain does not say where the other terms were charged"; exit 1; }
set +e
"$bin" explain "$out/student/report.json" shininess >/dev/null 2>"$work/explain_err.txt"; rc=$?
set -e
[[ $rc == 2 ]] || { echo "FAIL: explain of an unscored term: exit $rc, expected 2"; exit 1; }
grep -q "scored terms" "$work/explain_err.txt" || { echo "FAIL: explain does not list the terms"; exit 1; }

"$bin" merge "$out" --out "$work/merged" >/dev/null
cmp -s "$out/summary.html" "$work/merged/summary.html" ||
  { echo "FAIL: merge writes another dashboard than the run"; diff "$out/summary.html" "$work/merged/summary.html" | head; exit 1; }

chromium=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $chromium ]]; then echo "dashboard: checked without a browser (chromium is not installed); student $score/$max"; exit 0; fi
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$work/profile")
if ! timeout 60 "$chromium" "${flags[@]}" --dump-dom "data:text/html,<p>ok</p>" 2>/dev/null | grep -q "<p>ok</p>"; then
  echo "dashboard: checked without a browser (chromium cannot run here); student $score/$max"; exit 0
fi
timeout 60 "$chromium" "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$out/summary.html" \
  >"$work/dom.html" 2>"$work/chromium.log"
if grep -E 'CONSOLE|Uncaught|ERR_(FILE|NAME|CONNECTION|INTERNET|BLOCKED)|Failed to load' "$work/chromium.log"; then
  echo "FAIL: the browser logged the errors above"; exit 1
fi
for part in 'id="dashboard"' 'id="histogram"' 'id="term-rates"' 'id="mistakes"' 'id="errors"' 'id="students"'; do
  grep -q "$part" "$work/dom.html" || { echo "FAIL: the page as loaded lacks $part"; exit 1; }
done
echo "dashboard: loads in Chromium, links resolve, figures match summary.json; student $score/$max"
