// formatDouble (shortest round-trip text) and the strict whole-text parsers.
#include "core/io/number_format.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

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

// An independent shortest formatter, for reference: the fewest significant digits whose
// correctly rounded printf %.*e text reads back as `value`, laid out as std::to_chars lays out
// its shortest form: plain decimal or exponent form, whichever is shorter, plain on a tie; a
// whole number in plain form is written exactly, as printf's %.0f writes it.
std::string referenceShortest(double value) {
  if (value == 0.0) return std::signbit(value) ? "-0" : "0";
  char buffer[64];
  int precision = 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*e", precision - 1, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  const std::string text = buffer;  // [-]d.ddde±XX
  const bool negative = text[0] == '-';
  const std::size_t e = text.find('e');
  std::string digits;
  for (std::size_t i = negative ? 1 : 0; i < e; ++i)
    if (text[i] != '.') digits += text[i];
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  const int exponent = std::atoi(text.c_str() + e + 1);
  const int n = static_cast<int>(digits.size());

  std::string scientific = digits.substr(0, 1);
  if (n > 1) scientific += "." + digits.substr(1);
  const int magnitude = exponent < 0 ? -exponent : exponent;
  scientific += std::string(exponent < 0 ? "e-" : "e+") + (magnitude < 10 ? "0" : "") +
                std::to_string(magnitude);
  std::string plain;
  if (exponent >= 0) {
    if (n <= exponent + 1) {  // a whole number: printf's %.0f digits, exact (not zero-padded)
      std::snprintf(buffer, sizeof buffer, "%.0f", std::fabs(value));
      plain = buffer;
    } else {
      plain = digits.substr(0, static_cast<std::size_t>(exponent + 1)) + "." +
              digits.substr(static_cast<std::size_t>(exponent + 1));
    }
  } else {
    plain = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  }
  return (negative ? "-" : "") + (plain.size() <= scientific.size() ? plain : scientific);
}

// writeDouble's text. writeManyDigits must write the same (it only tries another path first)
// and neither may store past kDoubleRoom: the text says so when one of them does otherwise.
std::string written(double value) {
  constexpr char kUntouched = '#';
  char buffer[kDoubleRoom + 16], other[kDoubleRoom + 16];
  std::memset(buffer, kUntouched, sizeof buffer);
  std::memset(other, kUntouched, sizeof other);
  const std::string text(buffer, writeDouble(buffer, value));
  const std::string many(other, writeManyDigits(other, value));
  for (std::size_t i = kDoubleRoom; i < sizeof buffer; ++i)
    if (buffer[i] != kUntouched || other[i] != kUntouched)
      return "stored past kDoubleRoom: " + text;
  return many == text ? text : "writeDouble " + text + " but writeManyDigits " + many;
}

double fromBits(std::uint64_t bits) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

std::uint64_t bitsOf(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

TEST(NumberFormat, ReferenceFormatterAgreesWithHandWrittenTexts) {
  // the reference itself, against texts worked out by hand
  EXPECT_EQ(referenceShortest(0.1), "0.1");
  EXPECT_EQ(referenceShortest(10000.0), "10000");
  EXPECT_EQ(referenceShortest(100000.0), "1e+05");
  EXPECT_EQ(referenceShortest(123456.0), "123456");
  EXPECT_EQ(referenceShortest(0.001), "0.001");      // ties "1e-03"
  EXPECT_EQ(referenceShortest(0.0001), "1e-04");     // shorter than "0.0001"
  EXPECT_EQ(referenceShortest(0.00012), "0.00012");  // ties "1.2e-04"
  EXPECT_EQ(referenceShortest(-940097107912278540288.0), "-940097107912278540288");
  EXPECT_EQ(referenceShortest(1.5e-5), "1.5e-05");
  EXPECT_EQ(referenceShortest(-2.5e300), "-2.5e+300");
  EXPECT_EQ(referenceShortest(0.30000000000000004), "0.30000000000000004");
}

TEST(NumberFormat, WriteDoubleGivesTheReferenceTextOfRandomDoubles) {
  // random bit patterns: every exponent, subnormals and both signs
  std::mt19937_64 random(20170623);
  int compared = 0;
  for (int i = 0; i < 50000; ++i) {
    const double v = fromBits(random());
    if (!std::isfinite(v)) continue;
    ASSERT_EQ(written(v), referenceShortest(v)) << std::hexfloat << v;
    ++compared;
  }
  EXPECT_GT(compared, 49000);
}

TEST(NumberFormat, WriteDoubleGivesTheReferenceTextOfRunLikeValues) {
  // values like a run's: angles, errors and times of a few significant digits
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int i = 0; i < 30000; ++i) {
    const double v = angle(random);
    ASSERT_EQ(written(v), referenceShortest(v)) << v;
    const double t = (i % 10400) * 0.03;
    ASSERT_EQ(written(t), referenceShortest(t)) << t;
    const double rounded = std::round(v * 1000.0) / 100.0;
    ASSERT_EQ(written(rounded), referenceShortest(rounded)) << rounded;
  }
}

