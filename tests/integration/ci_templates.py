#!/usr/bin/env python3
"""The CI and editor integrations, exercised locally.

action.yml (GitHub composite action), integrations/gitlab/fiatlux-lint.gitlab-ci.yml (GitLab CI
template), integrations/vscode/tasks.json (problem matcher) and the YAML snippets of
docs/INTEGRATIONS.md: each file's syntax is parsed and its required keys checked, then its shell
commands run here, as the CI service would run them, against the fiatlux binary under test, on a
passing pair, failing pairs and bad input; their outputs (annotations, SARIF, JUnit) are checked.

Usage: ci_templates.py FIATLUX SOURCE_DIR WORK_DIR
"""
import json
import os
import re
import shutil
import stat
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

FIATLUX, SRC, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print(f"FAIL: {what}", file=sys.stderr)
    return cond


def load_yaml(path):
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def bin_dir_with_fiatlux(path):
    fresh_dir(path)
    os.symlink(FIATLUX, os.path.join(path, "fiatlux"))
    return path


def workspace(name):
    """A job's checkout: the reference pair, the slides' broken pair, the sample project."""
    ws = fresh_dir(os.path.join(WORK, name))
    shutil.copytree(os.path.join(SRC, "shaders"), os.path.join(ws, "shaders"))
    shutil.copytree(os.path.join(SRC, "tests/integration/sample-project"), os.path.join(ws, "sample"))
    return ws


def write_exe(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)


# ---------------------------------------------------------------------------------------------
# GitHub: action.yml
EXPR = re.compile(r"\$\{\{\s*(.*?)\s*\}\}")


def validate_action(action):
    for key in ("name", "description", "runs", "inputs"):
        check(key in action, f"action.yml: no '{key}'")
    runs = action.get("runs", {})
    check(runs.get("using") == "composite", "action.yml: runs.using is not 'composite'")
    inputs = action.get("inputs", {})
    for name, spec in inputs.items():
        check("description" in spec, f"action.yml: input '{name}' has no description")
        if spec.get("required"):
            check("default" not in spec, f"action.yml: required input '{name}' has a default")
    steps = runs.get("steps", [])
    check(steps, "action.yml: no steps")
    ids = set()
    for i, step in enumerate(steps):
        where = f"action.yml: step {i + 1} ({step.get('name', '?')})"
        check(("run" in step) != ("uses" in step), f"{where}: needs exactly one of run and uses")
        if "run" in step:
            check(step.get("shell") in ("bash", "sh", "pwsh", "python"),
                  f"{where}: a composite run step needs a shell")
        if "uses" in step:
            check(re.fullmatch(r"[\w.-]+/[\w./-]+@[\w.-]+", step["uses"]) is not None,
                  f"{where}: uses '{step['uses']}' is not owner/repo@ref")
        if "id" in step:
            ids.add(step["id"])
    # Every expression names a declared input, a step that exists (before it) or a github field.
    text = yaml.safe_dump(action)
    for expr in EXPR.findall(text):
        for ref in re.findall(r"\binputs\.([\w-]+)", expr):
            check(ref in inputs, f"action.yml: ${{{{ {expr} }}}} names undeclared input '{ref}'")
        for ref in re.findall(r"\bsteps\.([\w-]+)\.outputs", expr):
            check(ref in ids, f"action.yml: ${{{{ {expr} }}}} names unknown step '{ref}'")
    # Inputs reach the shell through env only (no ${{ }} inside run: no script injection).
    for step in steps:
        check(not EXPR.search(step.get("run", "")),
              f"action.yml: step '{step.get('name')}' expands ${{{{ }}}} inside run")
    for name, out in action.get("outputs", {}).items():
        check("value" in out, f"action.yml: output '{name}' has no value")


