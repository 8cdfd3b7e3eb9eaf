#!/usr/bin/env python3
"""The seams' dependencies enforced: every `#include "seam/..."` under validator/ and probes/ must
be an edge of the allowed-dependency table, the fenced ```dependencies block of
docs/ARCHITECTURE.md (so the document and this test cannot disagree).

usage: check_includes.py ROOT [--doc FILE]
  ROOT  the repository (or a fixture tree shaped like it)
  --doc the document holding the table (default ROOT/docs/ARCHITECTURE.md)

Exit 0 when every edge is allowed; 1 naming each offending include as
`file:line: seam -> seam ("include")`, a seam folder the table has no row for, a table row naming a
seam that does not exist, a row that lets a `! seam ... -> seam` rule's seam reach its target, or a
cycle in the table; 2 when the table cannot be read.

A rule `~ seam -> seam ...` follows the includes themselves, header by header: no file of the
first seam may reach a header of the others, even through other seams' headers (report reads the
check's result and never sees a GL type), named as `file: seam reaches seam through a -> b`.

A seam's internal headers (`seam/internal/...`) are its own: an include of one from any other
seam, or from tests/, bench/ or fuzz/ outside `tests/unit/<seam>/`, fails as
`file:line: ... includes seam's internal header "include"`, even where the edge is allowed."""
import os
import re
import sys

SOURCE_SUFFIXES = (".cc", ".h", ".cpp", ".hpp", ".inc")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def parse_table(text, doc):
    """The ```dependencies block as ({seam: set(allowed seams)}, [(line, seams, target)]): rows
    `seam: dep dep ...`, and rules `! seam seam ... -> target` (none of those seams may reach
    target, even through others). Raises ValueError at doc:line."""
    table, never, unseen, inside, found = {}, [], [], False, False
    for n, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if not inside:
            if stripped == "```dependencies":
                inside, found = True, True
            continue
        if stripped == "```":
            inside = False
            continue
        stripped = stripped.split("#", 1)[0].strip()
        if not stripped:
            continue
        if stripped.startswith("~"):
            sources, arrow, targets = stripped[1:].partition("->")
            if not arrow or len(sources.split()) != 1 or not targets.split():
                raise ValueError(f"{doc}:{n}: a rule is '~ seam -> seam ...', not '{line.strip()}'")
            unseen.append((n, sources.strip(), targets.split()))
            continue
        if stripped.startswith("!"):
            sources, arrow, target = stripped[1:].partition("->")
            if not arrow or not sources.split() or len(target.split()) != 1:
                raise ValueError(f"{doc}:{n}: a rule is '! seam ... -> seam', not '{line.strip()}'")
            never.append((n, sources.split(), target.strip()))
            continue
        seam, colon, deps = stripped.partition(":")
        seam = seam.strip()
        if not colon or not re.fullmatch(r"[a-z_]+", seam):
            raise ValueError(f"{doc}:{n}: a table row is 'seam: dep dep ...', not '{line.strip()}'")
        if seam in table:
            raise ValueError(f"{doc}:{n}: seam '{seam}' has a second row")
        table[seam] = set(deps.split())
    if not found:
        raise ValueError(f"{doc}: no ```dependencies block")
    if inside:
        raise ValueError(f"{doc}: the ```dependencies block is not closed")
    return table, never, unseen


def reach(table, seam):
    """Every seam `seam` reaches through the table's edges."""
    seen, todo = set(), [seam]
    while todo:
        for dep in table.get(todo.pop(), ()):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


def find_cycle(table):
    """A cycle among the table's edges as a list of seams, or None."""
    state = {}

    def visit(seam, path):
        state[seam] = "open"
        for dep in sorted(table.get(seam, ())):
            if state.get(dep) == "open":
                return path[path.index(dep):] + [dep]
            if dep not in state:
                cycle = visit(dep, path + [dep])
                if cycle:
                    return cycle
        state[seam] = "done"
        return None

    for seam in sorted(table):
        if seam not in state:
            cycle = visit(seam, [seam])
            if cycle:
                return cycle
    return None


def seams_of(root):
    """{seam: its folder relative to root}: each folder under validator/, and probes/."""
    seams = {}
    validator = os.path.join(root, "validator")
    if os.path.isdir(validator):
        for name in sorted(os.listdir(validator)):
            if os.path.isdir(os.path.join(validator, name)):
                seams[name] = os.path.join("validator", name)
    if os.path.isdir(os.path.join(root, "probes")):
        seams["probes"] = "probes"
    return seams


def edges(root, seams):
    """Yield (file relative to root, line, from seam, to seam, include) for each cross-seam include."""
    for seam, folder in sorted(seams.items()):
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
            dirnames.sort()
            for name in sorted(filenames):
                if not name.endswith(SOURCE_SUFFIXES):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for n, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = m.group(1).split("/", 1)[0]
                        if "/" in m.group(1) and target in seams and target != seam:
                            yield rel, n, seam, target, m.group(1)


OUTSIDE_SEAMS = ("tests", "bench", "fuzz")


