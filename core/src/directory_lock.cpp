#include "multigoal/core/directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "multigoal/core/errors.h"

namespace multigoal {

DirectoryLock::DirectoryLock(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / ".multigoal.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw DataError(path + ": cannot open the lock (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char owner[32] = {};
    const ssize_t got = ::pread(fd_, owner, sizeof owner - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK) {
      throw DataError(path + ": cannot take the lock (" + std::strerror(error) + ")");
    }
    std::size_t digits = 0;  // the owner's pid, if it wrote one
    while (static_cast<ssize_t>(digits) < got && owner[digits] >= '0' && owner[digits] <= '9') {
      ++digits;
    }
    const std::string pid(owner, digits);
    throw DataError(dir + ": another multigoal process" +
                    (pid.empty() ? "" : " (pid " + pid + ")") +
                    " is writing this directory; wait for it or use another directory");
  }
  const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
  // The pid only improves another process's message; the lock is held either way.
  const bool noted = ::ftruncate(fd_, 0) == 0 &&
                     ::pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
  static_cast<void>(noted);
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace multigoal
