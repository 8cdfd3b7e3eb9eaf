#!/usr/bin/env bash
# Every command has limits, not only grade:
#   - lint on an 800-byte GLSL macro bomb (40 doubling #defines, 2^40 tokens) stops at once with a
#     compile error at the use's file:line:col, and check on it never asks the driver either;
#   - lint --host on a C++ file of 40 doubling #defines ends within seconds;
#   - check on a fragment shader with a 60000-term + chain (a stack overflow in Mesa's compiler)
#     ends with verdict error, exit status 3 and a message, never a signal; --json says so too.
set -euo pipefail
bin=$1 src=$2 work=$3
ref=$src/shaders/reference
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
bomb=$src/tests/grade/hostile/macro_bomb
set +e
timeout 20 "$bin" lint "$bomb/shader.vert" "$bomb/shader.frag" >"$work/lint.txt" 2>&1
rc=$?
set -e
cat "$work/lint.txt"
(( rc == 1 )) || fail "lint on the macro bomb exited $rc, expected 1"
line=$(grep -n "A40" "$bomb/shader.frag" | grep -v define | head -1 | cut -d: -f1)
grep -q "shader.frag:$line:[0-9]*: error: the macros expand to more than 262144 tokens (at 'A40')" \
  "$work/lint.txt" || fail "no budget error at the use on line $line"
# The host scanner: 40 doubling #defines used once.
{
  echo '#include <GL/gl.h>'
  echo '#define H0 "x"'
  for i in $(seq 1 40); do echo "#define H$i H$((i - 1)) H$((i - 1))"; done
  echo 'void draw(unsigned p) { glGetUniformLocation(p, H40); }'
} > "$work/bomb.cpp"
start=$(date +%s.%N)
set +e
timeout 60 "$bin" lint "$ref/shader.vert" "$ref/shader.frag" --host "$work/bomb.cpp" >"$work/host.txt" 2>&1
rc=$?
set -e
elapsed=$(echo "$(date +%s.%N) - $start" | bc)
echo "lint --host on 40 doubling defines: exit $rc in ${elapsed}s"
(( rc != 124 && rc < 128 )) || fail "lint --host did not end (exit $rc)"
(( $(echo "$elapsed < 20" | bc) )) || fail "lint --host took ${elapsed}s"
grep -q "bomb.cpp:[0-9]*:[0-9]*: warning: expanding macro 'H[0-9]*' here passes the host scanner's budget.*\[host-macro-budget\]" \
  "$work/host.txt" || fail "no host-macro-budget warning at the use: $(head -c 600 "$work/host.txt")"
if ! "$bin" check "$ref/shader.vert" "$ref/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "PASS (the check cases skipped: no GL driver on this machine)"; exit 0
fi
set +e
timeout 60 "$bin" check "$bomb/shader.vert" "$bomb/shader.frag" >"$work/check_bomb.txt" 2>&1
rc=$?
set -e
(( rc == 1 )) || { cat "$work/check_bomb.txt"; fail "check on the macro bomb exited $rc, expected 1"; }
/usr/bin/python3 - "$ref/shader.frag" "$work/chain.frag" <<'PY'
import sys
text = open(sys.argv[1]).read()
chain = " + ".join(["0.0"] * 60000)
open(sys.argv[2], "w").write(text.replace("color = vec4(result, 1.0);", "color = vec4(result, 1.0 + %s);" % chain))
PY
set +e
timeout 120 "$bin" check "$ref/shader.vert" "$work/chain.frag" --json "$work/chain.json" >"$work/chain.txt" 2>&1
rc=$?
set -e
tail -3 "$work/chain.txt"
(( rc != 124 && rc < 128 )) || fail "check on the 60000-term chain ended with $rc (a signal or a hang)"
if (( rc == 3 )); then
  grep -q "fiatlux: error: the check crashed (SIG[A-Z]*) in the compiler or the GL driver" "$work/chain.txt" \
    || fail "no message for the crash"
  /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["verdict"] == "error" and "crashed" in d["error"], d["verdict"]' "$work/chain.json"
  echo "ok: the driver's crash is verdict error, exit 3"
else
  echo "ok: this driver compiles the chain (exit $rc)"
fi
echo "PASS"
