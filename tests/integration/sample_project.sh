#!/usr/bin/env bash
# A user's CMake project (sample-project/) with fiatlux_lint_shaders(): it configures against an
# installed fiatlux (find_package via CMAKE_PREFIX_PATH) and builds; an up-to-date build does not
# lint again; a broken shader, then a misspelt host lookup, fail the build with a GCC-style
# file:line:col diagnostic naming the user's file; fixed, it builds again; bad arguments to
# fiatlux_lint_shaders() stop the configure with a clear message.
# Usage: sample_project.sh CMAKE PREFIX SAMPLE_DIR WORK_DIR GENERATOR
set -uo pipefail
cmake=$1 prefix=$2 sample=$3 work=$4 generator=$5
source "$(dirname "$0")/lib.sh"
[[ -x $prefix/bin/fiatlux ]] || fail "no installed fiatlux under $prefix (the install test sets it up)"
rm -rf "$work" && mkdir -p "$work"
src=$work/src bld=$work/build
cp -r "$sample" "$src"

run "$work/configure.log" "$cmake" -S "$src" -B "$bld" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix"
expect_rc 0 "configure the sample project" "$work/configure.log"
build() { run "$work/$1.log" "$cmake" --build "$bld"; }

build first
expect_rc 0 "build the sample project" "$work/first.log"
expect_grep 'fiatlux: linting shader.vert shader.frag' "$work/first.log" "first build"
expect_grep '^0 errors, 0 warnings' "$work/first.log" "first build"
[[ -x $bld/lighting ]] || fail "the sample's program was not built"
"$bld/lighting" | grep -qx 'material.diffuse' || fail "the sample's program does not run"

build again
expect_rc 0 "rebuild the unchanged sample project" "$work/again.log"
expect_no_grep 'fiatlux: linting' "$work/again.log" "an up-to-date build"

# A shader error: 'eye' declared vec4 where the spec says vec3 (line 7 of the fragment shader).
frag=$src/shaders/shader.frag
cp "$frag" "$work/shader.frag.good"
sed -i -e 's/^uniform vec3 eye;/uniform vec4 eye;/' -e 's/normalize(eye - fragPos)/normalize(eye.xyz - fragPos)/' "$frag"
grep -q '^uniform vec4 eye;' "$frag" || fail "could not break the sample's fragment shader"
build broken-shader
[[ $rc != 0 ]] || { cat "$work/broken-shader.log" >&2; fail "the build passed with a broken shader"; }
expect_grep "^$frag:7:14: error: 'eye' is declared vec4 but the spec .* \[uniform-type\]$" \
  "$work/broken-shader.log" "the broken shader's diagnostic"
build broken-again
[[ $rc != 0 ]] || fail "a second build passed with the shader still broken (stale stamp)"
cp "$work/shader.frag.good" "$frag"

# A host error: a misspelt uniform name in the C++ code.
main=$src/src/main.cpp
cp "$main" "$work/main.cpp.good"
sed -i 's/"material\.diffuse"/"material.difuse"/' "$main"
line=$(grep -n '"material.difuse"' "$main" | cut -d: -f1)
[[ -n $line ]] || fail "could not break the sample's host code"
build broken-host
[[ $rc != 0 ]] || { cat "$work/broken-host.log" >&2; fail "the build passed with a misspelt host lookup"; }
expect_grep "^$main:$line:[0-9]+: error: .*material\.difuse.*\[[a-z-]+\]$" "$work/broken-host.log" \
  "the host code's diagnostic"
cp "$work/main.cpp.good" "$main"

build fixed
expect_rc 0 "build the fixed sample project" "$work/fixed.log"
expect_grep 'fiatlux: linting' "$work/fixed.log" "the fixed build lints again"

# Bad arguments stop the configure with the function's message.
bad=$work/bad
mkdir -p "$bad"
cat >"$bad/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.20)
project(bad LANGUAGES CXX)
find_package(fiatlux REQUIRED)
add_executable(app main.cpp)
fiatlux_lint_shaders(TARGET app VERT missing.vert FRAG missing.frag)
CM
echo 'int main() { return 0; }' >"$bad/main.cpp"
run "$work/bad.log" "$cmake" -S "$bad" -B "$bad/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix"
[[ $rc != 0 ]] || fail "configure passed with missing shaders"
flat() { tr -s ' \n' '  ' <"$1" >"$1.flat"; }  # CMake wraps its messages
flat "$work/bad.log"
expect_grep "fiatlux_lint_shaders: VERT $bad/missing.vert is not a file" "$work/bad.log.flat" "missing shader"
sed -i 's/VERT missing.vert FRAG missing.frag/VERT main.cpp/' "$bad/CMakeLists.txt"
run "$work/bad2.log" "$cmake" -S "$bad" -B "$bad/build" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix"
[[ $rc != 0 ]] || fail "configure passed without FRAG"
flat "$work/bad2.log"
expect_grep "fiatlux_lint_shaders: FRAG is required" "$work/bad2.log.flat" "missing FRAG"
echo "sample project: ok"
