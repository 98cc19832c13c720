#pragma once

// The two CSV files that script a run's inputs (acrl-cli batch --presses and --control-script).
// Both are read through parseCsv(): a UTF-8 byte-order mark is skipped, a repeated header is
// refused, and every error names the file, the line and the column, with the field escaped.

#include <string>
#include <string_view>
#include <vector>

#include "core/signals/scripted_feedback.h"

namespace acrl {

/// A press file: a header with columns "step" and "button" (others are ignored), then one press
/// a row: step an integer >= 0, button "reward" or "punish". Throws CsvError.
std::vector<ScriptedPress> parsePressCsv(std::string_view text, const std::string& sourceName);
/// Reads and parses a press file. Throws FileError, CsvError.
std::vector<ScriptedPress> readPressCsv(const std::string& path);

/// A control script: a header with a column "signal" (others are ignored), then the control
/// signal of step 0, 1, ... one finite number a row. Throws CsvError.
std::vector<double> parseControlScriptCsv(std::string_view text, const std::string& sourceName);
/// Reads and parses a control script. Throws FileError, CsvError.
std::vector<double> readControlScriptCsv(const std::string& path);

}  // namespace acrl
