#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/device/myo_protocol.h"

namespace acrl {

/// Walks a text file line by line (LF or CRLF, last line with or without its line end, a
/// leading UTF-8 byte-order mark skipped) and parses the comma-separated integer fields the
/// recording formats share. Every error it throws is an EmgFileError naming the file, the
/// current line and, for a field, its column, with the field's text escaped
/// (quotedForMessage()).
class EmgTextParser {
 public:
  EmgTextParser(std::string_view text, std::string sourceName);

  /// Moves to the next line; false at the end of the text.
  bool next();
  /// True once the current line is the last one.
  bool atEnd() const { return m_pos >= m_text.size(); }
  /// The current line, without its line end.
  std::string_view line() const { return m_line; }
  /// The current line's number, 1-based.
  int lineNumber() const { return m_lineNumber; }

  /// Splits the current line into exactly `count` fields at commas; throws if the count differs.
  /// `what` names the fields for the message ("8 channels and a label").
  void split(int count, const char* what);
  /// Field `i` of the last split() as an integer in [lo, hi]; `name` is used in messages.
  std::int64_t integer(int i, std::int64_t lo, std::int64_t hi, std::string_view name) const;
  /// Field `i` of the last split() as a finite number.
  double number(int i, std::string_view name) const;
  /// Fields first..first+7 of the last split() as int8 EMG channels ch0..ch7.
  myo::EmgSample channels(int first) const;

  /// Throws EmgFileError "<file> line <n>: <reason>".
  [[noreturn]] void fail(const std::string& reason) const;
  /// Throws EmgFileError "<file> line <n>, column <c>: <reason>", c the column where field `i`
  /// of the last split() starts.
  [[noreturn]] void failField(int i, const std::string& reason) const;
  /// Throws EmgFileError "<file>: <reason>" (no line).
  [[noreturn]] void failFile(const std::string& reason) const;

 private:
  static constexpr int kMaxFields = 16;
  std::string_view m_text;
  std::string m_source;
  std::size_t m_pos = 0;
  std::string_view m_line;
  int m_lineNumber = 0;
  std::string_view m_fields[kMaxFields];
  int m_fieldCount = 0;
};

}  // namespace acrl
