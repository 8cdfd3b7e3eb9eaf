# Shared by the integration tests: fail with a message, and run a command keeping its output.
fail() { echo "FAIL: $*" >&2; exit 1; }
# run OUTFILE CMD...: runs CMD with stdout+stderr to OUTFILE, sets $rc.
run() { local out=$1; shift; "$@" >"$out" 2>&1; rc=$?; }
expect_rc() {  # expect_rc WANT WHAT OUTFILE
  [[ $rc == "$1" ]] || { cat "$3" >&2; fail "$2: exit $rc, expected $1"; }
}
expect_grep() {  # expect_grep PATTERN FILE WHAT  (extended regex)
  grep -Eq -- "$1" "$2" || { cat "$2" >&2; fail "$3: no line matches /$1/"; }
}
expect_no_grep() {
  ! grep -Eq -- "$1" "$2" || { cat "$2" >&2; fail "$3: a line matches /$1/"; }
}
