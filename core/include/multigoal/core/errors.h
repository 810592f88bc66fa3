#pragma once
/// \file
/// \brief The exception types of multigoal. Outcomes of planning are values; exceptions are only
/// for misuse and malformed input, and their messages name where the problem is.

#include <cstddef>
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

/// \brief Text from a file or the command line as a message quotes it: control characters (a
/// newline, an escape) as '?', at most `max` bytes, so that an error or a warning stays one line.
inline std::string messageText(const std::string& text, std::size_t max = 200) {
  std::string out = text.substr(0, max);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return out;
}

}  // namespace multigoal
