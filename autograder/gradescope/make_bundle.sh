#!/usr/bin/env bash
# Makes the zip to upload as a Gradescope "Autograder (zip)": setup.sh and run_autograder at the top,
# fiatlux's sources under fiatlux/ (what git tracks or would track), the spec as spec.json (optional).
#   autograder/gradescope/make_bundle.sh OUT.zip [SPEC.json]
set -euo pipefail
out=$(realpath -m "$1") spec=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
stage=$(mktemp -d); trap 'rm -rf "$stage"' EXIT
cp "$here/setup.sh" "$here/run_autograder" "$stage/"
mkdir "$stage/fiatlux"
# The working tree's files that git tracks or would track (not build folders, not ignored files).
(cd "$repo" && git ls-files -z --cached --others --exclude-standard |
  xargs -0 -I{} sh -c '[ -f "$1" ] && printf "%s\0" "$1"' _ {} |
  tar --null -T - -cf -) | tar -x -C "$stage/fiatlux"
[[ -n $spec ]] && cp "$spec" "$stage/spec.json"
(cd "$stage" && rm -f "$out" && /usr/bin/python3 -m zipfile -c "$out" setup.sh run_autograder fiatlux $( [[ -n $spec ]] && echo spec.json))
echo "wrote $out"
