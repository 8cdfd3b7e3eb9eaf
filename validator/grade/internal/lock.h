// Before a run grades anything: its out folder must take a file (written, synced, renamed and
// removed, as every result is), and no other grader may be writing to it. The lock is
// OUT/.fiatlux-grade.lock, held with flock(2) for the whole run: the kernel drops it when the
// process ends, even by kill -9, so a stale lock never blocks the next run. The file names the
// holder ("pid 1234 on host") for the message the second grader gives.
#pragma once

#include <string>

#include "common/expected.h"

namespace fiatlux::grade {

class OutFolderLock {
 public:
  OutFolderLock() = default;
  OutFolderLock(const OutFolderLock&) = delete;
  OutFolderLock& operator=(const OutFolderLock&) = delete;
  ~OutFolderLock();

  // Takes the lock; fails when another process holds it, naming that process, or when the
  // folder takes no file.
  Status acquire(const std::string& out_dir, const std::string& what);
  // Whether acquire failed because another process holds the lock (not because of the folder).
  bool busy() const { return busy_; }

 private:
  int fd_ = -1;
  bool busy_ = false;
};

// Writes, syncs and removes a 4 KiB probe file in `dir`: a read-only folder, a full disk or a
// missing permission fails here, before anything is graded.
Status check_writable(const std::string& dir);

}  // namespace fiatlux::grade
