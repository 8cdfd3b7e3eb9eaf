#!/usr/bin/env bash
# A class as file systems and students really make it: links of every kind, every odd name, a
# full TMPDIR, a read-only out folder, two graders on one out folder. Each entry's exact row in
# summary.csv, and the batch's exit status:
#   - no file outside a submission is read: a symbolic link (to a classmate's file, to a secret),
#     a hard link to a file outside the folder, a FIFO, a device are refused with the reason, and
#     no report shows a byte of what they point at; a submission folder that is a link is not graded;
#   - every entry under --submissions has a row: graded, or "not graded" with the reason;
#     names are kept as they are (newline, tab, ESC, 250 bytes, not UTF-8: escaped in JSON and
#     flagged), no control character reaches stderr, a formula-like name is defused in the CSV;
#     merge and a rerun work on such names and change nothing;
#   - the grader's own failure (no temporary folder) saves no result: the submissions stay
#     pending, exit 3, and a rerun grades them; a read-only out folder is exit 3 before anything
#     runs; a second grader on the same out folder is refused (exit 2), naming the first.
set -euo pipefail
bin=$1 src=$2 work=$3
here=$src/tests/grade
ref=$src/shaders/reference
cleanup() { for m in "$work/fulltmp" "$work/ro_out"; do mountpoint -q "$m" 2>/dev/null && umount "$m"; done; true; }
trap cleanup EXIT
cleanup
rm -rf "$work"; mkdir -p "$work"
if ! "$bin" check "$ref/shader.vert" "$ref/shader.frag" >"$work/probe.txt" 2>&1 \
   && grep -q "needs a GL driver" "$work/probe.txt"; then
  echo "SKIPPED: no GL driver on this machine"; exit 0
fi
fail() { echo "FAIL: $*"; exit 1; }
class=$work/class
mkdir -p "$class" "$work/outside"
pair() { mkdir -p "$1"; cp "$ref/shader.vert" "$ref/shader.frag" "$1/"; }
pair "$class/good"
pair "$work/outside/pair"
printf 'root:$6$secret-hash-do-not-show:19000:0:99999:7:::\n' > "$work/outside/secret.txt"
# Links.
mkdir -p "$class/link_classmate" "$class/link_secret" "$class/hard_outside" "$class/fifo"
cp "$ref/shader.vert" "$class/link_classmate/"; ln -s ../good/shader.frag "$class/link_classmate/shader.frag"
cp "$ref/shader.vert" "$class/link_secret/"; ln -s "$work/outside/secret.txt" "$class/link_secret/shader.frag"
cp "$ref/shader.vert" "$class/hard_outside/"; ln "$work/outside/pair/shader.frag" "$class/hard_outside/shader.frag"
cp "$ref/shader.vert" "$class/fifo/"; mkfifo "$class/fifo/shader.frag"
pair "$class/hard_inside"; ln "$class/hard_inside/shader.frag" "$class/hard_inside/copy.frag"  # both names inside: fine
ln -s "$work/outside/pair" "$class/link_folder"
have_device=0
if mknod "$work/probe_dev" c 1 3 2>/dev/null; then
  rm -f "$work/probe_dev"; have_device=1
  mkdir -p "$class/device"; cp "$ref/shader.vert" "$class/device/"; mknod "$class/device/shader.frag" c 1 3
fi
# Names.
/usr/bin/python3 - "$class" "$ref" <<'PY'
import os, shutil, sys
cls, ref = sys.argv[1].encode(), sys.argv[2]
names = [b"new\nline", b"tab\there", b"esc\x1b]0;pwned\x07", b"not-utf8-\xff\xfe", b"=HYPERLINK(1)",
         b"L" * 250]
for n in names:
    d = os.path.join(cls, n)
    os.mkdir(d)
    for f in ("shader.vert", "shader.frag"):
        shutil.copy(os.path.join(ref, f).encode(), os.path.join(d, f.encode()))
os.mkdir(os.path.join(cls, b"summary.json"))
os.mkdir(os.path.join(cls, b".hidden"))
open(os.path.join(cls, b"stray.zip"), "wb").write(b"PK\x03\x04")
PY

args=(--submissions "$class" --jobs 2 --timeout 20 --quality quick --format text,html,junit)
set +e
"$bin" grade "${args[@]}" --out "$work/out" 2>"$work/progress.txt" >"$work/table.txt"
rc=$?
set -e
cat "$work/table.txt"
(( rc == 0 )) || { cat "$work/progress.txt"; fail "the batch exited $rc, expected 0"; }
# No control character from a name or a message reaches the terminal.
/usr/bin/python3 - "$work/progress.txt" "$work/table.txt" <<'PY'
import sys
for p in sys.argv[1:]:
    data = open(p, "rb").read()
    bad = sorted({c for c in data if (c < 0x20 and c not in (0x0a, 0x09)) or c == 0x7f})
    assert not bad, f"{p} holds control bytes {bad}"
    assert b"\xc2\x9b" not in data and b"\xff" not in data, p
