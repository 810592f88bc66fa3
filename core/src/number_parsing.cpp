#include "multigoal/core/number_parsing.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace multigoal {

std::string formatDouble(double value) {
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value + 0.0);  // -0 + 0 = +0
  return std::string(buffer, r.ptr);
}

std::string formatFixed(double value, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << value;
  return s.str();
}

std::optional<double> parseDouble(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  // Decimal only: strtod also reads C's hexadecimal floats ("0x1p-3"), which no file or
  // command line of ours writes and a person would not read as a number.
  if (text.find_first_of("xX") != std::string::npos) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  if (errno == ERANGE && std::isinf(value)) return std::nullopt;
  return value;
}

std::optional<long long> parseInteger(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return value;
}

std::optional<double> parseAngle(const std::string& text) {
  if (auto plain = parseDouble(text)) return plain;
  const auto pi_pos = text.find("pi");
  if (pi_pos == std::string::npos) return std::nullopt;
  // [sign][factor[*]]pi[/divisor]
  std::string factor_text = text.substr(0, pi_pos);
  std::string rest = text.substr(pi_pos + 2);
  double factor = 1.0;
  if (!factor_text.empty() && factor_text.back() == '*') factor_text.pop_back();
  if (factor_text == "-") {
    factor = -1.0;
  } else if (factor_text == "+" || factor_text.empty()) {
    factor = 1.0;
  } else {
    const auto f = parseDouble(factor_text);
    if (!f) return std::nullopt;
    factor = *f;
  }
  double divisor = 1.0;
  if (!rest.empty()) {
    if (rest.front() != '/') return std::nullopt;
    const auto d = parseDouble(rest.substr(1));
    if (!d || *d == 0.0) return std::nullopt;
    divisor = *d;
  }
  return factor * M_PI / divisor;
}

}  // namespace multigoal
