// Which submissions a run grades: the folders under --submissions, sorted by name, narrowed to a
// shard, and whether each one already has a complete result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grade/grade.h"

namespace fiatlux::grade {

struct Submission {
  std::string name;  // the folder's name: the student's id in every output
  std::string dir;   // absolute path
};

// The folders under `dir` (not files, not names starting with '.'), sorted by name; `exclude` (the
// output folder, when it lies inside) is left out. `skipped` collects the entries that are not
// submissions, for a warning.
std::vector<Submission> list_submissions(const std::string& dir, const std::string& exclude,
                                         std::vector<std::string>& skipped);

// The shard a name belongs to: a stable hash of the name modulo the count, so that a shard's slice
// depends only on the names in it (a late submission does not move the others).
int shard_of(const std::string& name, int count);
std::vector<Submission> select_shard(const std::vector<Submission>& all, const Shard& shard);

// A fingerprint of what a result depends on: the spec's text and the submission's two shaders
// (their bytes, or that they are missing). A result whose fingerprint differs is stale.
std::string inputs_fingerprint(const std::string& spec_text, const Submission& s,
                               const std::string& vertex_file, const std::string& fragment_file);

// A name safe as a folder name under --out: not empty, no '/', no control characters, not "." or
// "..", not one of OUT's own files (summary.json, summary.csv).
bool safe_name(const std::string& name);

}  // namespace fiatlux::grade
