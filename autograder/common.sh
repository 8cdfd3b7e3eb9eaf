# Shared by the Gradescope and PrairieLearn entry scripts: lay the student's files out as a class of
# one and grade it with `fiatlux grade` (so the container gets the same child process, timeout and
# memory cap as a batch), then copy the platform's results.json out.
#   fiatlux_grade_one_submission FROM_DIR FORMAT RESULTS_JSON
# Environment: FIATLUX_BIN (the binary), FIATLUX_SPEC (the spec), FIATLUX_TIMEOUT (s, default 10),
# FIATLUX_MEMORY (MB, default 2048), FIATLUX_QUALITY (default standard).

fiatlux_find_pair() {  # prints the folder holding the pair: FROM itself, or the shallowest below it
  local from=$1 vert=$2 frag=$3 found
  if [[ -f $from/$vert || -f $from/$frag ]]; then echo "$from"; return; fi
  found=$(find "$from" -maxdepth 3 -type f \( -name "$frag" -o -name "$vert" \) -printf '%d %h\n' 2>/dev/null |
          sort -n | head -1 | cut -d' ' -f2-)
  echo "${found:-$from}"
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
  mkdir -p "$work/class/submission"
  for f in "$vert" "$frag"; do [[ -f $dir/$f ]] && cp "$dir/$f" "$work/class/submission/"; done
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
