// Which shader program a host lookup belongs to: the program builds of every file (scanner.h's
// ProgramBuild) matched to the linted pair and the `--host-pair` pairs by their shader paths, and
// each lookup's program expression matched to a build.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hostlint/hostlint.h"
#include "hostlint/internal/scanner.h"

namespace fiatlux::hostlint {

enum class ProgramFit {
  Own,      // built from the linted pair's files
  Other,    // built from another pair's files, or from files other than the linted pair's
  Unknown,  // no build reaches it: judged by its name alone
};

class ProgramIndex {
 public:
  ProgramIndex(const std::vector<HostScan>& scans, const HostLintOptions& options);
  ProgramFit fit(const Lookup& l) const;

 private:
  // 0: the linted pair, 1...: options.others in order, -1: none of them.
  int pair_of(const ProgramBuild& b) const;
  const ProgramBuild* build_for(const Lookup& l) const;
  ProgramFit compute_fit(const Lookup& l) const;

  std::vector<std::vector<std::string>> pairs_;  // each pair's two paths
  // The builds by the member they are kept in ("lit" of "this->lit"), with their pair_of.
  std::map<std::string, std::vector<std::pair<const ProgramBuild*, int>>> builds_;
  bool own_built_ = false;  // some build is the linted pair's: the others are other programs
  std::map<const Lookup*, ProgramFit> fits_;  // every scanned lookup's, worked out once
};

// How many trailing path components two paths share ("shaders/phong.vert" and
// "/home/a/proj/shaders/phong.vert": 2), '/' and '\\' alike.
int shared_tail(const std::string& a, const std::string& b);

}  // namespace fiatlux::hostlint
