// formatDouble (shortest round-trip text) and the strict whole-text parsers.
#include "core/io/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace acrl {
namespace {

// Significant digits in a decimal text such as "-1.25e-07" (3).
int significantDigits(const std::string& text) {
  std::string digits;
  for (const char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') digits += c;
  }
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  digits = digits.substr(first);
  const auto last = digits.find_last_not_of('0');
  return static_cast<int>(last + 1);
}

// Whether printf's %.{digits}g text of `value` reads back as `value`.
bool roundTripsWithDigits(double value, int digits) {
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return std::strtod(buffer, nullptr) == value;
}

TEST(NumberFormat, FormatsSimpleDecimalsShortest) {
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(2.5), "2.5");
  EXPECT_EQ(formatDouble(100.0), "100");
  EXPECT_EQ(formatDouble(-7.0), "-7");
  EXPECT_EQ(formatDouble(0.0), "0");
}

TEST(NumberFormat, FormatsTinyValueInExponentForm) { EXPECT_EQ(formatDouble(1e-12), "1e-12"); }

TEST(NumberFormat, KeepsTheSignOfNegativeZero) {
  EXPECT_EQ(formatDouble(-0.0), "-0");
  const auto back = parseDouble(formatDouble(-0.0));
  ASSERT_TRUE(back);
  EXPECT_TRUE(std::signbit(*back));
}

TEST(NumberFormat, FormatsNonFiniteValuesAsWords) {
  EXPECT_EQ(formatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatDouble(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(formatDouble(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberFormat, LargeAndExtremeValuesRoundTrip) {
  const double values[] = {
      1e300,         1.7976931348623157e308, 5e-324, 2.2250738585072014e-308, 9007199254740993.0,
      123456789.125, -6.02214076e23};
  for (const double v : values) {
    const std::string text = formatDouble(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
  }
}

TEST(NumberFormat, OutputIsTheShortestTextThatRoundTrips) {
  // no text with one digit fewer reads back as the same double
  const double values[] = {0.1 + 0.2,         1.0 / 3.0, 2.0 / 3.0,   1e-12, 0.017724485125512206,
                           3.141592653589793, 1e23,      299792458.0, 0.5};
  for (const double v : values) {
    const std::string text = formatDouble(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    const int digits = significantDigits(text);
    if (digits > 1) {
      EXPECT_FALSE(roundTripsWithDigits(v, digits - 1)) << text;
    }
  }
}

TEST(NumberFormat, AppendDoubleAppendsFormatDoubleText) {
  std::string out = "x=";
  appendDouble(out, 0.25);
  out += ',';
  appendDouble(out, 1e-12);
  EXPECT_EQ(out, "x=0.25,1e-12");
}

TEST(ParseDouble, ReadsWholeNumbers) {
  EXPECT_EQ(parseDouble("1.5"), 1.5);
  EXPECT_EQ(parseDouble("-2e-3"), -0.002);
  EXPECT_EQ(parseDouble("42"), 42.0);
  EXPECT_EQ(parseDouble("0.1"), 0.1);
}

TEST(ParseDouble, RejectsTrailingJunk) {
  EXPECT_FALSE(parseDouble("1.5x"));
  EXPECT_FALSE(parseDouble("1.5 "));
  EXPECT_FALSE(parseDouble("1e"));
  EXPECT_FALSE(parseDouble("2,5"));
}

TEST(ParseDouble, RejectsLeadingWhitespace) { EXPECT_FALSE(parseDouble(" 1.5")); }

TEST(ParseDouble, RejectsEmptyText) {
  EXPECT_FALSE(parseDouble(""));
  EXPECT_FALSE(parseDouble("+"));
  EXPECT_FALSE(parseDouble("-"));
}

TEST(ParseDouble, RejectsDoubledMinus) { EXPECT_FALSE(parseDouble("--5")); }

TEST(ParseDouble, RejectsPlusFollowedByMinus) { EXPECT_FALSE(parseDouble("+-5")); }

TEST(ParseInt, ReadsWholeIntegers) {
  EXPECT_EQ(parseInt("42"), 42);
  EXPECT_EQ(parseInt("-7"), -7);
  EXPECT_EQ(parseInt("0"), 0);
  EXPECT_EQ(parseInt("9223372036854775807"), std::numeric_limits<std::int64_t>::max());
}

TEST(ParseInt, RejectsTrailingJunk) {
  EXPECT_FALSE(parseInt("42abc"));
  EXPECT_FALSE(parseInt("4.2"));
  EXPECT_FALSE(parseInt("1e3"));
  EXPECT_FALSE(parseInt("7 "));
}

TEST(ParseInt, RejectsEmptyText) {
  EXPECT_FALSE(parseInt(""));
  EXPECT_FALSE(parseInt("+"));
}

TEST(ParseInt, RejectsOutOfRangeValues) { EXPECT_FALSE(parseInt("9223372036854775808")); }

TEST(ParseInt, RejectsDoubledMinus) { EXPECT_FALSE(parseInt("--5")); }

TEST(ParseInt, RejectsPlusFollowedByMinus) { EXPECT_FALSE(parseInt("+-5")); }

}  // namespace
}  // namespace acrl
