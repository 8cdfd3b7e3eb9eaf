#!/usr/bin/env bash
# cmake --install into a temporary prefix: the binary, the specs and the CMake package land where
# docs/INTEGRATIONS.md says; the installed binary lints with the installed spec (found relative to
# itself, also after the tree is moved to a clean folder).
# Usage: install.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR   (leaves WORK_DIR/prefix for other tests)
set -uo pipefail
cmake=$1 build=$2 src=$3 work=$4
source "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix

run "$work/install.log" "$cmake" --install "$build" --prefix "$prefix"
expect_rc 0 "cmake --install" "$work/install.log"
for f in bin/fiatlux share/fiatlux/specs/cse167.json share/fiatlux/specs/schema \
         lib/cmake/fiatlux/fiatluxConfig.cmake lib/cmake/fiatlux/fiatluxConfigVersion.cmake \
         lib/cmake/fiatlux/fiatluxTargets.cmake lib/cmake/fiatlux/fiatluxLintShaders.cmake; do
  [[ -e $prefix/$f ]] || fail "cmake --install did not install $f (installed: $(cd "$prefix" && find . -maxdepth 4 | tr '\n' ' '))"
done
[[ -x $prefix/bin/fiatlux ]] || fail "bin/fiatlux is not executable"
cmp -s "$src/specs/cse167.json" "$prefix/share/fiatlux/specs/cse167.json" || fail "installed cse167.json differs"
# The package config refers to the prefix only relatively (relocatable).
! grep -rqF "$prefix" "$prefix/lib/cmake/fiatlux" || fail "the CMake package files hard-code $prefix"

# The installed binary, no --spec: the reference passes, the slides' example has errors.
run "$work/ref.log" "$prefix/bin/fiatlux" lint "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag"
expect_rc 0 "installed fiatlux lint on shaders/reference" "$work/ref.log"
expect_grep '^0 errors' "$work/ref.log" "installed fiatlux lint on shaders/reference"
run "$work/slides.log" "$prefix/bin/fiatlux" lint "$src/shaders/examples/seed-slides/shader.vert" "$src/shaders/examples/seed-slides/shader.frag"
expect_rc 1 "installed fiatlux lint on the slides' example" "$work/slides.log"
expect_grep 'shader\.(vert|frag):[0-9]+:[0-9]+: error: .*\[[a-z-]+\]$' "$work/slides.log" "installed fiatlux lint on the slides' example"

# Moved to a clean folder, the binary uses the spec beside it: a broken copy there is reported by
# its new path (not the source tree's spec).
moved=$work/moved
cp -a "$prefix" "$moved"
run "$work/moved-ok.log" "$moved/bin/fiatlux" lint "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag"
expect_rc 0 "moved fiatlux lint" "$work/moved-ok.log"
printf '{ "version": \n' > "$moved/share/fiatlux/specs/cse167.json"
run "$work/moved-bad.log" "$moved/bin/fiatlux" lint "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag"
expect_rc 2 "moved fiatlux lint with a broken installed spec" "$work/moved-bad.log"
expect_grep "$moved/share/fiatlux/specs/cse167.json" "$work/moved-bad.log" "the default spec of a moved install"
# FIATLUX_SPEC_DIR still overrides it.
FIATLUX_SPEC_DIR=$src/specs run "$work/moved-env.log" "$moved/bin/fiatlux" lint "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag"
expect_rc 0 "FIATLUX_SPEC_DIR over the installed spec" "$work/moved-env.log"
echo "install: ok ($prefix)"
