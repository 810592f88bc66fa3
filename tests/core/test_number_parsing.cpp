#include "multigoal/core/number_parsing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace multigoal {
namespace {

TEST(ParseDouble, AcceptsWholeNumbersOnly) {
  EXPECT_DOUBLE_EQ(*parseDouble("1.5"), 1.5);
  EXPECT_DOUBLE_EQ(*parseDouble("-2e-3"), -2e-3);
  EXPECT_FALSE(parseDouble(""));
  EXPECT_FALSE(parseDouble("1.5x"));
  EXPECT_FALSE(parseDouble(" 1"));
  EXPECT_FALSE(parseDouble("abc"));
  EXPECT_FALSE(parseDouble("1e999"));
  EXPECT_TRUE(std::isnan(*parseDouble("nan")));
  EXPECT_TRUE(std::isinf(*parseDouble("inf")));
  // Issue 32: C's hexadecimal floats, which strtod reads, are no decimal number.
  EXPECT_FALSE(parseDouble("0x1p-3"));
  EXPECT_FALSE(parseDouble("-0X1.8p1"));
  EXPECT_FALSE(parseAngle("0x1p1*pi"));
}

TEST(ParseAngle, MultiplesOfPi) {
  struct Case {
    const char* text;
    double value;
  };
  const Case cases[] = {{"pi", M_PI},        {"-pi", -M_PI},     {"2*pi", 2 * M_PI},
                        {"-2pi", -2 * M_PI}, {"pi/2", M_PI / 2}, {"-3*pi/4", -0.75 * M_PI},
                        {"0.25", 0.25},      {"+pi", M_PI},      {"2*pi/3", 2 * M_PI / 3}};
  for (const auto& c : cases) {
    const auto v = parseAngle(c.text);
    ASSERT_TRUE(v) << c.text;
    EXPECT_NEAR(*v, c.value, 1e-15) << c.text;
  }
  for (const char* bad : {"p", "pi/", "pi/0", "2**pi", "xpi", "pi2"}) {
    EXPECT_FALSE(parseAngle(bad)) << bad;
  }
}

TEST(FormatDouble, ShortestTextThatReadsBackAndNoNegativeZero) {
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(-0.0), "0");  // one copy of this rule wrote "-0" (issue 13)
  EXPECT_EQ(formatDouble(1e300), "1e+300");
  EXPECT_EQ(formatDouble(-2.5), "-2.5");
  EXPECT_EQ(formatDouble(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatDouble(std::nan("")), "nan");
  std::mt19937_64 rng(5);
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const auto back = parseDouble(formatDouble(v));
    ASSERT_TRUE(back.has_value()) << formatDouble(v);
    EXPECT_EQ(*back, v + 0.0) << formatDouble(v);
  }
}

TEST(ParseInteger, Strict) {
  EXPECT_EQ(*parseInteger("42"), 42);
  EXPECT_EQ(*parseInteger("-7"), -7);
  EXPECT_FALSE(parseInteger("4.2"));
  EXPECT_FALSE(parseInteger("99999999999999999999"));
  EXPECT_FALSE(parseInteger(""));
}

}  // namespace
}  // namespace multigoal
