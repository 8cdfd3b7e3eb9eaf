# Shared by the Gradescope and PrairieLearn entry scripts: lay the student's files out as a class of
# one and grade it with `fiatlux grade` (so the container gets the same child process, timeout and
# memory cap as a batch), then copy the platform's results.json out.
#   fiatlux_grade_one_submission FROM_DIR FORMAT RESULTS_JSON
# Environment: FIATLUX_BIN (the binary), FIATLUX_SPEC (the spec), FIATLUX_TIMEOUT (s, default 10),
# FIATLUX_MEMORY (MB, default 2048), FIATLUX_QUALITY (default standard).

fiatlux_find_pair() {  # prints the folder holding the pair: FROM itself, or the shallowest below it
  # No link is followed (find -P, the default); a shader that is a link is found, to be refused.
  local from=$1 vert=$2 frag=$3 found
  if [[ -e $from/$vert || -L $from/$vert || -e $from/$frag || -L $from/$frag ]]; then echo "$from"; return; fi
  found=$(find -P "$from" -maxdepth 3 \( -type f -o -type l \) \( -name "$frag" -o -name "$vert" \) \
          -printf '%d %h\n' 2>/dev/null | sort -n | head -1 | cut -d' ' -f2-)
  echo "${found:-$from}"
}

# The rule `fiatlux grade` applies to a submission's files (docs/GRADING.md): prints why FILE
# (a path under the upload ROOT) is refused, or nothing when it is a plain file of the upload's
# own (or missing: fiatlux says so). No link is followed, nothing the file points at is read.
fiatlux_refusal() {
  local root=$1 file=$2 name=$3 links inside
  if [[ -L $file ]]; then echo "$name is a symbolic link: submit the file itself"; return; fi
  [[ -e $file ]] || return 0
  if [[ -p $file ]]; then echo "$name is a FIFO (a named pipe), not a file: submit the file itself"; return; fi
  if [[ -b $file || -c $file ]]; then echo "$name is a device, not a file: submit the file itself"; return; fi
  if [[ -S $file ]]; then echo "$name is a socket, not a file: submit the file itself"; return; fi
  [[ -f $file ]] || return 0
  links=$(stat -c %h -- "$file")
  if (( links > 1 )); then
    inside=$(find -P "$root" -samefile "$file" 2>/dev/null | wc -l)
    if (( inside < links )); then
      echo "$name is a hard link to a file outside the submission (it has $links names): submit a copy of the file itself"
    fi
  fi
}

# Writes the platform's results.json for a submission refused before grading: score 0, the reason.
fiatlux_refused_results() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import json, os, sys
fmt, out, why = sys.argv[1], sys.argv[2], sys.argv[3]
msg = "Not graded: " + why + "."
doc = ({"score": 0, "output": msg, "tests": []} if fmt == "gradescope"
       else {"gradable": True, "score": 0, "message": msg, "output": msg, "tests": []})
tmp = out + ".tmp"
json.dump(doc, open(tmp, "w"))
os.replace(tmp, out)
PY
}

fiatlux_spec_files() {  # prints "VERT FRAG" from the spec's "files" (defaults shader.vert shader.frag)
  /usr/bin/python3 - "$1" <<'PY'
import json, sys
try:
    f = json.load(open(sys.argv[1])).get("files", {})
except Exception:
    f = {}
print(f.get("vertex", "shader.vert"), f.get("fragment", "shader.frag"))
PY
}

fiatlux_grade_one_submission() {
  local from=$1 format=$2 results=$3
  local work; work=$(mktemp -d "${TMPDIR:-/tmp}/fiatlux-autograder.XXXXXX")
  local vert frag dir
  read -r vert frag < <(fiatlux_spec_files "$FIATLUX_SPEC")
  dir=$(fiatlux_find_pair "$from" "$vert" "$frag")
  mkdir -p "$work/class/submission" "$(dirname "$results")"
  local f why=""
  for f in "$vert" "$frag"; do
    [[ -n $why ]] || why=$(fiatlux_refusal "$from" "$dir/$f" "$f")
  done
  if [[ -n $why ]]; then  # a link, a pipe, a device: refused, and nothing it points at is read
    fiatlux_refused_results "$format" "$results" "$why"
    rm -rf "$work"
    return
  fi
  # Plain files only by now; -P: even so, never dereference.
  for f in "$vert" "$frag"; do [[ -f $dir/$f ]] && cp -P -- "$dir/$f" "$work/class/submission/"; done
  "$FIATLUX_BIN" grade --spec "$FIATLUX_SPEC" --submissions "$work/class" --out "$work/out" \
    --jobs 1 --timeout "${FIATLUX_TIMEOUT:-10}" --memory "${FIATLUX_MEMORY:-2048}" \
    --quality "${FIATLUX_QUALITY:-standard}" --format "$format" --quiet || true
  mkdir -p "$(dirname "$results")"
  local produced=$work/out/submission/$format.json
  if [[ -f $produced ]]; then
    cp "$produced" "$results.tmp" && mv "$results.tmp" "$results"
  else  # the grader itself failed: say so in the platform's own terms, never leave no file
    /usr/bin/python3 - "$format" "$results" <<'PY'
import json, sys
fmt, out = sys.argv[1], sys.argv[2]
msg = "fiatlux could not grade this submission (an autograder problem: please tell the course staff)."
doc = ({"score": 0, "output": msg, "tests": []} if fmt == "gradescope"
       else {"gradable": False, "score": 0, "message": msg, "output": msg, "tests": []})
json.dump(doc, open(out, "w"))
PY
  fi
  cp "$work/out/submission/report.json" "$(dirname "$results")/fiatlux-report.json" 2>/dev/null || true
  rm -rf "$work"
}