TEST(NumberFormat, WriteDoubleIsToCharsTextForWholeNumbersAroundTheShortcut) {
  // the whole-number shortcut stops below 10^5, where the exponent form becomes shorter
  for (int i = -150000; i <= 150000; ++i) {
    const double v = i;
    char expected[kMaxDoubleChars];
    const auto end = std::to_chars(expected, expected + sizeof expected, v).ptr;
    ASSERT_EQ(written(v), std::string(expected, end)) << i;
  }
  EXPECT_EQ(written(99999.0), "99999");
  EXPECT_EQ(written(100000.0), "1e+05");
  EXPECT_EQ(written(-100000.0), "-1e+05");
  EXPECT_EQ(written(99999.5), "99999.5");
  EXPECT_EQ(written(-0.0), "-0");
}

TEST(NumberFormat, WriteDoubleIsToCharsTextAtTheEdges) {
  const double values[] = {std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::epsilon(),
                           9007199254740992.0,
                           9007199254740993.0,
                           1e15,
                           1e16,
                           1e22,
                           1e23,
                           5e-324,
                           2.2250738585072009e-308};
  for (int k = -1074; k <= 1023; ++k) {  // every power of two: a rounding interval's edge
    const double v = std::ldexp(1.0, k);
    char expected[kMaxDoubleChars];
    const auto end = std::to_chars(expected, expected + sizeof expected, v).ptr;
    ASSERT_EQ(written(v), std::string(expected, end)) << k;
  }
  for (const double v : values) {
    char expected[kMaxDoubleChars];
    const auto end = std::to_chars(expected, expected + sizeof expected, v).ptr;
    EXPECT_EQ(written(v), std::string(expected, end)) << v;
    EXPECT_LE(written(v).size(), kMaxDoubleChars);
  }
  EXPECT_EQ(written(-2.2250738585072014e-308), "-2.2250738585072014e-308");  // the longest
}

// writeDouble's own shortest-digits search covers about 1.5e-11 to 9e15; std::to_chars is the
// reference for every value, inside that range, at its ends and outside it.
std::string toChars(double v) {
  char expected[kMaxDoubleChars];
  return std::string(expected, std::to_chars(expected, expected + sizeof expected, v).ptr);
}

TEST(NumberFormat, WriteDoubleIsStdToCharsForMillionsOfRandomDoubles) {
  // random mantissas at every exponent from 2^-70 to 2^70, both signs: 3 million
  std::mt19937_64 random(2026);
  for (int i = 0; i < 3000000; ++i) {
    const std::uint64_t bits = random();
    const std::uint64_t exponent = 1023 - 70 + (bits >> 56) % 141;
    const double v = fromBits((bits & 0x800FFFFFFFFFFFFFull) | (exponent << 52));
    ASSERT_EQ(written(v), toChars(v)) << std::hexfloat << v;
  }
}