def expand(value, inputs, step_outputs, action_path):
    def one(m):
        expr = m.group(1)
        if expr == "github.action_path":
            return action_path
        if (mi := re.fullmatch(r"inputs\.([\w-]+)", expr)):
            return inputs[mi.group(1)]
        if (ms := re.fullmatch(r"steps\.([\w-]+)\.outputs\.([\w-]+)", expr)):
            return step_outputs.get(ms.group(1), {}).get(ms.group(2), "")
        raise ValueError(f"unhandled expression {expr}")
    return EXPR.sub(one, str(value))


def run_action(action, with_inputs, ws, path):
    """Runs the composite action's run steps as the runner does (bash -eo pipefail, env from
    ${{ }} expressions, GITHUB_OUTPUT), stopping at the first failing step. `uses` steps are
    skipped (they are other actions). Returns [(step name, rc, stdout+stderr)], step outputs."""
    inputs = {n: str(s.get("default", "")) for n, s in action["inputs"].items()}
    inputs.update(with_inputs)
    for n, s in action["inputs"].items():
        check(not s.get("required") or n in with_inputs, f"test bug: required input {n} not given")
    outputs, results = {}, []
    for i, step in enumerate(action["runs"]["steps"]):
        if "run" not in step:
            continue
        out_file = os.path.join(WORK, f"github_output_{i}")
        open(out_file, "w").close()
        env = {"PATH": path, "HOME": os.environ.get("HOME", "/root"), "GITHUB_OUTPUT": out_file,
               "RUNNER_TEMP": fresh_dir(os.path.join(WORK, "runner_temp")), "NO_COLOR": "1"}
        for k, v in step.get("env", {}).items():
            env[k] = expand(v, inputs, outputs, SRC)
        shell = ["bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", step["run"]]
        p = subprocess.run(shell, cwd=ws, env=env, capture_output=True, text=True, timeout=120)
        results.append((step.get("name"), p.returncode, p.stdout + p.stderr))
        with open(out_file, encoding="utf-8") as f:
            pairs = [line.split("=", 1) for line in f.read().splitlines() if "=" in line]
        if "id" in step:
            outputs[step["id"]] = dict(pairs)
        if p.returncode != 0:
            break
    return results, outputs


