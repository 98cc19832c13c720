#pragma once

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

/// Parses the whole of `text` as a number; nullopt if anything is left over or it is empty.
std::optional<double> parseDouble(std::string_view text);
std::optional<std::int64_t> parseInt(std::string_view text);

}  // namespace acrl