print("ok: no control character on stderr or stdout")
PY
/usr/bin/python3 - "$work/out" "$work/outside/secret.txt" "$have_device" <<'PY'
import csv, io, json, os, sys
out, secret_file, have_device = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
rows = {}
raw = open(os.path.join(out, "summary.csv"), "rb").read()
text = raw.decode("utf-8")  # every name is valid UTF-8 in the summary
for r in csv.DictReader(io.StringIO(text, newline="")):
    assert r["name"] not in rows, r["name"]
    rows[r["name"]] = r
sym = "is a symbolic link: submit the file itself"
exact = {  # name: (verdict, error); scores checked below
    "good": ("pass", ""),
    "hard_inside": ("pass", ""),
    "link_classmate": ("error", "shader.frag " + sym),
    "link_secret": ("error", "shader.frag " + sym),
    "hard_outside": ("error", "shader.frag is a hard link to a file outside the submission (it has 2 names): submit a copy of the file itself"),
    "fifo": ("error", "shader.frag is a FIFO (a named pipe), not a file: submit the file itself"),
    "new\nline": ("pass", ""), "tab\there": ("pass", ""), "esc\x1b]0;pwned\x07": ("pass", ""),
    "not-utf8-\\xff\\xfe": ("pass", ""), "'=HYPERLINK(1)": ("pass", ""), "L" * 250: ("pass", ""),
    "link_folder": ("not graded", "a symbolic link: a submission is a folder of its own, not a link to one"),
    "summary.json": ("not graded", "named like a file fiatlux writes into --out: rename the folder to have it graded"),
    ".hidden": ("not graded", "hidden (the name starts with '.'): not a submission; rename it to have it graded"),
    "stray.zip": ("not graded", "a file, not a folder: each submission is a folder (unpack an archive into one)"),
}
if have_device:
    exact["device"] = ("error", "shader.frag is a device, not a file: submit the file itself")
assert set(rows) == set(exact), f"rows {sorted(set(rows) ^ set(exact))} differ"
for name, (verdict, error) in exact.items():
    r = rows[name]
    assert (r["verdict"], r["error"]) == (verdict, error), (name, r)
    if verdict == "pass":
        assert float(r["score"]) == float(r["max_score"]) > 0, (name, r)
    if verdict == "error":
        assert float(r["score"]) == 0 < float(r["max_score"]), (name, r)
    if verdict == "not graded":
        assert r["score"] == r["max_score"] == "", (name, r)
s = json.load(open(os.path.join(out, "summary.json")))
assert s["class"]["students"] == s["class"]["graded"] == len(exact) - 4, s["class"]
assert s["class"]["not_graded"] == 4 and not s["pending"], s["class"]
escaped = [st for st in s["students"] if st.get("name_escaped")]
assert [st["name"] for st in escaped] == ["not-utf8-\\xff\\xfe"], escaped
names = {st["name"] for st in s["students"]}
assert "new\nline" in names and "esc\x1b]0;pwned\x07" in names, names  # stored as they are
assert {e["name"] for e in s["not_graded"]} == {"link_folder", "summary.json", ".hidden", "stray.zip"}
# report.json names its submission the same way; the results live in folders of the same bytes.
r = json.load(open(os.path.join(out.encode(), b"not-utf8-\xff\xfe", b"report.json")))
assert r["submission"] == "not-utf8-\\xff\\xfe" and r["submission_escaped"] is True, r["submission"]
# Nothing a report shows comes from a file other than the student's own.
secret = open(secret_file).read().strip()
for who in ("link_secret", "link_classmate"):
    for f in os.listdir(os.path.join(out, who)):
        body = open(os.path.join(out, who, f), encoding="utf-8", errors="replace").read()
        assert "secret-hash" not in body and secret[:10] not in body, (who, f)
        assert "void main" not in body, (who, f)  # no source shown: nothing was read
print(f"ok: {len(exact)} entries, each with its exact row")
PY
# A rerun grades nothing and rewrites the same summary; merge handles every name.
cp "$work/out/summary.json" "$work/summary.before"; cp "$work/out/summary.csv" "$work/summary_csv.before"
"$bin" grade "${args[@]}" --out "$work/out" 2>"$work/rerun.txt" >/dev/null || fail "rerun exit $?"
grep -q "already graded, 0 to grade" "$work/rerun.txt" || { cat "$work/rerun.txt"; fail "rerun regraded"; }
cmp "$work/summary.before" "$work/out/summary.json" || fail "summary.json changed on rerun"
cmp "$work/summary_csv.before" "$work/out/summary.csv" || fail "summary.csv changed on rerun"
"$bin" merge "$work/out" --out "$work/merged" >/dev/null 2>"$work/merge.txt" || { cat "$work/merge.txt"; fail "merge"; }
/usr/bin/python3 "$here/compare.py" same-summary "$work/out" "$work/merged"

