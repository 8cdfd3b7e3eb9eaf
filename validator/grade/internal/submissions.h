// Which submissions a run grades: the folders under --submissions, sorted by name, narrowed to a
// shard, and whether each one already has a complete result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grade/grade.h"

namespace fiatlux::grade {

struct Submission {
  std::string name;  // the folder's name, its bytes as they are: the student's id in every output
  std::string dir;   // absolute path
};

// An entry under --submissions that is not graded, and why (for the summary and a warning).
struct NotGraded {
  std::string name;
  std::string reason;
};

// The folders under `dir`, sorted by name (byte order), found with lstat (no link followed):
// every other entry goes to `not_graded` with its reason (a plain file, a hidden entry, a
// symbolic link, a FIFO or device, a folder named like OUT's own files), also sorted. `exclude`
// (the output folder, when it lies inside) is left out of both.
std::vector<Submission> list_submissions(const std::string& dir, const std::string& exclude,
                                         std::vector<NotGraded>& not_graded);
std::vector<NotGraded> select_shard(const std::vector<NotGraded>& all, const Shard& shard);

// The shard a name belongs to: a stable hash of the name modulo the count, so that a shard's slice
// depends only on the names in it (a late submission does not move the others).
int shard_of(const std::string& name, int count);
std::vector<Submission> select_shard(const std::vector<Submission>& all, const Shard& shard);

// A fingerprint of what a result depends on: the spec's text and the submission's two shaders
// (their bytes, or that they are missing or refused), read without following links
// (submission_files.h). A result whose fingerprint differs is stale.
std::string inputs_fingerprint(const std::string& spec_text, const Submission& s,
                               const std::string& vertex_file, const std::string& fragment_file);

// A name that can be a student's folder under --out: not empty, no '/', not "." or "..", not
// starting with '.' (OUT's own hidden files), not one of OUT's own files (summary.json,
// summary.csv), at most 255 bytes. Any other byte is fine (names.h says how each is written).
bool safe_name(const std::string& name);

}  // namespace fiatlux::grade
