#!/usr/bin/python3
"""Normalises one fiatlux report for a golden comparison: usage `normalise.py FORMAT SRC_DIR`,
the report on stdin, the normalised text on stdout.

Kept out, because they vary between runs or machines and say nothing about the report:
  - the source folder (replaced by <src>), the fiatlux version, timings (zeroed), the shader's
    measured cost (its times zeroed, whether the driver's time query answered or not);
  - the GL renderer's strings (<renderer>);
  - rounding noise: the max error of a term that passes (every sample within tolerance; its size
    is the driver's float rounding) becomes <noise>, and every other float keeps 4 significant
    digits (the 17 digits of a measured colour end in the driver's last bits);
  - embedded images (data: URLs) and plot paths: the HTML keeps its structure and text (a digest,
    one element per line); the images are checked by the unit tests and the browser test.
"""
import json
import re
import sys

FORMAT, SRC = sys.argv[1], sys.argv[2].rstrip("/")
TIME_KEYS = {"lint_ms", "context_ms", "build_ms", "draw_ms", "evaluate_ms", "cost_ms", "total_ms",
             "execution_time"}
NOISE_KEYS = {"max_abs_error", "max_rel_error"}
COST_TIME_KEYS = {"wall_ms_per_mpixel", "query_ms_per_mpixel"}

FLOAT = re.compile(r"(?<![\w.])-?\d+\.\d{5,}(?:e[-+]?\d+)?|(?<![\w.])-?\d+(?:\.\d+)?e[-+]?\d+")


def round_float(v):
    return float(f"{v:.4g}")


def text(s):
    s = s.replace(SRC + "/", "<src>/").replace(SRC, "<src>")
    s = re.sub(r"renderer: [^\n]*", "renderer: <renderer>", s)
    s = re.sub(r"fragment [0-9.]+ ms per million", "fragment <time> ms per million", s)
    s = re.sub(r"(\b0 of [\d]+ samples failed[^;\n\"<]*); max error [-+0-9.e]+",
               r"\1; max error <noise>", s)
    return FLOAT.sub(lambda m: f"{round_float(float(m.group(0))):.4g}", s)


def walk(v, key=None, passing=False):
    if isinstance(v, dict):
        passing = passing or v.get("status") in ("pass", "passed") and "id" in v
        out = {}
        for k, x in v.items():
            if k in TIME_KEYS and isinstance(x, (int, float)) or k in COST_TIME_KEYS:
                out[k] = 0
            elif passing and (k in NOISE_KEYS or k == "worst"):
                out[k] = "<noise>"
            elif k == "url" and isinstance(x, str) and x.startswith("data:"):
                out[k] = x.split(",", 1)[0] + ",<base64>"
            elif k in ("renderer", "vendor", "version") and isinstance(x, str) and key == "renderer":
                out[k] = "<renderer>"
            else:
                out[k] = walk(x, k, passing)
        return out
    if isinstance(v, list):
        return [walk(x, key, passing) for x in v]
    if isinstance(v, float):
        return round_float(v)
    if isinstance(v, str):
        return text(v)
    return v


def sarif(d):
    d = walk(d)
    for run in d.get("runs", []):
        run["tool"]["driver"]["version"] = "<version>"
    return d


def html(s):
    s = re.sub(r'data:[\w/+.-]+;base64,[A-Za-z0-9+/=]+', "data:<base64>", s)
    s = re.sub(r"<style>.*?</style>", "<style/>", s, flags=re.S)
    s = re.sub(r'(<svg class="plot[^"]*"[^>]*>).*?</svg>', r"\1</svg>", s, flags=re.S)
    s = re.sub(r'(<svg class="legend-bar"[^>]*>).*?</svg>', r"\1</svg>", s, flags=re.S)
    s = re.sub(r"fiatlux [0-9][\w.]*", "fiatlux <version>", s)
    s = re.sub(r"rendered by [^<]*", "rendered by <renderer>", s)
    # A passing term's max error is rounding noise.
    s = re.sub(r'(<tr class="term pass".*?<td class="num">[^<]*</td><td>[^<]*</td><td class="num">)'
               r"[-+0-9.e]+", r"\1&lt;noise&gt;", s)
    s = text(s)
    return re.sub(r"(</(?:tr|div|p|figure|h[1-3]|section|article|header|thead|footer|pre)>)",
                  r"\1\n", s)


raw = sys.stdin.read()
if FORMAT in ("json", "gradescope", "prairielearn"):
    out = json.dumps(walk(json.loads(raw)), indent=2, sort_keys=True, ensure_ascii=False) + "\n"
elif FORMAT == "sarif":
    out = json.dumps(sarif(json.loads(raw)), indent=2, sort_keys=True, ensure_ascii=False) + "\n"
elif FORMAT == "junit":
    out = re.sub(r'time="[0-9.]+"', 'time="0"', text(raw))
elif FORMAT == "html":
    out = html(raw)
else:  # text, github
    out = text(raw)
sys.stdout.write(out)
