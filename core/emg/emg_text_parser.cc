#include "core/emg/emg_text_parser.h"

#include <charconv>
#include <cmath>

#include "core/emg/emg_recording.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {

EmgTextParser::EmgTextParser(std::string_view text, std::string sourceName)
    : m_text(withoutByteOrderMark(text)), m_source(std::move(sourceName)) {}

bool EmgTextParser::next() {
  if (m_pos >= m_text.size()) return false;
  std::size_t end = m_text.find('\n', m_pos);
  if (end == std::string_view::npos) end = m_text.size();
  m_line = m_text.substr(m_pos, end - m_pos);
  if (!m_line.empty() && m_line.back() == '\r') m_line.remove_suffix(1);
  m_pos = end + 1;
  ++m_lineNumber;
  return true;
}

void EmgTextParser::split(int count, const char* what) {
  m_fieldCount = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = m_line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? m_line.size() : comma;
    if (m_fieldCount < kMaxFields) m_fields[m_fieldCount] = m_line.substr(start, end - start);
    ++m_fieldCount;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (m_line.empty()) fail(std::string("empty line; expected ") + what);
  if (m_fieldCount != count)
    fail("expected " + std::to_string(count) + " fields (" + what + "), found " +
         std::to_string(m_fieldCount));
}

std::int64_t EmgTextParser::integer(int i, std::int64_t lo, std::int64_t hi,
                                    std::string_view name) const {
  const std::string_view field = m_fields[i];
  std::int64_t value = 0;
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (first != last && *first == '+') ++first;  // from_chars takes no plus sign
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range)
    failField(i, std::string(name) + " " + quotedForMessage(field) + " is out of range " +
                     std::to_string(lo) + ".." + std::to_string(hi));
  if (ec != std::errc() || ptr != last || field.empty())
    failField(i, std::string(name) + " " + quotedForMessage(field) + " is not an integer");
  if (value < lo || value > hi)
    failField(i, std::string(name) + " " + std::to_string(value) + " is out of range " +
                     std::to_string(lo) + ".." + std::to_string(hi));
  return value;
}

double EmgTextParser::number(int i, std::string_view name) const {
  const auto v = parseDouble(m_fields[i]);
  if (!v || !std::isfinite(*v))
    failField(i,
              std::string(name) + " " + quotedForMessage(m_fields[i]) + " is not a finite number");
  return *v;
}

myo::EmgSample EmgTextParser::channels(int first) const {
  static constexpr const char* kNames[myo::kEmgChannels] = {"ch0", "ch1", "ch2", "ch3",
                                                            "ch4", "ch5", "ch6", "ch7"};
  myo::EmgSample s{};
  for (int c = 0; c < myo::kEmgChannels; ++c)
    s[static_cast<std::size_t>(c)] =
        static_cast<std::int8_t>(integer(first + c, -128, 127, kNames[c]));
  return s;
}

void EmgTextParser::fail(const std::string& reason) const {
  throw EmgFileError(textLocation(m_source, m_lineNumber) + reason);
}

void EmgTextParser::failField(int i, const std::string& reason) const {
  const std::string_view field = m_fields[i];
  throw EmgFileError(
      textLocation(m_source, m_lineNumber, static_cast<int>(field.data() - m_line.data()) + 1) +
      reason);
}

void EmgTextParser::failFile(const std::string& reason) const {
  throw EmgFileError(m_source + ": " + reason);
}

}  // namespace acrl
