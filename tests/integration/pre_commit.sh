#!/usr/bin/env bash
# .pre-commit-hooks.yaml through pre-commit itself: the manifest validates, and `pre-commit
# try-repo` (a copy of the hook files in a scratch git repository, nothing fetched) runs the hook
# in a scratch project: a good pair passes, a broken one fails with its GCC-style diagnostic, a
# shader with no partner is reported, a non-shader file is not passed to the hook.
# Skipped (77) where pre-commit is not installed (Debian package pre-commit, scripts/install-deps).
# Usage: pre_commit.sh FIATLUX SOURCE_DIR WORK_DIR
set -uo pipefail
fiatlux=$1 src=$2 work=$3
source "$(dirname "$0")/lib.sh"
command -v pre-commit >/dev/null || { echo "pre-commit not installed: skipped"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
export PRE_COMMIT_HOME=$work/cache FIATLUX=$fiatlux NO_COLOR=1
gitq() { git -c user.name=fiatlux -c user.email=fiatlux@localhost -c init.defaultBranch=main "$@" >/dev/null; }

run "$work/manifest.log" pre-commit validate-manifest "$src/.pre-commit-hooks.yaml"
expect_rc 0 "pre-commit validate-manifest" "$work/manifest.log"

hooks=$work/hooks
mkdir -p "$hooks/integrations"
cp "$src/.pre-commit-hooks.yaml" "$hooks/"
cp -r "$src/integrations/pre-commit" "$hooks/integrations/"
(cd "$hooks" && gitq init && gitq add -A && gitq commit -m hooks) || fail "could not make the hooks repository"

project=$work/project
mkdir -p "$project/good" "$project/broken" "$project/lonely"
cp "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag" "$project/good/"
cp "$src/shaders/reference/shader.vert" "$project/broken/"
sed -e 's/^uniform vec3 eye;/uniform vec4 eye;/' -e 's/normalize(eye - fragPos)/normalize(eye.xyz - fragPos)/' \
  "$src/shaders/reference/shader.frag" >"$project/broken/shader.frag"
cp "$src/shaders/reference/shader.vert" "$project/lonely/only.vert"
echo 'int main() { return 0; }' >"$project/good/main.cpp"
(cd "$project" && gitq init && gitq add -A) || fail "could not make the project repository"
try() { (cd "$project" && pre-commit try-repo "$hooks" fiatlux-lint --verbose --files "$@"); }

run "$work/good.log" try good/shader.frag good/main.cpp
expect_rc 0 "the hook on a good pair" "$work/good.log"
expect_grep 'fiatlux lint \(GLSL shader pairs\)\.+Passed' "$work/good.log" "the hook on a good pair"
expect_grep '^0 errors, 0 warnings' "$work/good.log" "the hook ran fiatlux"
expect_no_grep 'main\.cpp' "$work/good.log" "the hook's files filter"

run "$work/broken.log" try broken/shader.vert good/shader.vert
[[ $rc != 0 ]] || { cat "$work/broken.log" >&2; fail "the hook passed a broken pair"; }
expect_grep 'fiatlux lint \(GLSL shader pairs\)\.+Failed' "$work/broken.log" "the hook on a broken pair"
expect_grep "^broken/shader\.frag:7:14: error: 'eye' is declared vec4 .*\[uniform-type\]$" "$work/broken.log" \
  "the broken pair's diagnostic"

run "$work/lonely.log" try lonely/only.vert
[[ $rc != 0 ]] || fail "the hook passed a shader with no partner"
expect_grep '^lonely/only\.vert:1:1: error: fiatlux-lint: no partner shader' "$work/lonely.log" "a lone shader"
echo "pre-commit: ok"
