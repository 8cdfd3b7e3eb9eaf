#!/usr/bin/env python3
"""Checks on `fiatlux grade` outputs, for the grade tests.

compare.py same-reports A B     every student's report.json (timings aside) and report.txt agree
compare.py same-summary A B     summary.json and summary.csv are identical
compare.py identical A B        byte for byte: every report.json apart from its timings object, and
                                every report.txt and prairielearn.json; the measured cost is in timings
compare.py expect CORPUS OUT    every submission has a row; hostile ones match their `expect`
                                ERE ("verdict: error"), the reference and correct_* pass, mutants fail
compare.py complete OUT N       OUT's summary has N rows, none pending, every report.json parses
compare.py whole OUT            every report.json and summary file parses (nothing half-written)
"""
import csv, json, os, re, sys


def load(path):
    with open(path) as f:
        return json.load(f)


# The check's timings and the shader's measured cost (informative, never scored) vary by run.
TIMED = {"timings", "wall_ms_per_mpixel", "query_ms_per_mpixel"}


def drop_timings(x):
    if isinstance(x, dict):
        return {k: drop_timings(v) for k, v in x.items() if k not in TIMED}
    if isinstance(x, list):
        return [drop_timings(v) for v in x]
    return x


def students(out):
    return sorted(d for d in os.listdir(out) if os.path.isfile(os.path.join(out, d, "report.json")))


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def same_reports(a, b):
    sa, sb = students(a), students(b)
    if sa != sb:
        fail(f"different students: {sorted(set(sa) ^ set(sb))}")
    for s in sa:
        ra, rb = (drop_timings(load(os.path.join(d, s, "report.json"))) for d in (a, b))
        if ra != rb:
            keys = [k for k in set(ra) | set(rb) if ra.get(k) != rb.get(k)]
            fail(f"{s}: report.json differs in {keys}")
        ta, tb = (os.path.join(d, s, "report.txt") for d in (a, b))
        untimed = lambda p: re.sub(r"fragment [0-9.]+ ms per million", "fragment ms per million",
                                   open(p).read())
        if os.path.exists(ta) and untimed(ta) != untimed(tb):
            fail(f"{s}: report.txt differs")
    print(f"ok: {len(sa)} reports agree, timings aside")


TIMINGS_BLOCK = re.compile(r'^  "timings": \{\n(?:    .*\n)*?  \},?\n', re.M)


def identical(a, b):
    sa, sb = students(a), students(b)
    if sa != sb:
        fail(f"different students: {sorted(set(sa) ^ set(sb))}")
    timed = 0
    for s in sa:
        texts = []
        for d in (a, b):
            raw = open(os.path.join(d, s, "report.json"), "rb").read().decode()
            rep = json.loads(raw)
            cost = rep.get("cost") or {}
            fragment = cost.get("fragment") or {}
            if any(k in fragment for k in ("wall_ms_per_mpixel", "query_ms_per_mpixel")):
                fail(f"{s}: the measured cost is outside timings")
            timed += "fragment_wall_ms_per_mpixel" in rep.get("timings", {})
            stripped, n = TIMINGS_BLOCK.subn("", raw)
            if n != 1:
                fail(f"{s}: report.json has {n} timings objects")
            texts.append(stripped)
        if texts[0] != texts[1]:
            fail(f"{s}: report.json differs outside timings")
        for f in ("report.txt", "prairielearn.json"):
            pa, pb = (os.path.join(d, s, f) for d in (a, b))
            if os.path.exists(pa) and open(pa, "rb").read() != open(pb, "rb").read():
                fail(f"{s}: {f} differs")
    if not timed:
        fail("no report measured the fragment's cost: nothing was compared")
    print(f"ok: {len(sa)} reports byte-identical apart from timings ({timed // 2} timed)")


def same_summary(a, b):
    for name in ("summary.json", "summary.csv"):
        if open(os.path.join(a, name)).read() != open(os.path.join(b, name)).read():
            fail(f"{name} differs between {a} and {b}")
    print("ok: summaries identical")


def rows(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        return {r["name"]: r for r in csv.DictReader(f)}


def expect(corpus, out):
    table = rows(out)
    names = sorted(os.listdir(corpus))
    missing = [n for n in names if n not in table]
    if missing:
        fail(f"no result for {missing}")
    for n in names:
        r = table[n]
        reason = r["error"]
        report = os.path.join(out, n, "report.json")
        if not reason and os.path.isfile(report):
            reason = load(report).get("fail_reason", "")
        got = f"{r['verdict']}: {reason}"
        exp_file = os.path.join(corpus, n, "expect")
        if os.path.exists(exp_file):
            pattern = open(exp_file).read().strip()
            if not re.search(pattern, got):
                fail(f"{n}: got '{got}', expected /{pattern}/")
        elif n == "reference" or n.startswith("mutant_correct_"):
            if r["verdict"] != "pass":
                fail(f"{n}: a correct pair got '{got}'")
        elif r["verdict"] != "fail":
            fail(f"{n}: a mutant got '{got}', expected fail")
        if not os.path.isfile(os.path.join(out, n, "report.json")):
            fail(f"{n}: no report.json")
    print(f"ok: {len(names)} submissions, each with the expected result")


def complete(out, n):
    s = load(os.path.join(out, "summary.json"))
    if len(s["students"]) != int(n) or s["pending"]:
        fail(f"{out}: {len(s['students'])} rows, pending {s['pending']}, expected {n} rows")
    whole(out)


def whole(out):
    count = 0
    for root, _, files in os.walk(out):
        for f in files:
            if f.startswith(".fiatlux-tmp."):
                continue  # a killed writer's temporary: never read, removed by the next run
            if f.endswith(".json"):
                load(os.path.join(root, f))
                count += 1
    print(f"ok: {count} JSON files whole")


if __name__ == "__main__":
    cmd, *args = sys.argv[1:]
    {"same-reports": same_reports, "same-summary": same_summary, "expect": expect,
     "complete": complete, "whole": whole, "identical": identical}[cmd](*args)