def test_action():
    action = load_yaml(os.path.join(SRC, "action.yml"))
    validate_action(action)
    path = bin_dir_with_fiatlux(os.path.join(WORK, "bin")) + ":/usr/bin:/bin"

    # The reference pair: every step passes, no annotation, an empty SARIF run.
    ws = workspace("gh_ref")
    res, out = run_action(action, {"vertex": "shaders/reference/shader.vert",
                                   "fragment": "shaders/reference/shader.frag"}, ws, path)
    check([r[1] for r in res] == [0, 0, 0], f"github reference: step exits {[r[:2] for r in res]}")
    check("fiatlux: using" in res[0][2], f"github install step did not find fiatlux: {res[0][2]}")
    check(out.get("lint", {}).get("status") == "0", f"github reference: outputs {out}")
    check("::error" not in res[1][2], "github reference: an error annotation")
    sarif_path = os.path.join(ws, out.get("lint", {}).get("sarif", "missing"))
    if check(os.path.isfile(sarif_path), "github reference: no SARIF file"):
        sarif = json.load(open(sarif_path, encoding="utf-8"))
        check(sarif.get("version") == "2.1.0", "github reference: SARIF version")
        check(sarif["runs"][0]["results"] == [], "github reference: SARIF has results")

    # The slides' pair: annotations at file/line/col, SARIF results, and the job fails.
    ws = workspace("gh_slides")
    res, out = run_action(action, {"vertex": "shaders/examples/seed-slides/shader.vert",
                                   "fragment": "shaders/examples/seed-slides/shader.frag",
                                   "sarif": "out/lint.sarif"}, ws, path)
    check([r[1] for r in res] == [0, 0, 1], f"github slides: step exits {[r[:2] for r in res]}")
    check(out.get("lint", {}).get("status") == "1", f"github slides: outputs {out}")
    log = res[1][2] if len(res) > 1 else ""
    check(re.search(r"^::error file=shaders/examples/seed-slides/shader\.vert,line=16,col=14,"
                    r"title=varying-bool::", log, re.M),
          f"github slides: no annotation for shader.vert:16:14 in\n{log}")
    # out/ does not exist: the step must fail or create it; fiatlux's redirect needs the folder.
    sarif_path = os.path.join(ws, "out/lint.sarif")
    if os.path.isfile(sarif_path):
        results = json.load(open(sarif_path, encoding="utf-8"))["runs"][0]["results"]
        check(any(r["ruleId"] == "varying-bool" for r in results), "github slides: SARIF lacks varying-bool")
    else:
        check(False, "github slides: no SARIF at out/lint.sarif")

    # Host code: a misspelt lookup in the sample project is annotated at the C++ line.
    ws = workspace("gh_host")
    main = os.path.join(ws, "sample/src/main.cpp")
    text = open(main, encoding="utf-8").read()
    open(main, "w", encoding="utf-8").write(text.replace('"material.diffuse"', '"material.difuse"'))
    line = next(i + 1 for i, l in enumerate(text.splitlines()) if '"material.diffuse"' in l)
    res, out = run_action(action, {"vertex": "sample/shaders/shader.vert",
                                   "fragment": "sample/shaders/shader.frag",
                                   "host": "sample/src"}, ws, path)
    check([r[1] for r in res] == [0, 0, 1], f"github host: step exits {[r[:2] for r in res]}")
    log = res[1][2] if len(res) > 1 else ""
    check(re.search(rf"^::error file=sample/src/main\.cpp,line={line},", log, re.M),
          f"github host: no annotation at main.cpp:{line} in\n{log}")

    # Bad input: a missing shader stops the lint step with exit 2 and an error annotation.
    ws = workspace("gh_missing")
    res, out = run_action(action, {"vertex": "nope.vert", "fragment": "shaders/reference/shader.frag"},
                          ws, path)
    check([r[1] for r in res] == [0, 2], f"github missing: step exits {[r[:2] for r in res]}")
    check(len(res) > 1 and "nope.vert" in res[1][2] and "::error::fiatlux lint could not run" in res[1][2],
          f"github missing: {res}")

    # The install step without fiatlux on PATH: a .deb that is not there is refused; a .deb is
    # handed to apt-get by its absolute path (apt-get stubbed: nothing is installed here).
    stubs = fresh_dir(os.path.join(WORK, "stubs"))
    log = os.path.join(WORK, "apt-get.log")
    write_exe(os.path.join(stubs, "apt-get"),
              f"#!/bin/sh\necho \"$@\" >>'{log}'\n"
              f"case \"$*\" in *install*) printf '#!/bin/sh\\necho fiatlux stub\\n' >'{stubs}/fiatlux';"
              f" chmod +x '{stubs}/fiatlux';; esac\n")
    install = [s for s in action["runs"]["steps"] if s.get("name") == "Install fiatlux"][0]
    for deb, want_rc in (("missing.deb", 2), ("pkg/fiatlux_0.1.0_amd64.deb", 0)):
        ws = workspace("gh_install")
        os.makedirs(os.path.join(ws, "pkg"))
        open(os.path.join(ws, "pkg/fiatlux_0.1.0_amd64.deb"), "w").close()
        one = {"inputs": action["inputs"], "runs": {"steps": [install]}}
        res, _ = run_action(one, {"vertex": "v", "fragment": "f", "deb": deb}, ws,
                            stubs + ":/usr/bin:/bin")
        check(res and res[0][1] == want_rc, f"github install {deb}: {res}")
    apt = open(log, encoding="utf-8").read() if os.path.exists(log) else ""
    check(f"install -y --no-install-recommends {ws}/pkg/fiatlux_0.1.0_amd64.deb" in apt,
          f"github install: apt-get was not given the .deb's path: {apt!r}")


