#pragma once
/// \file
/// \brief Writing result files so that a reader never sees half of one: the content goes to
/// a temporary file beside the target, which is renamed over the target when complete.

#include <fstream>
#include <string>

namespace multigoal {

/// \brief An output file written to "TARGET.tmp.PID.N" and renamed to TARGET by commit().
/// Destroying it without commit() removes the temporary file and leaves TARGET untouched.
/// Only a regular file or a missing path is replaced (a symbolic link is written through): a
/// device, directory or pipe at TARGET is refused, as are an empty path and every failure to
/// write, with DataError "TARGET: what (the system's reason)".
class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// \brief Flushes, closes and renames onto the target. Throws DataError on failure.
  void commit();

 private:
  std::string target_;
  std::string temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace multigoal