def internal_includes(root, seams):
    """Yield a problem for each include of another seam's internal header: from a seam's folder,
    or from tests/, bench/ and fuzz/ (tests/unit/<seam>/ may include its own seam's)."""
    folders = [(seam, folder) for seam, folder in sorted(seams.items())]
    folders += [(None, name) for name in OUTSIDE_SEAMS if os.path.isdir(os.path.join(root, name))]
    for seam, folder in folders:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
            rel_dir = os.path.relpath(dirpath, root).split(os.sep)
            if rel_dir == ["tests", "architecture"] and "fixture" in dirnames:
                dirnames.remove("fixture")  # this test's own fixture trees
            dirnames.sort()
            owner, who = seam, seam
            if seam is None:
                who = "/".join(rel_dir[:3]) if rel_dir[:2] == ["tests", "unit"] else rel_dir[0]
                if rel_dir[:2] == ["tests", "unit"] and len(rel_dir) > 2:
                    owner = rel_dir[2]
            for name in sorted(filenames):
                if not name.endswith(SOURCE_SUFFIXES):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                with open(path, encoding="utf-8", errors="replace") as f:
                    for n, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        parts = m.group(1).split("/")
                        if len(parts) > 2 and parts[1] == "internal" and parts[0] in seams and \
                                parts[0] != owner:
                            yield (f'{rel}:{n}: {who} includes {parts[0]}\'s internal header '
                                   f'"{m.group(1)}" (only {parts[0]} and tests/unit/{parts[0]} may)')


def header_path(root, seams, include):
    """The file an `#include "seam/..."` names, when it is one of the seams' headers."""
    seam = include.split("/", 1)[0]
    if seam not in seams or "/" not in include:
        return None
    path = os.path.join(root, os.path.dirname(seams[seam]), include) if seam != "probes" else \
        os.path.join(root, include)
    return path if os.path.isfile(path) else None


def hidden_reach(root, seams, seam, targets, rule_line):
    """A rule `~ seam -> target ...`: no file of `seam` reaches a header of a target, even through
    the headers it includes (the include graph, not the table). One problem per file, naming the
    chain of includes."""
    cache = {}

    def includes_of(path):
        if path not in cache:
            found = []
            with open(path, encoding="utf-8", errors="replace") as f:
                for line in f:
                    m = INCLUDE.match(line)
                    if m:
                        found.append(m.group(1))
            cache[path] = found
        return cache[path]

    folder = os.path.join(root, seams[seam]) if seam in seams else None
    if not folder:
        return
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames.sort()
        for name in sorted(filenames):
            if not name.endswith(SOURCE_SUFFIXES):
                continue
            start = os.path.join(dirpath, name)
            seen, todo = {start}, [(start, [])]
            while todo:
                path, chain = todo.pop(0)
                hit = None
                for include in includes_of(path):
                    if include.split("/", 1)[0] in targets:
                        hit = chain + [include]
                        break
                    nxt = header_path(root, seams, include)
                    if nxt and nxt not in seen:
                        seen.add(nxt)
                        todo.append((nxt, chain + [include]))
                if hit:
                    yield (f"{os.path.relpath(start, root)}: {seam} reaches {hit[-1].split('/')[0]} "
                           f"through {' -> '.join(hit)}, which the rule at line {rule_line} forbids")
                    break


def check(root, doc):
    """The problems found, one line each."""
    with open(doc, encoding="utf-8") as f:
        table, never, unseen = parse_table(f.read(), os.path.relpath(doc, root))
    seams = seams_of(root)
    problems = []
    for seam in sorted(seams):
        if seam not in table:
            problems.append(f"{seams[seam]}: seam '{seam}' has no row in the dependency table")
    for seam, deps in sorted(table.items()):
        for name in sorted(({seam} | deps) - set(seams)):
            problems.append(f"dependency table: '{name}' (row '{seam}') is no seam folder")
    for n, sources, target in never:
        for seam in sources:
            if target in reach(table, seam):
                problems.append(f"dependency table: '{seam}' reaches '{target}', which the rule at "
                                f"line {n} forbids")
    cycle = find_cycle(table)
    if cycle:
        problems.append("dependency table: a cycle " + " -> ".join(cycle))
    for rel, n, src, dst, include in edges(root, seams):
        if dst not in table.get(src, set()):
            problems.append(f'{rel}:{n}: {src} -> {dst} ("{include}") is not in the dependency table')
    problems.extend(internal_includes(root, seams))
    for n, seam, targets in unseen:
        problems.extend(hidden_reach(root, seams, seam, targets, n))
    return problems


def main(argv):
    args = list(argv[1:])
    doc = None
    if "--doc" in args:
        i = args.index("--doc")
        if i + 1 >= len(args):
            print(__doc__, file=sys.stderr)
            return 2
        doc = args[i + 1]
        del args[i:i + 2]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    root = args[0]
    doc = doc or os.path.join(root, "docs", "ARCHITECTURE.md")
    try:
        problems = check(root, doc)
    except (OSError, ValueError) as e:
        print(f"check_includes: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if problems:
        print(f"check_includes: {len(problems)} problem(s); the table is docs/ARCHITECTURE.md's "
              "```dependencies block")
        return 1
    print(f"check_includes: every include between seams is allowed, and no seam's internal "
          "header is included from outside it")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