# ---------------------------------------------------------------------------------------------
# GitLab: the CI template
def resolve_extends(doc, name):
    job = dict(doc[name])
    parent = job.pop("extends", None)
    if parent:
        base = resolve_extends(doc, parent)
        for k, v in job.items():
            base[k] = {**base[k], **v} if isinstance(v, dict) and isinstance(base.get(k), dict) else v
        job = base
    return job


def test_gitlab():
    path = os.path.join(SRC, "integrations/gitlab/fiatlux-lint.gitlab-ci.yml")
    doc = load_yaml(path)
    jobs = [k for k in doc if not k.startswith(".") and isinstance(doc[k], dict)]
    check(jobs == ["fiatlux"], f"gitlab: jobs {jobs}, expected ['fiatlux']")
    job = resolve_extends(doc, "fiatlux")
    for key in ("image", "script", "artifacts", "variables", "stage"):
        check(key in job, f"gitlab: the job has no '{key}'")
    for key in ("before_script", "script"):
        check(all(isinstance(line, str) for line in job.get(key, [])), f"gitlab: {key} is not a list of strings")
    junit = job.get("artifacts", {}).get("reports", {}).get("junit")
    check(junit == "fiatlux-junit.xml", f"gitlab: artifacts:reports:junit is {junit!r}")
    check(job.get("artifacts", {}).get("when") == "always", "gitlab: artifacts not kept when the job fails")
    script = "\n".join(job.get("before_script", []) + job.get("script", []))
    variables = job.get("variables", {})
    for var in set(re.findall(r"\$\{?(FIATLUX_\w+)", script)):
        check(var in variables, f"gitlab: the script uses ${var}, which the template does not define")

    fl_path = bin_dir_with_fiatlux(os.path.join(WORK, "bin")) + ":/usr/bin:/bin"

    def run_job(ws, overrides, shell, path=fl_path):
        env = {k: str(v) for k, v in variables.items()}
        env.update(overrides)
        env.update({"PATH": path, "HOME": os.environ.get("HOME", "/root"), "CI": "true", "NO_COLOR": "1"})
        # The runner runs before_script then script in one shell that stops at a failing line.
        argv = [shell, "-e", "-c", script] if shell == "sh" else [shell, "-eo", "pipefail", "-c", script]
        return subprocess.run(argv, cwd=ws, env=env, capture_output=True, text=True, timeout=180)

    def junit_of(ws):
        f = os.path.join(ws, "fiatlux-junit.xml")
        return ET.parse(f).getroot() if check(os.path.isfile(f), f"gitlab: no JUnit in {ws}") else None

    for shell in ("bash", "sh"):  # the image's shell: bash, or sh where an image has no bash
        ws = workspace(f"gl_ref_{shell}")
        p = run_job(ws, {"FIATLUX_VERT": "shaders/reference/shader.vert",
                         "FIATLUX_FRAG": "shaders/reference/shader.frag"}, shell)
        check(p.returncode == 0, f"gitlab reference ({shell}): exit {p.returncode}\n{p.stdout}{p.stderr}")
        root = junit_of(ws)
        if root is not None:
            check(root.tag == "testsuites" and int(root.get("tests", 0)) >= 5 and root.get("failures") == "0",
                  f"gitlab reference ({shell}): JUnit {root.attrib}")
            check(any(tc.get("name") == "lint" for tc in root.iter("testcase")), "gitlab: no lint testcase")
        check(os.path.isfile(os.path.join(ws, "fiatlux-report.html")), "gitlab reference: no HTML report")

    # The bundled student's pair fails a term: exit 1, the JUnit names the mistake.
    ws = workspace("gl_student")
    p = run_job(ws, {"FIATLUX_VERT": "shaders/examples/student/shader.vert",
                     "FIATLUX_FRAG": "shaders/examples/student/shader.frag"}, "bash")
    check(p.returncode == 1, f"gitlab student: exit {p.returncode}\n{p.stdout}{p.stderr}")
    root = junit_of(ws)
    if root is not None:
        types = [f.get("type") for f in root.iter("failure")]
        check("attenuation_linear" in types, f"gitlab student: failure types {types}")

    # The slides' pair has lint errors: printed GCC-style, and the JUnit's lint testcase fails.
    ws = workspace("gl_slides")
    p = run_job(ws, {"FIATLUX_VERT": "shaders/examples/seed-slides/shader.vert",
                     "FIATLUX_FRAG": "shaders/examples/seed-slides/shader.frag"}, "bash")
    check(p.returncode == 1, f"gitlab slides: exit {p.returncode}")
    check(re.search(r"^shaders/examples/seed-slides/shader\.vert:16:14: error: .*\[varying-bool\]$",
                    p.stdout, re.M), f"gitlab slides: no GCC-style diagnostic in\n{p.stdout}")
    root = junit_of(ws)
    if root is not None:
        lint = [tc for tc in root.iter("testcase") if tc.get("name") == "lint"]
        check(lint and lint[0].find("failure") is not None, "gitlab slides: the lint testcase passes")

    # Host code and the spec variable, passing.
    ws = workspace("gl_host")
    p = run_job(ws, {"FIATLUX_VERT": "sample/shaders/shader.vert", "FIATLUX_FRAG": "sample/shaders/shader.frag",
                     "FIATLUX_HOST": "sample/src", "FIATLUX_SPEC": os.path.join(SRC, "specs/cse167.json")}, "sh")
    check(p.returncode == 0 and "0 errors, 0 warnings" in p.stdout,
          f"gitlab host: exit {p.returncode}\n{p.stdout}{p.stderr}")

    # No fiatlux and no FIATLUX_DEB: the job stops with a message, exit 2.
    ws = workspace("gl_none")
    p = run_job(ws, {"FIATLUX_VERT": "a.vert", "FIATLUX_FRAG": "a.frag"}, "sh", path="/usr/bin:/bin")
    check(p.returncode == 2 and "FIATLUX_DEB is empty" in p.stderr, f"gitlab no fiatlux: {p.returncode} {p.stderr}")