# The grader's own failure: TMPDIR takes nothing. Both submissions stay pending, exit 3, once.
small=$work/small; pair "$small/ann"; pair "$small/bob"
if mkdir -p "$work/fulltmp" && mount -t tmpfs -o size=64k,nr_inodes=8 tmpfs "$work/fulltmp" 2>/dev/null; then
  for i in 1 2 3 4 5 6 7 8; do touch "$work/fulltmp/f$i" 2>/dev/null || break; done
  dd if=/dev/zero of="$work/fulltmp/fill" bs=4k 2>/dev/null || true
  full=$work/fulltmp; echo "TMPDIR: a full tmpfs"
else
  full=$work/not_a_folder; : > "$full"; echo "TMPDIR: a file (no mount here)"
fi
set +e
TMPDIR=$full "$bin" grade --submissions "$small" --out "$work/out_tmp" --jobs 2 --quality quick \
  >/dev/null 2>"$work/tmp_err.txt"
rc=$?
set -e
cat "$work/tmp_err.txt"
(( rc == 3 )) || fail "a full TMPDIR exited $rc, expected 3"
(( $(grep -c "cannot create a temporary folder" "$work/tmp_err.txt") == 1 )) || fail "the failure is not reported once"
grep -q "the grader itself failed on 2 submissions" "$work/tmp_err.txt" || fail "no batch message"
[[ ! -e $work/out_tmp/ann/report.json && ! -e $work/out_tmp/bob/report.json ]] || fail "a grader failure was saved as a result"
/usr/bin/python3 - "$work/out_tmp" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
assert s["pending"] == ["ann", "bob"] and s["class"]["graded"] == 0, s
csv = open(sys.argv[1] + "/summary.csv").read()
assert csv.endswith("ann,,,pending,,,\nbob,,,pending,,,\n"), csv
print("ok: the grader's failure left both pending")
PY
"$bin" grade --submissions "$small" --out "$work/out_tmp" --jobs 2 --quality quick >/dev/null 2>&1 \
  || fail "the rerun with a working TMPDIR exited $?"
/usr/bin/python3 "$here/compare.py" complete "$work/out_tmp" 2

# The grader's own failure in every child: no GL driver (EGL finds no driver files). Pending, exit 3,
# the cause once with its count; the rerun with the driver grades them.
set +e
LIBGL_DRIVERS_PATH=/nonexistent "$bin" grade --submissions "$small" --out "$work/out_drv" --jobs 2 \
  --backend egl --quality quick >/dev/null 2>"$work/drv_err.txt"
rc=$?
set -e
cat "$work/drv_err.txt"
(( rc == 3 )) || fail "no GL driver exited $rc, expected 3"
grep -q "the grader itself failed on 2 submissions" "$work/drv_err.txt" || fail "no batch message"
(( $(grep -c "eglInitialize failed.*(2)$" "$work/drv_err.txt") == 1 )) || fail "the cause is not reported once with its count"
[[ ! -e $work/out_drv/ann/report.json ]] || fail "no GL driver was saved as a student's result"
"$bin" grade --submissions "$small" --out "$work/out_drv" --jobs 2 --backend egl --quality quick >/dev/null 2>&1 \
  || fail "the rerun with the driver exited $?"
/usr/bin/python3 "$here/compare.py" complete "$work/out_drv" 2

# A read-only out folder: exit 3 before any grading.
ro=""
if [[ $(id -u) != 0 ]]; then
  mkdir -p "$work/ro_out"; chmod 555 "$work/ro_out"; ro=$work/ro_out
elif mkdir -p "$work/ro_out" && mount -t tmpfs -o ro,size=64k tmpfs "$work/ro_out" 2>/dev/null; then
  ro=$work/ro_out
fi
if [[ -n $ro ]]; then
  set +e
  "$bin" grade --submissions "$small" --out "$ro" --quality quick >/dev/null 2>"$work/ro_err.txt"
  rc=$?
  set -e
  cat "$work/ro_err.txt"
  (( rc == 3 )) || fail "a read-only out folder exited $rc, expected 3"
  grep -q "cannot write into the out folder" "$work/ro_err.txt" || fail "no clear message"
  grep -q "grade: 2 submissions" "$work/ro_err.txt" && fail "grading started"
else
  echo "skipped: a read-only folder (root without mount)"
fi

# Two graders on one out folder: the second is refused and names the first.
slow=$work/slow; mkdir -p "$slow"; cp -r "$here/hostile/infinite_loop" "$slow/loop"
"$bin" grade --submissions "$slow" --out "$work/out_two" --timeout 4 --quality quick >/dev/null 2>&1 &
first=$!
for _ in $(seq 100); do [[ -s $work/out_two/.fiatlux-grade.lock ]] && break; sleep 0.1; done
set +e
"$bin" grade --submissions "$slow" --out "$work/out_two" --timeout 4 --quality quick >/dev/null 2>"$work/two.txt"
rc=$?
set -e
cat "$work/two.txt"
(( rc == 2 )) || fail "a second grader exited $rc, expected 2"
grep -q "another fiatlux grade (pid $first on " "$work/two.txt" || fail "the message does not name pid $first"
wait $first || fail "the first grader exited $?"
[[ -f $work/out_two/loop/report.json ]] || fail "the first grader's result is missing"
echo "PASS"
