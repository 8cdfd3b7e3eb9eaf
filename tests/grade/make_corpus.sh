#!/usr/bin/env bash
# Lays out a class for the grade tests: make_corpus.sh SRC DEST [normal|hostile|all]
#   normal:  reference/ (shaders/reference) and one folder per tests/mutants/* pair
#   hostile: tests/grade/hostile/* plus the cases too big or too binary to commit
#            (nested_parens: 100 000 nested parentheses, garbage: binary bytes, huge_file: 21 MB)
# Each hostile folder holds `expect`: an ERE the summary's "verdict: error" must match.
set -euo pipefail
src=$1 dest=$2 what=${3:-all}
mkdir -p "$dest"
ref=$src/shaders/reference
if [[ $what == normal || $what == all ]]; then
  cp -r "$ref" "$dest/reference"
  for m in "$src"/tests/mutants/*/; do
    [[ -f $m/shader.frag && -f $m/shader.vert ]] || continue
    name=$(basename "$m")
    mkdir -p "$dest/mutant_$name"
    cp "$m/shader.vert" "$m/shader.frag" "$dest/mutant_$name/"
  done
fi
if [[ $what == hostile || $what == all ]]; then
  for h in "$src"/tests/grade/hostile/*/; do cp -r "$h" "$dest/hostile_$(basename "$h")"; done
  d=$dest/hostile_nested_parens; mkdir -p "$d"; cp "$ref/shader.vert" "$d/"
  /usr/bin/python3 - "$ref/shader.frag" "$d/shader.frag" <<'PY'
import sys
text = open(sys.argv[1]).read()
deep = "(" * 100000 + "1.0" + ")" * 100000
open(sys.argv[2], "w").write(text.replace("color = vec4(result, 1.0);", "color = vec4(result, %s);" % deep))
PY
  echo '^(fail|error)' > "$d/expect"
  d=$dest/hostile_garbage; mkdir -p "$d"; cp "$ref/shader.vert" "$d/"
  /usr/bin/python3 -c 'import random,sys; r=random.Random(7); open(sys.argv[1],"wb").write(bytes(r.randrange(256) for _ in range(4096)))' "$d/shader.frag"
  echo '^error: .*(NUL|UTF-8|binary)' > "$d/expect"
  d=$dest/hostile_huge_file; mkdir -p "$d"; cp "$ref/shader.vert" "$d/"
  /usr/bin/python3 - "$ref/shader.frag" "$d/shader.frag" <<'PY'
import sys
line = "// padding: a file far over the 1 MiB limit " + "." * 55 + "\n"
open(sys.argv[2], "w").write(open(sys.argv[1]).read() + line * 210000)
PY
  echo '^error: .*(MiB|too large|limit)' > "$d/expect"
fi
