#include "core/io/number_format.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace acrl {

char* writeInt(char* out, std::int64_t value) { return std::to_chars(out, out + 20, value).ptr; }

char* writeDouble(char* out, double value) {
  if (std::isnan(value)) {
    std::memcpy(out, "nan", 3);
    return out + 3;
  }
  if (std::isinf(value)) {
    if (value < 0) *out++ = '-';
    std::memcpy(out, "inf", 3);
    return out + 3;
  }
  if (value == 0.0) {  // "-0" keeps the sign of negative zero
    if (std::signbit(value)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  // A whole number below 10^5 is its digits: no exponent form is shorter ("1e+04" ties
  // "10000", and a tie is written without exponent), as std::to_chars would write it.
  if (std::fabs(value) < 1e5) {
    const auto whole = static_cast<std::int64_t>(value);
    if (static_cast<double>(whole) == value) return writeInt(out, whole);
  }
  return std::to_chars(out, out + kMaxDoubleChars, value).ptr;
}

void appendDouble(std::string& out, double value) {
  char buffer[kMaxDoubleChars];
  out.append(buffer, static_cast<std::size_t>(writeDouble(buffer, value) - buffer));
}

std::string formatDouble(double value) {
  std::string out;
  appendDouble(out, value);
  return out;
}

std::optional<double> parseDouble(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '+' && text.size() > 1 && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parseInt(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '+' && text.size() > 1 && text[1] != '-') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace acrl
