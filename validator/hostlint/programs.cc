#include "hostlint/internal/programs.h"

#include <set>

namespace fiatlux::hostlint {
namespace {

std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> out(1);
  for (char c : path) {
    if (c == '/' || c == '\\') {
      if (!out.back().empty()) out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

// "lit.ID" → "lit", "a->b" → "a", "lit" → "".
std::string parent(const std::string& key) {
  const size_t dot = key.rfind('.');
  const size_t arrow = key.rfind("->");
  const size_t colons = key.rfind("::");
  size_t cut = std::string::npos;
  for (size_t c : {dot, arrow, colons})
    if (c != std::string::npos && (cut == std::string::npos || c > cut)) cut = c;
  return cut == std::string::npos ? "" : key.substr(0, cut);
}

// A member named through its object: "this->lit", "self.lit", "this.lit" → "lit".
std::string member_key(const std::string& key) {
  for (const char* self : {"self.", "this.", "self->", "this->", "&self."}) {
    const std::string s = self;
    if (key.compare(0, s.size(), s) == 0) return key.substr(s.size());
  }
  return key;
}

}  // namespace

int shared_tail(const std::string& a, const std::string& b) {
  const auto x = components(a), y = components(b);
  int n = 0;
  while (static_cast<size_t>(n) < x.size() && static_cast<size_t>(n) < y.size() &&
         x[x.size() - 1 - static_cast<size_t>(n)] == y[y.size() - 1 - static_cast<size_t>(n)])
    ++n;
  return n;
}

ProgramIndex::ProgramIndex(const std::vector<HostScan>& scans, const HostLintOptions& options) {
  pairs_.push_back({options.vertex, options.fragment});
  for (const auto& o : options.others) pairs_.push_back({o.vertex, o.fragment});
  for (const auto& scan : scans) {
    for (const auto& b : scan.programs) {
      const int pair = pair_of(b);
      builds_[member_key(b.key)].emplace_back(&b, pair);
      own_built_ = own_built_ || pair == 0;
    }
  }
  for (const auto& scan : scans)
    for (const auto& l : scan.lookups) fits_[&l] = compute_fit(l);
}

int ProgramIndex::pair_of(const ProgramBuild& b) const {
  int best = -1, best_score = 0;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    for (const auto& pair_path : pairs_[p]) {
      if (pair_path.empty()) continue;
      for (const auto& path : b.shaders) {
        const int score = shared_tail(pair_path, path);
        if (score > best_score) {
          best_score = score;
          best = static_cast<int>(p);
        }
      }
    }
  }
  return best;
}

const ProgramBuild* ProgramIndex::build_for(const Lookup& l) const {
  for (std::string key = member_key(l.program); !key.empty(); key = parent(key)) {
    const auto it = builds_.find(key);
    if (it == builds_.end()) continue;
    std::set<int> pairs;
    for (const auto& [b, pair] : it->second) {
      if (b->function == l.function && b->where.file == l.where.file) return b;
      pairs.insert(pair);
    }
    // Elsewhere (a member set in init, a global): only when every build of that name agrees.
    return !l.program_param && pairs.size() == 1 ? it->second.front().first : nullptr;
  }
  return nullptr;
}

ProgramFit ProgramIndex::fit(const Lookup& l) const {
  const auto it = fits_.find(&l);
  return it != fits_.end() ? it->second : compute_fit(l);
}

ProgramFit ProgramIndex::compute_fit(const Lookup& l) const {
  const ProgramBuild* b = build_for(l);
  if (!b) return ProgramFit::Unknown;
  const int pair = pair_of(*b);
  if (pair == 0) return ProgramFit::Own;
  if (pair > 0 || own_built_) return ProgramFit::Other;
  return ProgramFit::Unknown;
}

}  // namespace fiatlux::hostlint