# ---------------------------------------------------------------------------------------------
# VS Code: the problem matcher reads fiatlux's text output.
def js_regex_to_python(rx):
    check("(?<" not in rx and "\\p{" not in rx, "vscode: the regexp uses syntax this test cannot translate")
    return re.compile(rx)


def test_vscode():
    tasks = json.load(open(os.path.join(SRC, "integrations/vscode/tasks.json"), encoding="utf-8"))
    check(tasks.get("version") == "2.0.0", "vscode: tasks.json version")
    matcher = tasks["tasks"][0]["problemMatcher"]
    pattern = matcher["pattern"]
    rx = js_regex_to_python(pattern["regexp"])
    ws = workspace("vscode")
    p = subprocess.run([FIATLUX, "lint", "shaders/examples/seed-slides/shader.vert",
                        "shaders/examples/seed-slides/shader.frag"], cwd=ws, capture_output=True, text=True,
                       env={"NO_COLOR": "1", "PATH": "/usr/bin:/bin"})
    lines = p.stdout.splitlines()
    diags = [l for l in lines if re.match(r"^\S+:\d+:\d+: (error|warning|note): ", l)]
    check(len(diags) >= 5, f"vscode: too few diagnostics to test ({len(diags)})")
    for l in lines:
        m = rx.match(l)
        if l in diags:
            if check(m is not None, f"vscode: the matcher misses {l!r}"):
                f, ln, col = l.split(":")[:3]
                check(m.group(pattern["file"]) == f and m.group(pattern["line"]) == ln
                      and m.group(pattern["column"]) == col, f"vscode: wrong location from {l!r}")
                check(m.group(pattern["severity"]) in ("error", "warning", "note"), f"vscode: severity of {l!r}")
                check(m.group(pattern["code"]) and l.endswith(f"[{m.group(pattern['code'])}]"),
                      f"vscode: rule id of {l!r}")
                check(not m.group(pattern["message"]).endswith("]"), f"vscode: message keeps the rule id: {l!r}")
        else:
            check(m is None, f"vscode: the matcher takes a non-diagnostic line {l!r}")
    # An input error on stderr ("fiatlux: FILE:L:C: error: ...") is matched with the file alone.
    bad = os.path.join(ws, "bad.json")
    open(bad, "w").write("{ \"version\": \n")
    p = subprocess.run([FIATLUX, "lint", "--spec", bad, "shaders/reference/shader.vert",
                        "shaders/reference/shader.frag"], cwd=ws, capture_output=True, text=True)
    first = p.stderr.splitlines()[0] if p.stderr else ""
    m = rx.match(first)
    check(p.returncode == 2 and m is not None and m.group(pattern["file"]) == bad,
          f"vscode: the matcher on {first!r}")
    # docs/INTEGRATIONS.md shows the same regexp.
    doc = open(os.path.join(SRC, "docs/INTEGRATIONS.md"), encoding="utf-8").read()
    check(json.dumps(pattern["regexp"]) in doc, "vscode: docs/INTEGRATIONS.md shows another regexp")


