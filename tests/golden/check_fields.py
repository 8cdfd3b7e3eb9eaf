#!/usr/bin/python3
"""Field-level checks of real report files against what each platform reads:
`check_fields.py KIND FILE` with KIND gradescope, prairielearn, junit, sarif or github. Prints
each problem and exits 1 if there is one. The lists are the platforms' documented formats:
Gradescope's autograder specification, PrairieLearn's external-grading results, the JUnit XML
that GitLab and the GitHub test-report actions parse, the SARIF subset GitHub code scanning
requires, and GitHub's workflow-command syntax."""
import json
import re
import sys
import xml.etree.ElementTree as ET

kind, path = sys.argv[1], sys.argv[2]
problems = []


def need(cond, what):
    if not cond:
        problems.append(what)


def gradescope(d):
    top = {"score", "execution_time", "output", "output_format", "test_output_format",
           "test_name_format", "visibility", "stdout_visibility", "extra_data", "tests",
           "leaderboard"}
    test = {"score", "max_score", "status", "name", "name_format", "number", "output",
            "output_format", "tags", "visibility", "extra_data"}
    formats = {"text", "html", "simple_format", "md", "ansi"}
    need(set(d) <= top, f"unknown top-level fields {set(d) - top}")
    need(isinstance(d.get("score"), (int, float)), "no numeric score")
    need(isinstance(d.get("execution_time"), (int, float)), "no numeric execution_time")
    need(d.get("output_format") in formats, "bad output_format")
    need(isinstance(d.get("tests"), list) and d["tests"], "no tests")
    total = 0
    for t in d.get("tests", []):
        need(set(t) <= test, f"unknown test fields {set(t) - test}")
        for k in ("name", "score", "max_score", "status", "output", "output_format"):
            need(k in t, f"test without {k}: {t.get('name')}")
        need(t.get("status") in ("passed", "failed"), f"bad status {t.get('status')}")
        need(t.get("output_format") in formats, "bad test output_format")
        need(t.get("visibility", "visible") in ("hidden", "after_due_date", "after_published",
                                                "visible"), "bad visibility")
        need(isinstance(t.get("tags", []), list), "tags not a list")
        need(0 <= t.get("score", 0) <= t.get("max_score", 0), f"score out of range: {t.get('name')}")
        total += t.get("score", 0)
    need(abs(total - d.get("score", -1)) < 1e-9, "score is not the tests' sum")


def prairielearn(d):
    need(len(open(path, "rb").read()) <= 1_000_000, "over PrairieLearn's 1 MB limit")
    top = {"gradable", "score", "message", "output", "images", "tests", "format_errors"}
    need(set(d) <= top, f"unknown fields {set(d) - top}")
    need(isinstance(d.get("gradable"), bool), "gradable not a boolean")
    if d.get("gradable", True):
        need(isinstance(d.get("score"), (int, float)) and 0 <= d["score"] <= 1, "score not in [0, 1]")
    else:
        need(bool(d.get("format_errors")), "not gradable, and no format_errors say why")
    for img in d.get("images", []) + [i for t in d.get("tests", []) for i in t.get("images", [])]:
        need(set(img) <= {"label", "url"} and "url" in img, f"bad image {set(img)}")
        need(img.get("url", "").startswith("data:image/"), "an image that is not a data: URL")
    for t in d.get("tests", []):
        need(set(t) <= {"name", "description", "points", "max_points", "message", "output",
                        "images"}, f"unknown test fields {set(t)}")
        need("name" in t and "points" in t and "max_points" in t, "test without name/points")
        need(0 <= t.get("points", 0) <= t.get("max_points", 0), f"points out of range: {t.get('name')}")


def junit(root):
    need(root.tag == "testsuites", "root is not <testsuites>")
    for suite in root.iter("testsuite"):
        for a in ("name", "tests", "failures", "errors", "skipped", "time"):
            need(a in suite.attrib, f"testsuite without {a}")
        cases = suite.findall("testcase")
        need(int(suite.get("tests", -1)) == len(cases), "tests= is not the number of testcases")
        need(int(suite.get("failures", -1)) == sum(len(c.findall("failure")) for c in cases),
             "failures= does not count the failures")
        need(int(suite.get("skipped", -1)) == sum(len(c.findall("skipped")) for c in cases),
             "skipped= does not count the skipped")
        need(int(suite.get("errors", -1)) == sum(len(c.findall("error")) for c in cases),
             "errors= does not count the errors")
        for c in cases:
            for a in ("classname", "name", "time"):
                need(a in c.attrib, f"testcase without {a}")
            float(c.get("time", "0"))
            for f in c.findall("failure"):
                need("message" in f.attrib and "type" in f.attrib, "failure without message/type")


def sarif(d):
    need(d.get("version") == "2.1.0", "version is not 2.1.0")
    need("$schema" in d, "no $schema")
    for run in d.get("runs", []):
        driver = run.get("tool", {}).get("driver", {})
        need(bool(driver.get("name")), "no tool.driver.name")
        ids = [r.get("id") for r in driver.get("rules", [])]
        need(all(ids), "a rule without id")
        for r in driver.get("rules", []):
            need(r.get("defaultConfiguration", {}).get("level") in ("error", "warning", "note"),
                 "rule level")
            for k in ("shortDescription", "fullDescription", "help"):
                need(bool(r.get(k, {}).get("text")), f"rule {r.get('id')} without {k}")
        for res in run.get("results", []):
            need(res.get("ruleId") in ids, f"result rule {res.get('ruleId')} not in the rules")
            need(bool(res.get("message", {}).get("text")), "result without message.text")
            need(res.get("level") in ("error", "warning", "note"), "result level")
            locs = res.get("locations", [])
            need(len(locs) >= 1, "result without locations")
            for loc in locs:
                phys = loc.get("physicalLocation", {})
                need(bool(phys.get("artifactLocation", {}).get("uri")), "no artifactLocation.uri")
                if "region" in phys:
                    need(phys["region"].get("startLine", 0) >= 1, "region.startLine < 1")


def github(lines):
    cmd = re.compile(r"^::(error|warning|notice)( (file|line|col|endLine|endColumn|title)=[^,:\r\n]*"
                     r"(,(file|line|col|endLine|endColumn|title)=[^,:\r\n]*)*)?::[^\r\n]*$")
    for line in lines:
        if line.startswith("exit "):
            continue
        need(bool(cmd.match(line)), f"not a workflow command: {line}")


if kind in ("gradescope", "prairielearn", "sarif"):
    globals()[kind](json.load(open(path)))
elif kind == "junit":
    junit(ET.parse(path).getroot())
elif kind == "github":
    github(open(path).read().splitlines())
for p in problems:
    print(f"{path}: {kind}: {p}")
sys.exit(1 if problems else 0)
