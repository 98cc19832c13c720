#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace acrl {

/// Shortest decimal text that reads back to exactly the same double ("0.1", "1e-12").
/// Non-finite values are written as "nan", "inf" and "-inf".
std::string formatDouble(double value);
/// Appends formatDouble(value) to `out` without a temporary string.
void appendDouble(std::string& out, double value);

/// The most characters writeDouble() writes ("-2.2250738585072014e-308").
constexpr std::size_t kMaxDoubleChars = 24;
/// The room writeDouble() needs at `out`: it may store a few bytes past the end of the text,
/// 8 at a time.
constexpr std::size_t kDoubleRoom = 32;
/// Writes formatDouble(value) at `out`, which has room for kDoubleRoom, and returns the end.
/// The same text, for a writer that fills its own buffer (a per-step CSV: millions of
/// numbers): zero and small whole numbers skip the general shortest-digits search, and so do
/// numbers of three decimals or fewer; most other values (magnitudes from about 1.5e-11 to
/// 9e15) are found with a search of its own, exact in 128 bits, which gives std::to_chars's
/// text (the tests compare millions).
char* writeDouble(char* out, double value);
/// The same text as writeDouble(), for a value that most likely needs 15 to 17 digits (an
/// action, a TD error): it goes to the general search first, without trying the shortcuts.
char* writeManyDigits(char* out, double value);
/// Writes the decimal text of `value` at `out` (room for 20 characters) and returns the end.
char* writeInt(char* out, std::int64_t value);

/// Parses the whole of `text` as a number; nullopt if anything is left over or it is empty.
std::optional<double> parseDouble(std::string_view text);
std::optional<std::int64_t> parseInt(std::string_view text);

}  // namespace acrl
