# Helpers for CLI tests: run a command, then assert its exit code and what it printed.
# Usage: expect EXIT_CODE "substring of stdout+stderr" -- command args...
fails=0
passes=0
expect() {
  local want=$1 needle=$2
  shift 3
  local out rc
  out=$("$@" 2>&1) && rc=0 || rc=$?
  if [[ $rc -ne $want ]]; then
    echo "FAIL: exit $rc, expected $want: $*"; echo "$out" | head -20; fails=$((fails + 1)); return
  fi
  if [[ -n $needle && $out != *"$needle"* ]]; then
    echo "FAIL: output lacks '$needle': $*"; echo "$out" | head -20; fails=$((fails + 1)); return
  fi
  passes=$((passes + 1))
}
finish() {
  echo "$passes passed, $fails failed"
  [[ $fails -eq 0 ]]
}