TEST(NumberFormat, WriteDoubleIsStdToCharsForShortDecimalsAndTheirNeighbours) {
  // n / 10^j and n·10^j: the values with few digits, and the doubles either side of them,
  // whose intervals end close to a short decimal; 3 million in all
  std::mt19937_64 random(17);
  for (int i = 0; i < 1000000; ++i) {
    const double n = static_cast<double>(random() % 10000000 + 1);
    const int j = static_cast<int>(random() % 23);
    const double v = i % 2 ? n / std::pow(10.0, j) : n * std::pow(10.0, j % 12);
    for (const double w : {v, std::nextafter(v, 0.0), std::nextafter(v, 1e300)})
      ASSERT_EQ(written(w), toChars(w)) << std::hexfloat << w;
  }
}

TEST(NumberFormat, WriteDoubleIsStdToCharsForDyadicValuesAndPowers) {
  // k·2^j: exact binary fractions, whose decimal expansions end, so that exact ties between
  // two candidates can arise; powers of ten and of two and their neighbours (interval edges)
  for (int k = 1; k <= 4000; ++k)
    for (int j = -64; j <= 64; ++j) {
      const double v = std::ldexp(static_cast<double>(k), j);
      ASSERT_EQ(written(v), toChars(v)) << k << " " << j;
      ASSERT_EQ(written(-v), toChars(-v)) << k << " " << j;
    }
  for (int j = -20; j <= 20; ++j) {
    const double p = std::pow(10.0, j);
    for (double v = p, n = 0; n < 50; v = std::nextafter(v, 0.0), ++n)
      ASSERT_EQ(written(v), toChars(v)) << std::hexfloat << v;
    for (double v = p, n = 0; n < 50; v = std::nextafter(v, 1e300), ++n)
      ASSERT_EQ(written(v), toChars(v)) << std::hexfloat << v;
  }
  for (int j = -70; j <= 70; ++j) {
    const double p = std::ldexp(1.0, j);
    for (const double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300)})
      ASSERT_EQ(written(v), toChars(v)) << std::hexfloat << v;
  }
}

TEST(NumberFormat, WriteDoubleIsStdToCharsForEightAndNineDigits) {
  // digits of 8 or fewer take a shorter path than those of 9 and more: numbers of 7 to 10
  // digits around 10^8, as whole numbers, with three decimals and further down
  for (std::int64_t d = 99990000; d <= 100010000; ++d)
    for (const int j : {0, -3, -5, -9}) {
      const double v = static_cast<double>(d) * std::pow(10.0, j);
      ASSERT_EQ(written(v), toChars(v)) << std::hexfloat << v;
      ASSERT_EQ(written(-v), toChars(-v)) << std::hexfloat << v;
    }
  for (std::int64_t d = 9999990; d <= 10000010; ++d) {
    const double v = static_cast<double>(d) / 1000.0;
    ASSERT_EQ(written(v), toChars(v)) << std::hexfloat << v;
  }
}

TEST(NumberFormat, EveryWrittenDoubleReadsBackBitForBit) {
  std::mt19937_64 random(42);
  std::vector<double> values = {-0.0,
                                0.0,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                1e-310,
                                -4.9e-320};
  for (int i = 0; i < 200000; ++i) values.push_back(fromBits(random()));
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    const std::optional<double> back = parseDouble(written(v));
    ASSERT_TRUE(back) << written(v);
    ASSERT_EQ(bitsOf(*back), bitsOf(v)) << written(v);
  }
}

TEST(NumberFormat, WriteIntWritesDecimalDigits) {
  char buffer[20];
  EXPECT_EQ(std::string(buffer, writeInt(buffer, 0)), "0");
  for (int i = -12; i <= 12; ++i)  // the one-digit shortcut and its neighbours
    EXPECT_EQ(std::string(buffer, writeInt(buffer, i)), std::to_string(i));
  EXPECT_EQ(std::string(buffer, writeInt(buffer, -10400)), "-10400");
  EXPECT_EQ(std::string(buffer, writeInt(buffer, std::numeric_limits<std::int64_t>::min())),
            "-9223372036854775808");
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
