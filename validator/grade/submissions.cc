#include "grade/internal/submissions.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "grade/internal/files.h"
#include "grade/internal/submission_files.h"

namespace fiatlux::grade {
namespace fs = std::filesystem;

namespace {

// Why an entry (known by lstat, never followed) is not a submission, or "" when it is one.
std::string not_a_submission(const std::string& name, const struct stat& st) {
  if (name[0] == '.')
    return "hidden (the name starts with '.'): not a submission; rename it to have it graded";
  if (S_ISLNK(st.st_mode))
    return "a symbolic link: a submission is a folder of its own, not a link to one";
  if (S_ISREG(st.st_mode))
    return "a file, not a folder: each submission is a folder (unpack an archive into one)";
  if (!S_ISDIR(st.st_mode)) return "a FIFO, device or socket, not a folder";
  if (!safe_name(name))
    return "named like a file fiatlux writes into --out: rename the folder to have it graded";
  return "";
}

}  // namespace

std::vector<Submission> list_submissions(const std::string& dir, const std::string& exclude,
                                         std::vector<NotGraded>& not_graded) {
  std::vector<Submission> out;
  std::error_code ec;
  const fs::path ex = exclude.empty() ? fs::path() : fs::weakly_canonical(exclude, ec);
  const fs::path root = fs::weakly_canonical(dir, ec);
  std::vector<NotGraded> skipped;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty()) continue;
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0) {
      skipped.push_back({name, std::string("cannot be examined: ") + std::strerror(errno)});
      continue;
    }
    const fs::path abs = root / name;  // no link is followed: an entry that is one is refused
    if (!ex.empty() && abs == ex) continue;
    if (const std::string why = not_a_submission(name, st); !why.empty()) {
      skipped.push_back({name, why});
      continue;
    }
    out.push_back({name, abs.string()});
  }
  std::sort(out.begin(), out.end(),
            [](const Submission& a, const Submission& b) { return a.name < b.name; });
  std::sort(skipped.begin(), skipped.end(),
            [](const NotGraded& a, const NotGraded& b) { return a.name < b.name; });
  not_graded.insert(not_graded.end(), skipped.begin(), skipped.end());
  return out;
}

std::vector<NotGraded> select_shard(const std::vector<NotGraded>& all, const Shard& shard) {
  std::vector<NotGraded> out;
  for (const auto& s : all)
    if (shard_of(s.name, shard.count) == shard.index) out.push_back(s);
  return out;
}

int shard_of(const std::string& name, int count) {
  if (count <= 1) return 0;
  return static_cast<int>(fnv1a64(name) % static_cast<uint64_t>(count));
}

std::vector<Submission> select_shard(const std::vector<Submission>& all, const Shard& shard) {
  std::vector<Submission> out;
  for (const auto& s : all)
    if (shard_of(s.name, shard.count) == shard.index) out.push_back(s);
  return out;
}

bool parse_shard(const std::string& text, Shard& shard) {
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size()) return false;
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  auto digits = [](const std::string& s) {
    return s.size() <= 6 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(a) || !digits(b)) return false;
  const int i = std::stoi(a), n = std::stoi(b);
  if (n < 1 || i < 0 || i >= n) return false;
  shard = {i, n};
  return true;
}

std::string inputs_fingerprint(const std::string& spec_text, const Submission& s,
                               const std::string& vertex_file, const std::string& fragment_file) {
  uint64_t h = fnv1a64(spec_text);
  for (const auto& f : {vertex_file, fragment_file}) {
    h = fnv1a64(f, h);
    // A file far over the loader's limit is not read whole: its size and head identify it.
    const FileIdentity id = identify_submission_file(s.dir, f, 4u << 20);
    if (id.state != "file") {
      h = fnv1a64("\x01" + id.state, h);
      continue;
    }
    h = fnv1a64(std::to_string(id.size) + "\x02" + id.bytes, h);
  }
  return hex64(h);
}

bool safe_name(const std::string& name) {
  if (name.empty() || name[0] == '.' || name.size() > 255) return false;
  if (name == "summary.json" || name == "summary.csv") return false;  // OUT's own files
  return name.find('/') == std::string::npos && name.find('\0') == std::string::npos;
}

}  // namespace fiatlux::grade
