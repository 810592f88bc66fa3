#pragma once
/// \file
/// \brief The exception types of multigoal. Outcomes of planning are values; exceptions are only
/// for misuse and malformed input, and their messages name where the problem is.

#include <stdexcept>
#include <string>

namespace multigoal {

/// \brief A data file (robot, profile, task, scene) is missing, malformed or inconsistent.
/// The message starts with "FILE:LINE: " where the line is known.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A caller passed an argument that cannot be used (wrong size, NaN, zero quaternion, ...).
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// \brief The command was stopped by a signal (SIGINT, SIGTERM) while a program it started was
/// running; what had been written is complete (outputs are replaced whole), the rest is not.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal)
      : std::runtime_error("interrupted by signal " + std::to_string(signal)), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace multigoal
