#include "multigoal/core/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "multigoal/core/errors.h"

namespace multigoal {
namespace {

std::string errnoText() { return std::strerror(errno); }

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The file the output goes to: the target, or the file a symbolic link names (written through
// the link, which stays). Only a regular file or a missing path may be replaced.
std::string resolve(const std::string& target) {
  if (target.empty()) throw DataError("output file: the path is empty");
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) return target;  // missing: created
  std::string real = target;
  if (S_ISLNK(st.st_mode)) {
    std::error_code error;
    const auto resolved = std::filesystem::weakly_canonical(target, error);
    if (error) throw DataError(target + ": cannot follow the link (" + error.message() + ")");
    real = resolved.string();
    if (::stat(real.c_str(), &st) != 0) return real;
  }
  if (!S_ISREG(st.st_mode)) {
    throw DataError(target + ": " + kindOf(st.st_mode) + ", not a regular file: not replaced");
  }
  return real;
}

// Unique among the processes and threads that might write beside the same target.
std::string temporaryFor(const std::string& target) {
  static std::atomic<unsigned> counter{0};
  return target + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
         std::to_string(counter++);
}

}  // namespace

AtomicFile::AtomicFile(std::string target)
    : target_(resolve(target)), temporary_(temporaryFor(target_)) {
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) throw DataError(target + ": cannot be written (" + errnoText() + ")");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw DataError(target_ + ": write failed (" + errnoText() + ")");
  out_.close();
  if (out_.fail()) throw DataError(target_ + ": write failed (" + errnoText() + ")");
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw DataError(target_ + ": cannot replace it (" + errnoText() + ")");
  }
  committed_ = true;
}

}  // namespace multigoal
