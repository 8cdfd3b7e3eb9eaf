#include "grade/internal/submission_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <vector>

namespace fiatlux::grade {
namespace {
namespace fs = std::filesystem;

constexpr int kDirFlags = O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC;

// The kinds a submission may not hold, in the words of the reason.
const char* special_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO (a named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return nullptr;
}

// How many of the names under `root` (its whole tree, no link followed) are the file (dev, ino).
// Bounded: a submission holds a few files; past the bound the rest is not searched.
nlink_t names_inside(const std::string& root, dev_t dev, ino_t ino) {
  nlink_t n = 0;
  std::error_code ec;
  int seen = 0;
  for (fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
       !ec && it != end && seen < 100000; it.increment(ec), ++seen) {
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_dev == dev &&
        st.st_ino == ino)
      ++n;
  }
  return n;
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  int release() {
    const int f = fd;
    fd = -1;
    return f;
  }
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

// The '/'-separated parts of a relative name, or nothing when one of them is empty, "." or "..":
// such a name does not stay inside the submission.
std::optional<std::vector<std::string>> parts_inside(const std::string& rel) {
  std::vector<std::string> parts;
  for (size_t b = 0; b <= rel.size();) {
    size_t e = rel.find('/', b);
    if (e == std::string::npos) e = rel.size();
    parts.push_back(rel.substr(b, e - b));
    b = e + 1;
  }
  for (const auto& p : parts)
    if (p.empty() || p == "." || p == "..") return std::nullopt;
  return parts;
}

}  // namespace

OpenedFile open_submission_file(const std::string& root, const std::string& rel) {
  OpenedFile out;
  const auto inside = parts_inside(rel);
  if (!inside) {
    out.refused = "the file name '" + rel + "' does not name a file inside the submission";
    return out;
  }
  const std::vector<std::string>& parts = *inside;
  Fd dir;
  dir.fd = ::open(root.c_str(), kDirFlags);
  if (dir.fd < 0) {
    out.error = errno;
    if (errno == ELOOP || errno == ENOTDIR) {
      struct stat st {};
      if (::lstat(root.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
        out.refused = "the submission folder is a symbolic link: submit the folder itself";
    }
    return out;
  }
  std::string so_far;
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    so_far += (so_far.empty() ? "" : "/") + parts[i];
    struct stat st {};
    if (::fstatat(dir.fd, parts[i].c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) {
      out.error = errno;
      return out;
    }
    if (S_ISLNK(st.st_mode)) {
      out.refused = so_far + " is a symbolic link: submit the " +
                    std::string(last ? "file" : "folder") + " itself";
      return out;
    }
    if (const char* kind = special_kind(st.st_mode)) {
      out.refused = so_far + " is " + kind + ", not a file: submit the file itself";
      return out;
    }
    if (!last) {
      if (!S_ISDIR(st.st_mode)) {
        out.error = ENOTDIR;
        return out;
      }
      Fd next;
      next.fd = ::openat(dir.fd, parts[i].c_str(), kDirFlags);
      if (next.fd < 0) {
        out.error = errno;
        return out;
      }
      std::swap(dir.fd, next.fd);
      continue;
    }
    if (S_ISDIR(st.st_mode)) {
      out.error = EISDIR;
      return out;
    }
    Fd f;
    f.fd = ::openat(dir.fd, parts[i].c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (f.fd < 0) {
      out.error = errno;
      if (errno == ELOOP) out.refused = so_far + " is a symbolic link: submit the file itself";
      return out;
    }
    struct stat fst {};
    if (::fstat(f.fd, &fst) != 0 || !S_ISREG(fst.st_mode) || fst.st_ino != st.st_ino ||
        fst.st_dev != st.st_dev) {
      out.refused = so_far + " changed while it was being opened: submit the file itself";
      return out;
    }
    if (fst.st_nlink > 1 && names_inside(root, fst.st_dev, fst.st_ino) < fst.st_nlink) {
      out.refused = so_far + " is a hard link to a file outside the submission (it has " +
                    std::to_string(fst.st_nlink) + " names): submit a copy of the file itself";
      return out;
    }
    out.fd = f.release();
  }
  return out;
}

Expected<SourceFile> load_submission_file(const std::string& root, const std::string& rel,
                                          const std::string& what) {
  OpenedFile f = open_submission_file(root, rel);
  if (!f.refused.empty())
    return make_error(ErrorKind::Input, f.refused, Location{rel},
                      "a submission holds plain files only (no links, pipes or devices)");
  if (f.fd < 0) {
    if (f.error == EISDIR)
      return make_error(ErrorKind::Input, what + " '" + rel + "' is a directory, not a file",
                        Location{rel}, "name the file inside it");
    return make_error(ErrorKind::Input,
                      "cannot read " + what + " '" + rel + "': " + std::strerror(f.error),
                      Location{rel}, "submit the file under the name " + rel);
  }
  // Read through the descriptor just checked, whatever happens to the name meanwhile.
  const std::string proc = "/proc/self/fd/" + std::to_string(f.fd);
  auto loaded = load_text_file(proc, what);
  ::close(f.fd);
  if (!loaded) {
    Error e = loaded.error();
    e.message = replace_all(e.message, proc, rel);
    e.hint = replace_all(e.hint, proc, rel);
    if (e.where.file == proc) e.where.file = rel;
    return e;
  }
  loaded->path = rel;
  return loaded;
}

FileIdentity identify_submission_file(const std::string& root, const std::string& rel,
                                      size_t max_bytes) {
  FileIdentity id;
  OpenedFile f = open_submission_file(root, rel);
  if (!f.refused.empty()) {
    id.state = "refused: " + f.refused;
    return id;
  }
  if (f.fd < 0) {
    id.state = f.error == ENOENT ? "missing" : "unreadable: " + std::string(std::strerror(f.error));
    return id;
  }
  struct stat st {};
  if (::fstat(f.fd, &st) == 0) id.size = static_cast<long long>(st.st_size);
  char buf[1 << 16];
  while (id.bytes.size() < max_bytes) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    id.bytes.append(buf, static_cast<size_t>(n));
  }
  if (id.bytes.size() > max_bytes) id.bytes.resize(max_bytes);
  ::close(f.fd);
  id.state = "file";
  return id;
}

}  // namespace fiatlux::grade
