#pragma once
/// \file
/// \brief Strict parsing of numbers from text (command lines, CSV, data files), and the one way
/// numbers are written back.

#include <optional>
#include <string>

namespace multigoal {

/// \brief Parses the whole of `text` as a decimal floating-point number. Returns nothing when
/// the text is empty, has trailing characters, is out of range or is a hexadecimal float
/// ("0x1p-3", which strtod reads). NaN and infinity parse (as strtod does); callers that need
/// finite values check with std::isfinite.
std::optional<double> parseDouble(const std::string& text);

/// \brief Parses an angle in radians written as a number or as a multiple of pi:
/// "1.5", "pi", "-pi", "2*pi", "-2pi", "pi/2", "-3*pi/4". Returns nothing otherwise.
std::optional<double> parseAngle(const std::string& text);

/// \brief Parses the whole of `text` as a base-10 integer.
std::optional<long long> parseInteger(const std::string& text);

/// \brief The shortest text that parseDouble reads back to the same double (std::to_chars);
/// -0 is written "0", infinities "inf" and "-inf", NaN "nan".
std::string formatDouble(double value);

/// \brief `value` with `digits` digits after the point, for people to read ("3.985").
std::string formatFixed(double value, int digits);

}  // namespace multigoal
