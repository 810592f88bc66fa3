#include "multigoal/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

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

// The file the output goes to: a regular file or a missing path; a symbolic link is refused,
// never followed.
std::string resolve(const std::string& target) {
  if (target.empty()) throw DataError("output file: the path is empty");
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) return target;  // missing: created
  if (S_ISLNK(st.st_mode)) {
    throw DataError(target +
                    ": a symbolic link, not followed: not replaced (write to the file "
                    "it names, or remove the link)");
  }
  if (!S_ISREG(st.st_mode)) {
    throw DataError(target + ": " + kindOf(st.st_mode) + ", not a regular file: not replaced");
  }
  return target;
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
  // Made new here: a link or file already at the temporary's name is never written through.
  const int fd =
      ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw DataError(target + ": cannot be written (" + errnoText() + ")");
  ::close(fd);
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) {
    const std::string why = errnoText();
    std::remove(temporary_.c_str());
    throw DataError(target + ": cannot be written (" + why + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::finish() {
  if (finished_) return;
  out_.flush();
  if (!out_) throw DataError(target_ + ": write failed (" + errnoText() + ")");
  out_.close();
  if (out_.fail()) throw DataError(target_ + ": write failed (" + errnoText() + ")");
  // On disk before it takes the target's name (a file system may report a full disk only here).
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = errnoText();
    if (fd >= 0) ::close(fd);
    throw DataError(target_ + ": write failed (" + why + ")");
  }
  ::close(fd);
  finished_ = true;
}

void AtomicFile::commit() {
  finish();
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw DataError(target_ + ": cannot replace it (" + errnoText() + ")");
  }
  committed_ = true;
}

void refuseLink(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    throw DataError(path + ": a symbolic link, not followed");
  }
}

void refuseLinksInside(const std::string& dir, const std::vector<std::string>& subdirs) {
  auto scan = [](const std::filesystem::path& d) {
    std::error_code error;
    for (std::filesystem::directory_iterator it(d, error), end; !error && it != end;
         it.increment(error)) {
      refuseLink(it->path().string());
    }
  };
  scan(dir);
  for (const auto& sub : subdirs) {
    const auto path = std::filesystem::path(dir) / sub;
    refuseLink(path.string());
    scan(path);
  }
}

void makeOutputDirectory(const std::string& dir) {
  refuseLink(dir);
  std::error_code made;
  std::filesystem::create_directories(dir, made);
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw DataError(dir + ": cannot be made a directory" +
                    (made ? " (" + made.message() + ")"
                          : std::string(" (") + kindOf(st.st_mode) + " is there)"));
  }
}

}  // namespace multigoal
