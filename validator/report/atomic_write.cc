#include "report/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace fiatlux::report {
namespace {

Error write_error(ErrorKind kind, const std::string& path, const std::string& why) {
  return make_error(kind, "cannot write '" + path + "': " + why, {},
                    "check that the folder exists and is writable");
}

bool write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// After the rename: the folder's entry is on disk too, so a crash keeps the new file.
void sync_folder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

Status write_file_atomic(const std::string& path, const std::string& text, ErrorKind failure) {
  if (path == "-") {
    std::cout << text << std::flush;
    return std::cout ? ok_status() : Status(write_error(failure, path, "stdout is closed"));
  }
  if (path.empty() || path.back() == '/') return write_error(failure, path, "not a file name");
  // The temporary lives in the target's folder: rename() is atomic only within one file system.
  const size_t slash = path.rfind('/');
  const std::string dir =
      slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmp = dir + "/" + kTemporaryPrefix + name + ".XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) return write_error(failure, path, std::strerror(errno));
  const bool written = write_all(fd, text) && ::fsync(fd) == 0;
  const int saved = errno;
  // mkstemp makes the file 0600; a report is for others (a grader, a web server) to read too.
  ::fchmod(fd, 0644);
  if (::close(fd) != 0 || !written) {
    ::unlink(tmp.c_str());
    return write_error(failure, path, std::strerror(written ? errno : saved));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    return write_error(failure, path, why);
  }
  sync_folder(dir);
  return ok_status();
}

}  // namespace fiatlux::report
