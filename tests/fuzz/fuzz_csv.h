#pragma once

// The CSV reader's contract, shared by the press and the control-script targets: a table that
// was read has one field per header column in every row, rows in line order, and it survives
// being written back (CsvWriter) and read again unchanged.
#include <cmath>

#include "core/io/csv.h"
#include "core/io/number_format.h"
#include "tests/fuzz/fuzz_support.h"

namespace acrl::fuzz {

inline void checkTable(const CsvTable& table) {
  require(table.lines.size() == table.rows.size());
  int previous = 1;  // the header's line
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    require(table.rows[i].size() == table.header.size());
    require(table.lines[i] > previous);
    previous = table.lines[i];
  }
  CsvWriter out;
  out.row(table.header);
  for (const auto& row : table.rows) out.row(row);
  const CsvTable again = parseCsv(out.text(), "rewritten");
  require(again.header == table.header && again.rows == table.rows);
}

/// A number the readers accepted reads back from its own text (what the run's record stores).
inline void checkNumber(double value) {
  const auto again = parseDouble(formatDouble(value));
  require(again && (*again == value || (std::isnan(*again) && std::isnan(value))));
}

/// Parses `data` as CSV and checks the table; false when the reader refuses it.
inline bool readTable(const std::uint8_t* data, std::size_t size, CsvTable& table) {
  if (!accepts([&] { table = parseCsv(text(data, size), "fuzz.csv"); })) return false;
  checkTable(table);
  return true;
}

}  // namespace acrl::fuzz