# ---------------------------------------------------------------------------------------------
# The snippets users copy from docs/INTEGRATIONS.md parse and use only what the templates define.
def test_doc_snippets():
    doc = open(os.path.join(SRC, "docs/INTEGRATIONS.md"), encoding="utf-8").read()
    blocks = re.findall(r"```ya?ml\n(.*?)```", doc, re.S)
    check(len(blocks) >= 3, f"docs: {len(blocks)} YAML snippets, expected the workflow, GitLab, pre-commit")
    action = load_yaml(os.path.join(SRC, "action.yml"))
    hooks = {h["id"] for h in load_yaml(os.path.join(SRC, ".pre-commit-hooks.yaml"))}
    gitlab = load_yaml(os.path.join(SRC, "integrations/gitlab/fiatlux-lint.gitlab-ci.yml"))
    seen = set()
    for text in blocks:
        try:
            snippet = yaml.safe_load(text)
        except yaml.YAMLError as e:
            check(False, f"docs: a YAML snippet does not parse: {e}")
            continue
        for job in (snippet.get("jobs") or {}).values() if isinstance(snippet, dict) else []:
            for step in job.get("steps", []):
                if re.search(r"/fiatlux@", step.get("uses", "")):
                    seen.add("github")
                    given = set(step.get("with", {}))
                    check(given <= set(action["inputs"]), f"docs: unknown action inputs {given - set(action['inputs'])}")
                    need = {n for n, s in action["inputs"].items() if s.get("required")}
                    check(need <= given, f"docs: the workflow lacks inputs {need - given}")
        if isinstance(snippet, dict) and "include" in snippet:
            seen.add("gitlab")
            inc = json.dumps(snippet["include"])
            check("fiatlux-lint.gitlab-ci.yml" in inc, "docs: the GitLab include names another file")
            for k, v in snippet.items():
                if isinstance(v, dict) and k != "include":
                    check(k in gitlab, f"docs: GitLab job '{k}' is not the template's")
                    unknown = set(v.get("variables", {})) - set(gitlab[".fiatlux"]["variables"])
                    check(not unknown, f"docs: GitLab variables the template lacks: {unknown}")
        if isinstance(snippet, dict) and "repos" in snippet:
            seen.add("pre-commit")
            for repo in snippet["repos"]:
                for hook in repo.get("hooks", []):
                    check(hook["id"] in hooks, f"docs: pre-commit hook {hook['id']} is not defined")
    check(seen == {"github", "gitlab", "pre-commit"}, f"docs: snippets found for {sorted(seen)}")


def main():
    fresh_dir(WORK)
    for test in (test_action, test_gitlab, test_vscode, test_doc_snippets):
        before = len(FAILURES)
        try:
            test()
        except Exception as e:  # a crash is a failure with its reason
            check(False, f"{test.__name__}: {type(e).__name__}: {e}")
        print(f"{test.__name__}: {'ok' if len(FAILURES) == before else 'FAILED'}")
    if FAILURES:
        print(f"{len(FAILURES)} failure(s)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
