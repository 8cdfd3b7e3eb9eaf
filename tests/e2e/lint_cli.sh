#!/usr/bin/env bash
# fiatlux lint from the command line: exit codes, formats and bad input.
set -u
bin=$1 src=$2
source "$src/tests/e2e/expect.sh"
ref="$src/shaders/reference"
seed="$src/shaders/examples/seed-slides"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

expect 0 "0 errors, 0 warnings" -- "$bin" lint "$ref/shader.vert" "$ref/shader.frag"
expect 0 "0 errors" -- "$bin" lint --spec "$src/specs/cse167.json" "$ref/shader.vert" "$ref/shader.frag"
expect 1 "[varying-bool]" -- "$bin" lint "$seed/shader.vert" "$seed/shader.frag"
expect 1 "shader.vert:16:14: error: vertex output 'fragDirLight' is a struct holding a bool" -- \
  "$bin" lint "$seed/shader.vert" "$seed/shader.frag"
expect 0 '"errors": 0' -- "$bin" lint --format json "$ref/shader.vert" "$ref/shader.frag"
out=$("$bin" lint --format json "$seed/shader.vert" "$seed/shader.frag")
echo "$out" | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["errors"] == sum(x["severity"] == "error" for x in d["diagnostics"]), d
assert all(set(x) == {"severity","rule","file","line","column","message","hint"} for x in d["diagnostics"])
assert any(x["rule"] == "varying-bool" and x["line"] == 16 for x in d["diagnostics"])
' && passes=$((passes + 1)) || { echo "FAIL: lint JSON shape"; fails=$((fails + 1)); }

# Both stages in one file (`#shader vertex` / `#shader fragment`, or `#type`): split, and every
# diagnostic at the combined file's own line and column.
expect 0 "0 errors" -- "$bin" lint "$src/tests/combined/reference.shader"
expect 1 "typo.glsl:114:18: error:" -- "$bin" lint "$src/tests/combined/typo.glsl"
printf '#shader vertex\nvoid main() {}\n#shader geometry\n' >"$tmp/geom.shader"
expect 2 "$tmp/geom.shader:3:9: error: unknown stage 'geometry'" -- "$bin" lint "$tmp/geom.shader"

# GLSL ES and legacy GLSL under specs that accept them: no false error at ES-only or legacy lines;
# under the default (desktop core) spec, one finding at the #version line, with the line to write.
es="$src/tests/conventions/glsl_es" legacy="$src/tests/conventions/legacy"
expect 0 "0 errors, 0 warnings" -- "$bin" lint --spec "$es/spec.json" "$es/correct_100/shader.vert" "$es/correct_100/shader.frag"
expect 0 "0 errors" -- "$bin" lint --spec "$es/spec.json" "$es/correct_300es/shader.vert" "$es/correct_300es/shader.frag"
expect 0 "0 errors, 0 warnings" -- "$bin" lint --spec "$legacy/spec.json" "$legacy/correct_120/shader.vert" "$legacy/correct_120/shader.frag"
expect 1 "correct_300es/shader.frag:1:1: error: #version 300 is not one the spec accepts (330, 400, 410, 420, 430, 440, 450, 460) [version-not-accepted]" -- \
  "$bin" lint "$es/correct_300es/shader.vert" "$es/correct_300es/shader.frag"
expect 1 "hint: use '#version 330 core'" -- "$bin" lint "$legacy/correct_120/shader.vert" "$legacy/correct_120/shader.frag"
expect 1 "hint: use '#version 100'" -- "$bin" lint --spec "$es/spec.json" "$ref/shader.vert" "$ref/shader.frag"

# Shaders inside a script or a page: every diagnostic at the script's own line and column.
expect 0 "0 errors" -- "$bin" lint --spec "$es/spec.json" --extract js "$src/tests/combined/webgl2.js"
sed 's/normalize(eye - fragPos)/normalize(eye - fragPoss)/' "$src/tests/combined/webgl2.js" >"$tmp/webgl2_typo.ts"
expect 1 "webgl2_typo.ts:88:30: error: 'fragPoss': undeclared identifier" -- "$bin" lint --spec "$es/spec.json" --extract js "$tmp/webgl2_typo.ts"
expect 0 "0 errors" -- "$bin" lint --spec "$es/spec.json" --extract html "$src/tests/combined/webgl1.html"
expect 1 "webgl2.js:7:30: error: #version 300 is not one the spec accepts" -- "$bin" lint --extract js "$src/tests/combined/webgl2.js"
expect 0 "0 errors, 0 warnings" -- "$bin" lint "$src/tests/combined/ifdef_stages.glsl"
expect 2 "no vertex shader in the script's template literals" -- "$bin" lint --extract js "$ref/shader.frag"
expect 2 "--extract reads both stages from one file" -- "$bin" lint --extract js "$ref/shader.vert" "$ref/shader.frag"

