#pragma once
/// \file
/// \brief Seconds elapsed on the steady clock since a stopwatch was started: the one clock of
/// planning times, solver times and sweep progress.

#include <chrono>

namespace multigoal {

/// \brief Starts at construction; seconds() reads it without stopping it, restart() sets it
/// back to zero. The steady clock: a planning time never jumps with the wall clock.
class Stopwatch {
 public:
  Stopwatch() : begin_(std::chrono::steady_clock::now()) {}

  /// \brief Seconds since construction or the last restart().
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
  }

  void restart() { begin_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point begin_;
};

}  // namespace multigoal
