#include "core/io/csv.h"

#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {

void CsvWriter::separator() {
  if (m_rowStarted) m_text += ',';
  m_rowStarted = true;
}

CsvWriter& CsvWriter::field(std::string_view text) {
  const bool first = !m_rowStarted;
  separator();
  if (text.empty() && first) {  // quoted, so a one-column record is not read as a blank line
    m_text += "\"\"";
    return *this;
  }
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    m_text += text;
    return *this;
  }
  m_text += '"';
  for (const char c : text) {
    if (c == '"') m_text += '"';
    m_text += c;
  }
  m_text += '"';
  return *this;
}

CsvWriter& CsvWriter::field(double value) {
  separator();
  appendDouble(m_text, value);
  return *this;
}

CsvWriter& CsvWriter::field(long long value) {
  separator();
  char buffer[20];
  m_text.append(buffer, static_cast<std::size_t>(writeInt(buffer, value) - buffer));
  return *this;
}

CsvWriter& CsvWriter::endRow() {
  m_text += "\r\n";
  m_rowStarted = false;
  return *this;
}

CsvWriter& CsvWriter::row(const std::vector<std::string>& fields) {
  for (const std::string& f : fields) field(std::string_view(f));
  return endRow();
}

std::size_t CsvTable::column(const std::string& name, const std::string& what) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw CsvError(what + ": no column " + quotedForMessage(name));
}

std::string CsvTable::location(std::size_t row, std::size_t column) const {
  const int line = row < lines.size() ? lines[row] : 0;
  return textLocation(source, line, static_cast<int>(column) + 1);
}

void CsvTable::failField(std::size_t row, std::size_t column, const std::string& reason) const {
  const std::string text = row < rows.size() && column < rows[row].size() ? rows[row][column] : "";
  const std::string name = column < header.size() ? header[column] : "";
  throw CsvError(location(row, column) + name + " " + quotedForMessage(text) + ": " + reason);
}

CsvTable parseCsv(std::string_view input, const std::string& sourceName) {
  const std::string_view text = withoutByteOrderMark(input);
  CsvTable table;
  table.source = sourceName;
  std::vector<std::string> record;
  std::string field;
  bool inQuotes = false;
  bool haveHeader = false;
  bool fieldStarted = false;  // anything seen on this record yet
  int line = 1;
  int recordLine = 1;
  std::size_t lineStart = 0;  // offset of the current line, for columns

  const auto endRecord = [&]() {
    record.push_back(std::move(field));
    field.clear();
    if (!haveHeader) {
      for (std::size_t i = 0; i < record.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (record[i] == record[j])
            throw CsvError(textLocation(sourceName, recordLine, static_cast<int>(i) + 1) +
                           "column " + quotedForMessage(record[i]) +
                           " appears twice in the header (first as column " +
                           std::to_string(j + 1) + ")");
      table.header = std::move(record);
      haveHeader = true;
    } else {
      if (record.size() != table.header.size())
        throw CsvError(textLocation(sourceName, recordLine) + std::to_string(record.size()) +
                       " fields, the header has " + std::to_string(table.header.size()));
      table.rows.push_back(std::move(record));
      table.lines.push_back(recordLine);
    }
    record.clear();
    fieldStarted = false;
  };

  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inQuotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          inQuotes = false;
        }
      } else {
        if (c == '\n') {
          ++line;
          lineStart = i + 1;
        }
        field += c;
      }
      continue;
    }
    switch (c) {
      case '"':
        if (!field.empty())
          throw CsvError(textLocation(sourceName, line, static_cast<int>(i - lineStart) + 1) +
                         "a quote inside an unquoted field");
        inQuotes = true;
        fieldStarted = true;
        break;
      case ',':
        record.push_back(std::move(field));
        field.clear();
        fieldStarted = true;
        break;
      case '\r':
        if (i + 1 < text.size() && text[i + 1] == '\n') break;  // CRLF: the LF ends it
        field += c;
        break;
      case '\n':
        if (fieldStarted || !field.empty() || !record.empty()) endRecord();
        ++line;
        recordLine = line;
        lineStart = i + 1;
        break;
      default:
        field += c;
        fieldStarted = true;
    }
  }
  if (inQuotes) throw CsvError(textLocation(sourceName, recordLine) + "unterminated quoted field");
  if (fieldStarted || !field.empty() || !record.empty()) endRecord();
  if (!haveHeader) throw CsvError(textLocation(sourceName, 0) + "empty file, no header");
  return table;
}

CsvTable readCsvFile(const std::string& path) { return parseCsv(readTextFile(path), path); }

}  // namespace acrl
