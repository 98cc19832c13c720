#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace acrl {

/// Builds RFC 4180 CSV text: comma-separated, CRLF line ends, and fields holding a comma, a
/// quote or a line break quoted with doubled quotes. pandas' read_csv and R's read.csv read it
/// as it is.
class CsvWriter {
 public:
  CsvWriter& field(std::string_view text);
  CsvWriter& field(double value);
  CsvWriter& field(long long value);
  CsvWriter& field(int value) { return field(static_cast<long long>(value)); }
  CsvWriter& field(long value) { return field(static_cast<long long>(value)); }
  /// Ends the current record.
  CsvWriter& endRow();
  /// Writes a whole header or record.
  CsvWriter& row(const std::vector<std::string>& fields);

  const std::string& text() const { return m_text; }
  std::string take() { return std::move(m_text); }
  void clear() { m_text.clear(); }
  void reserve(std::size_t bytes) { m_text.reserve(bytes); }

 private:
  void separator();
  std::string m_text;
  bool m_rowStarted = false;
};

/// A malformed CSV text; what() names the line.
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parsed CSV: the header and the records, each as text fields.
struct CsvTable {
  std::string source;  ///< the name parseCsv() was given, for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< the line each row starts on (1-based, the header is line 1)

  /// Index of a header column; throws CsvError naming `what` if it is missing.
  std::size_t column(const std::string& name, const std::string& what) const;
  /// "<source> line L, column C: " for field `column` of row `row` (C counts fields, 1-based,
  /// as a spreadsheet's columns do), to start a message about that field.
  std::string location(std::size_t row, std::size_t column) const;
  /// location() + `reason` + the field's text, escaped: the error a reader throws for a field
  /// it cannot use.
  [[noreturn]] void failField(std::size_t row, std::size_t column, const std::string& reason) const;
};

/// Parses RFC 4180 CSV (CRLF or LF line ends, a leading UTF-8 byte-order mark skipped) whose
/// first record is the header. Every record must have the header's field count, and no two
/// header fields may be the same. Throws CsvError naming `sourceName`, the line and, where one
/// byte is to blame, the column.
CsvTable parseCsv(std::string_view text, const std::string& sourceName);

/// Reads and parses a CSV file; errors (FileError, CsvError) name the file.
CsvTable readCsvFile(const std::string& path);

}  // namespace acrl
