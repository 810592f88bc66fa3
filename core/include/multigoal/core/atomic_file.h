#pragma once
/// \file
/// \brief Writing result files so that a reader never sees half of one: the content goes to
/// a temporary file beside the target, which is renamed over the target when complete.

#include <fstream>
#include <string>
#include <vector>

namespace multigoal {

/// \brief An output file written to "TARGET.tmp.PID.N" and renamed to TARGET by commit().
/// Destroying it without commit() removes the temporary file and leaves TARGET untouched.
/// Only a regular file or a missing path is replaced: a symbolic link at TARGET is never
/// followed (a link planted in an output directory would send the write elsewhere), and a
/// device, directory or pipe is refused, as are an empty path and every failure to write
/// (a full disk: ENOSPC, EDQUOT), with DataError "TARGET: what (the system's reason)"; the
/// temporary is made new (O_EXCL, O_NOFOLLOW), and its content is on disk (fsync) before the
/// rename, so a file a resume reads is whole or absent.
class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// \brief Flushes, closes and syncs the temporary (everything that can fail for want of
  /// space), without replacing the target: files that belong together (a run's path and its
  /// summary) are all finished before any is committed. Throws DataError on failure.
  void finish();
  /// \brief finish() (unless done), then renames onto the target. Throws DataError on failure.
  void commit();

 private:
  std::string target_;
  std::string temporary_;
  std::ofstream out_;
  bool finished_ = false;
  bool committed_ = false;
};

/// \brief Makes `dir` a directory to write into, inside an output directory (a sweep's paths/,
/// plots/, ompl/): created with its missing parents, or an existing directory; a symbolic link
/// there is refused, never followed (every file written inside would go where it points), with
/// DataError "DIR: ...", as is anything else that is not a directory.
void makeOutputDirectory(const std::string& dir);

/// \brief Throws DataError "PATH: a symbolic link, not followed" when `path` is one: a reader
/// of an output directory (merge reading a shard) takes its files as they are there.
void refuseLink(const std::string& path);

/// \brief refuseLink for every entry of the directory `dir` (when it exists) and of each of
/// its `subdirs` (a sweep's paths/, plots/, ompl/): one policy for an output directory that a
/// command writes and reads, checked before it reads or writes anything there.
void refuseLinksInside(const std::string& dir, const std::vector<std::string>& subdirs);

}  // namespace multigoal
