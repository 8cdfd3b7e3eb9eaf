#!/usr/bin/env bash
# PrairieLearn's external-grader entry point (info.json: "externalGradingOptions": {"image": ...,
# "entrypoint": "/fiatlux/autograder/prairielearn/grade.sh"}). PrairieLearn mounts /grade with
# the student's files in /grade/student and the question's tests/ folder in /grade/tests; this
# writes /grade/results/results.json (PrairieLearn's format, from fiatlux's report/prairielearn
# writer). FIATLUX_PL_ROOT replaces /grade (the tests run this script against a temporary folder).
# The question may ship its spec as tests/spec.json; else the bundled cse167.json is used.
set -uo pipefail
root=${FIATLUX_PL_ROOT:-/grade}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
fiatlux_src=${FIATLUX_SOURCE:-$(cd "$here/../.." && pwd)}
export FIATLUX_BIN=${FIATLUX_BIN:-$fiatlux_src/build/fiatlux}
if [[ -z ${FIATLUX_SPEC:-} ]]; then
  if [[ -f $root/tests/spec.json ]]; then FIATLUX_SPEC=$root/tests/spec.json; else FIATLUX_SPEC=$fiatlux_src/specs/cse167.json; fi
fi
export FIATLUX_SPEC
source "$fiatlux_src/autograder/common.sh"
fiatlux_grade_one_submission "$root/student" prairielearn "$root/results/results.json"
