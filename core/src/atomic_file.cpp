#include "multigoal/core/atomic_file.h"

#include <unistd.h>
#include <cstdio>
#include <stdexcept>

namespace multigoal {

AtomicFile::AtomicFile(std::string target)
    : target_(std::move(target)),
      temporary_(target_ + ".tmp." + std::to_string(static_cast<long>(::getpid()))),
      out_(temporary_, std::ios::out | std::ios::trunc) {
  if (!out_) throw std::runtime_error(target_ + ": cannot open for writing");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(target_ + ": write failed");
  out_.close();
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error(target_ + ": cannot rename the temporary file into place");
  }
  committed_ = true;
}

}  // namespace multigoal
