#include "grade/internal/files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "report/atomic_write.h"

namespace fiatlux::grade {
namespace {

namespace fs = std::filesystem;

}  // namespace

Status make_dirs(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path, ec))
    return make_error(ErrorKind::Internal,
                      "cannot create the folder '" + path + "'" + (ec ? ": " + ec.message() : ""));
  return ok_status();
}

std::optional<std::string> read_whole(const std::string& path, size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string s;
  char buf[1 << 16];
  while (in && s.size() < max_bytes) {
    in.read(buf, sizeof buf);
    s.append(buf, static_cast<size_t>(in.gcount()));
  }
  if (in.bad()) return std::nullopt;
  if (s.size() > max_bytes) s.resize(max_bytes);
  return s;
}

void remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(report::kTemporaryPrefix, 0) == 0)
      fs::remove(it->path(), ec);
  }
}

void remove_tree(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

uint64_t fnv1a64(const std::string& data, uint64_t seed) {
  uint64_t h = seed;
  for (unsigned char c : data) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace fiatlux::grade
