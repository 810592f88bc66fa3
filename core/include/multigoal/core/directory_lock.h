#pragma once
/// \file
/// \brief One writer per output directory: an exclusive lock held while a command appends to
/// or replaces the files of a sweep directory, so that two sweeps into one directory neither
/// lose nor duplicate rows.

#include <string>

namespace multigoal {

/// \brief flock(2) on DIR/.multigoal.lock, taken without waiting and held until destruction.
/// The lock file holds the owner's process id, which the refusal names: DataError "DIR:
/// another multigoal process (pid N) is writing this directory; wait for it or use another
/// directory". The lock is advisory and released by the kernel when its holder exits, however
/// it exits, so a killed sweep never leaves a stale lock; the file itself stays. Forked
/// children share the lock; programs started with exec do not (close-on-exec).
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace multigoal
