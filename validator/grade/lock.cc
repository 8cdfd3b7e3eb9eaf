#include "grade/internal/lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "grade/internal/files.h"
#include "report/atomic_write.h"

namespace fiatlux::grade {

OutFolderLock::~OutFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the flock; the file stays (unlinking would race)
}

Status OutFolderLock::acquire(const std::string& out, const std::string& what) {
  const std::string path = out + "/.fiatlux-grade.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0)
    return make_error(
        ErrorKind::Internal,
        "cannot write into the out folder '" + out + "' (" + path + "): " + std::strerror(errno),
        {}, "give an --out folder this user can write to, on a disk with room");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder;
    char buf[256];
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    if (n > 0) holder.assign(buf, static_cast<size_t>(n));
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      return make_error(ErrorKind::Internal, "cannot lock '" + path + "': " + std::strerror(err));
    busy_ = true;
    return make_error(ErrorKind::Usage,
                      "another " + what + " (" + (holder.empty() ? "unknown process" : holder) +
                          ") is writing to '" + out + "'",
                      {}, "wait for it to finish, or give this run another --out");
  }
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  const std::string me = "pid " + std::to_string(::getpid()) + " on " + host + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The lock is held; the holder's name is only for the message of a second grader.
  }
  return ok_status();
}

Status check_writable(const std::string& dir) {
  const std::string probe = dir + "/.fiatlux-write-check";
  auto st = report::write_file_atomic(probe, std::string(4096, '\n'), ErrorKind::Internal);
  ::unlink(probe.c_str());
  if (!st)
    return make_error(ErrorKind::Internal,
                      "the out folder '" + dir + "' takes no file: " + st.error().message, {},
                      "give an --out folder this user can write to, on a disk with room");
  return ok_status();
}

}  // namespace fiatlux::grade
