#include "grade/submissions.h"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "grade/files.h"

namespace fiatlux::grade {
namespace fs = std::filesystem;

std::vector<Submission> list_submissions(const std::string& dir, const std::string& exclude,
                                         std::vector<std::string>& skipped) {
  std::vector<Submission> out;
  std::error_code ec;
  const fs::path ex = exclude.empty() ? fs::path() : fs::weakly_canonical(exclude, ec);
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (!it->is_directory(e2)) {
      skipped.push_back(name);
      continue;
    }
    const fs::path abs = fs::weakly_canonical(it->path(), e2);
    if (!ex.empty() && abs == ex) continue;
    if (!safe_name(name)) {
      skipped.push_back(name);
      continue;
    }
    out.push_back({name, abs.string()});
  }
  std::sort(out.begin(), out.end(),
            [](const Submission& a, const Submission& b) { return a.name < b.name; });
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
    const std::string path = s.dir + "/" + f;
    struct stat st {};
    h = fnv1a64(f, h);
    if (::stat(path.c_str(), &st) != 0) {
      h = fnv1a64("\x01missing", h);
      continue;
    }
    // A file far over the loader's limit is not read whole: its size and head identify it.
    const auto text = read_whole(path, 4u << 20);
    h = fnv1a64(std::to_string(st.st_size) + "\x02" + text.value_or("\x01unreadable"), h);
  }
  return hex64(h);
}

bool safe_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > 200) return false;
  if (name == "summary.json" || name == "summary.csv") return false;  // OUT's own files
  for (unsigned char c : name)
    if (c == '/' || c < 0x20 || c == 0x7f) return false;
  return true;
}

}  // namespace fiatlux::grade