# Host-substituted macros: --define (or the spec's "defines") as glslangValidator -D; a message
# still points at the file's own line.
printf '#version 330 core\nuniform float w[N];\nout vec4 c;\nvoid main() { c = vec4(w[N - 1]) + undefinedName; }\n' >"$tmp/n.frag"
expect 1 "$tmp/n.frag:2:" -- "$bin" lint "$ref/shader.vert" "$tmp/n.frag"
expect 1 "$tmp/n.frag:4:" -- "$bin" lint --define N=4 "$ref/shader.vert" "$tmp/n.frag"
out=$("$bin" lint --define N=4 "$ref/shader.vert" "$tmp/n.frag" 2>&1)
case $out in *"n.frag:2:"*) echo "FAIL: --define N=4 still reports line 2"; fails=$((fails + 1)) ;; *) passes=$((passes + 1)) ;; esac
expect 2 "--define 4N=1: not NAME=VALUE" -- "$bin" lint --define 4N=1 "$ref/shader.vert" "$ref/shader.frag"

# Bad usage and bad input: exit 2 with the file named, never a crash.
expect 2 "" -- "$bin" lint "$ref/shader.vert"
expect 2 "" -- "$bin" lint --format xml "$ref/shader.vert" "$ref/shader.frag"
expect 2 "" -- "$bin"
expect 2 "cannot read vertex shader '$tmp/missing.vert'" -- "$bin" lint "$tmp/missing.vert" "$ref/shader.frag"
expect 2 "is a directory" -- "$bin" lint "$ref" "$ref/shader.frag"
: >"$tmp/empty.frag"
expect 2 "fragment shader '$tmp/empty.frag' is empty" -- "$bin" lint "$ref/shader.vert" "$tmp/empty.frag"
printf 'void main() {}\0\n' >"$tmp/nul.frag"
expect 2 "$tmp/nul.frag:1:15: error: fragment shader contains a NUL byte" -- "$bin" lint "$ref/shader.vert" "$tmp/nul.frag"
printf '// \xff\xfe\n' >"$tmp/bad.frag"
expect 2 "not valid UTF-8" -- "$bin" lint "$ref/shader.vert" "$tmp/bad.frag"
head -c 1100000 /dev/zero | tr '\0' 'a' >"$tmp/big.frag"
expect 2 "over the limit of 1048576 bytes" -- "$bin" lint "$ref/shader.vert" "$tmp/big.frag"
printf '{"name": }' >"$tmp/bad.json"
expect 2 "$tmp/bad.json:1:10: error: JSON syntax error" -- "$bin" lint --spec "$tmp/bad.json" "$ref/shader.vert" "$ref/shader.frag"
# Garbage that is valid UTF-8 is the student's error (exit 1), not a crash.
head -c 4000 /dev/urandom | base64 >"$tmp/garbage.frag"
expect 1 "[compile-error]" -- "$bin" lint "$ref/shader.vert" "$tmp/garbage.frag"
# --host: the C++ side's uniform and attribute lookups against the shaders and the spec.
hl="$src/tests/hostlint"
expect 0 "0 errors, 0 warnings" -- "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/complete"
expect 0 "[host-uniform-never-set]" -- \
  "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/slides/DirectionalLight.cpp"
expect 1 "DirectionalLight.cpp:11:5: error: the shaders declare no uniform 'dirLight.direction'" -- \
  "$bin" lint --host "$hl/slides_misspelt/DirectionalLight.cpp" "$ref/shader.vert" "$ref/shader.frag"
expect 1 "[host-uniform-type]" -- "$bin" lint --spec "$hl/specs/arrays.json" \
  "$hl/shaders/arrays.vert" "$hl/shaders/arrays.frag" --host "$hl/rules/types.cpp" "$hl/rules/loops.cpp"
out=$("$bin" lint --format json "$ref/shader.vert" "$ref/shader.frag" --host "$hl/slides_misspelt")
echo "$out" | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
host = [x for x in d["diagnostics"] if x["rule"].startswith("host-")]
assert d["errors"] == 2 == sum(x["severity"] == "error" for x in host), d
assert {(x["rule"], x["line"], x["column"]) for x in host if x["severity"] == "error"} == \
  {("host-name-undeclared", 8, 5), ("host-name-undeclared", 11, 5)}, host
' && passes=$((passes + 1)) || { echo "FAIL: lint --host JSON"; fails=$((fails + 1)); }
expect 2 "cannot read host source '$tmp/missing.cpp'" -- \
  "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$tmp/missing.cpp"
expect 2 "holds no host sources" -- "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/shaders"
# A project with several programs: each lookup against its own pair; --host-pair names another.
expect 1 "did you mean 'pointLight.attenuation'?" -- \
  "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/projects/renderer"
expect 1 "'eyeTint', nor one like it" -- \
  "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/projects/renderer"
out=$("$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/projects/renderer" \
  --host-pair "$hl/shaders/particle.vert,$hl/shaders/particle.frag")
case "$out" in
  *eyeTint*) echo "FAIL: --host-pair: a name the particles declare is still reported"; fails=$((fails + 1)) ;;
  *"pointLight.atten'"*) passes=$((passes + 1)) ;;
  *) echo "FAIL: --host-pair: the lit program's findings are gone"; fails=$((fails + 1)) ;;
esac
expect 2 "is not VERT,FRAG" -- "$bin" lint "$ref/shader.vert" "$ref/shader.frag" \
  --host "$hl/projects/renderer" --host-pair "$hl/shaders/particle.vert"
expect 1 "moderngl raises a KeyError" -- \
  "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$hl/projects/python"
printf '// \xff\n' >"$tmp/latin1.cpp"
expect 2 "$tmp/latin1.cpp" -- "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$tmp/latin1.cpp"
expect 0 "lint" -- "$bin" --help
expect 0 "--format" -- "$bin" lint --help
finish
