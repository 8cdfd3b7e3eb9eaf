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
cycle in the table; 2 when the table cannot be read."""
import os
import re
import sys

SOURCE_SUFFIXES = (".cc", ".h", ".cpp", ".hpp", ".inc")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def parse_table(text, doc):
    """The ```dependencies block as ({seam: set(allowed seams)}, [(line, seams, target)]): rows
    `seam: dep dep ...`, and rules `! seam seam ... -> target` (none of those seams may reach
    target, even through others). Raises ValueError at doc:line."""
    table, never, inside, found = {}, [], False, False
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
    return table, never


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


def check(root, doc):
    """The problems found, one line each."""
    with open(doc, encoding="utf-8") as f:
        table, never = parse_table(f.read(), os.path.relpath(doc, root))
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
    print(f"check_includes: every include between seams is allowed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
