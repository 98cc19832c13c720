#include "core/signals/script_files.h"

#include <cmath>

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {

std::vector<ScriptedPress> parsePressCsv(std::string_view text, const std::string& sourceName) {
  const CsvTable table = parseCsv(text, sourceName);
  const std::size_t stepCol = table.column("step", sourceName);
  const std::size_t buttonCol = table.column("button", sourceName);
  std::vector<ScriptedPress> presses;
  presses.reserve(table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto step = parseInt(table.rows[i][stepCol]);
    if (!step || *step < 0) table.failField(i, stepCol, "expected a whole number >= 0");
    const std::string& button = table.rows[i][buttonCol];
    if (button != "reward" && button != "punish")
      table.failField(i, buttonCol, "expected reward or punish");
    presses.push_back({*step, button == "reward"});
  }
  return presses;
}

std::vector<ScriptedPress> readPressCsv(const std::string& path) {
  return parsePressCsv(readTextFile(path), path);
}

std::vector<double> parseControlScriptCsv(std::string_view text, const std::string& sourceName) {
  const CsvTable table = parseCsv(text, sourceName);
  const std::size_t col = table.column("signal", sourceName);
  std::vector<double> values;
  values.reserve(table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto v = parseDouble(table.rows[i][col]);
    if (!v || !std::isfinite(*v)) table.failField(i, col, "expected a finite number");
    values.push_back(*v);
  }
  return values;
}

std::vector<double> readControlScriptCsv(const std::string& path) {
  return parseControlScriptCsv(readTextFile(path), path);
}

}  // namespace acrl
