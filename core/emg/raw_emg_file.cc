#include "core/emg/raw_emg_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/emg/emg_text_parser.h"
#include "core/io/number_format.h"
#include "core/io/text_file.h"

namespace acrl {
namespace {

double checkedRate(double sampleRateHz) {
  if (!(sampleRateHz >= kMinRawEmgRateHz && sampleRateHz <= kMaxRawEmgRateHz))
    throw std::invalid_argument("raw-EMG sample rate must be from " +
                                formatDouble(kMinRawEmgRateHz) + " to " +
                                formatDouble(kMaxRawEmgRateHz) + " Hz");
  return sampleRateHz;
}

std::string headerField(const char* key, const std::string& value) {
  if (value.find_first_of("\r\n") != std::string::npos)
    throw std::invalid_argument(std::string("raw-EMG header field ") + key + " holds a line break");
  return std::string("# ") + key + ": " + value + "\n";
}

}  // namespace

RawEmgWriter::RawEmgWriter(const std::string& path, const RawEmgHeader& header)
    : m_path(path),
      m_partPath(path + ".part"),
      m_sampleRateHz(checkedRate(header.sampleRateHz)),
      m_file(path, ".part", /*keepUnfinished=*/true) {
  m_flushEvery = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(m_sampleRateHz)));
  std::string text = std::string(kRawEmgMagic) + "\n";
  text += headerField("emg_mode", header.emgMode);
  text += headerField("firmware", header.firmware);
  text += headerField("battery_percent", std::to_string(header.batteryPercent));
  text += headerField("started_utc", header.startedUtc);
  text += headerField("sample_rate_hz", formatDouble(m_sampleRateHz));
  text += std::string(kRawEmgColumns) + "\n";
  m_file.write(text);
  m_file.flush();
  m_row.reserve(96);
}

void RawEmgWriter::append(std::int64_t sampleIndex, const myo::EmgSample& channels) {
  if (m_file.committed()) throw std::logic_error("RawEmgWriter::append() after finish()");
  if (sampleIndex < 0 || sampleIndex <= m_lastIndex)
    throw std::invalid_argument("raw-EMG sample index " + std::to_string(sampleIndex) +
                                " does not follow " + std::to_string(m_lastIndex));
  const double lostS = static_cast<double>(sampleIndex - m_lastIndex - 1) / m_sampleRateHz;
  if (lostS > kMaxRawEmgGapS)
    throw RawEmgGapError("raw-EMG sample index " + std::to_string(sampleIndex) + " after " +
                             std::to_string(m_lastIndex) + " leaves " + formatDouble(lostS) +
                             " s without samples, more than the " + formatDouble(kMaxRawEmgGapS) +
                             " s a raw-EMG log may hold",
                         lostS);
  m_row.clear();
  m_row += std::to_string(sampleIndex);
  m_row += ',';
  appendDouble(m_row, static_cast<double>(sampleIndex) / m_sampleRateHz);
  char number[8];
  for (const std::int8_t v : channels) {
    const int n = std::snprintf(number, sizeof number, ",%d", static_cast<int>(v));
    m_row.append(number, static_cast<std::size_t>(n));
  }
  m_row += '\n';
  m_file.write(m_row);
  m_lastIndex = sampleIndex;
  ++m_written;
  if (++m_sinceFlush >= m_flushEvery) {
    m_file.flush();
    m_sinceFlush = 0;
  }
}

void RawEmgWriter::finish() {
  if (m_file.committed()) throw std::logic_error("RawEmgWriter::finish() called twice");
  m_file.commit();
}

EmgRecording parseRawEmg(const std::string& text, const std::string& sourceName) {
  EmgTextParser in(text, sourceName);
  if (withoutByteOrderMark(text).find_first_not_of(" \t\r\n") == std::string_view::npos)
    in.failFile("empty file");
  in.next();
  if (in.line().rfind("# acrl raw-emg ", 0) != 0)
    in.fail(std::string("not an acrl raw-EMG log (expected \"") + kRawEmgMagic + "\")");
  if (in.line() != kRawEmgMagic)
    in.fail("unsupported raw-EMG version " + quotedForMessage(in.line()));

  EmgRecording rec;
  rec.source = sourceName;
  rec.format = "raw";
  rec.header.emgMode.clear();
  std::map<std::string, int> seen;  // header key -> its line
  // "# key: value" lines, then the column header
  while (true) {
    if (!in.next()) in.failFile("no column header \"" + std::string(kRawEmgColumns) + "\"");
    const std::string_view line = in.line();
    if (line.empty() || line[0] != '#') break;
    const std::size_t colon = line.find(':');
    if (line.rfind("# ", 0) != 0 || colon == std::string_view::npos)
      in.fail("header lines must read \"# key: value\"");
    const std::string key(line.substr(2, colon - 2));
    if (const auto it = seen.find(key); it != seen.end())
      in.fail("header field " + quotedForMessage(key) + " appears twice (first on line " +
              std::to_string(it->second) + ")");
    seen.emplace(key, in.lineNumber());
    std::string_view valueView = line.substr(colon + 1);
    if (!valueView.empty() && valueView.front() == ' ') valueView.remove_prefix(1);
    const std::string value(valueView);
    if (key == "emg_mode") {
      rec.header.emgMode = value;
    } else if (key == "firmware") {
      rec.header.firmware = value;
    } else if (key == "started_utc") {
      rec.header.startedUtc = value;
    } else if (key == "battery_percent") {
      const auto v = parseInt(value);
      if (!v || *v < -1 || *v > 100) in.fail("battery_percent must be -1..100");
      rec.header.batteryPercent = static_cast<int>(*v);
    } else if (key == "sample_rate_hz") {
      const auto v = parseDouble(value);
      if (!v || !(*v >= kMinRawEmgRateHz && *v <= kMaxRawEmgRateHz))
        in.fail("sample_rate_hz must be a number from " + formatDouble(kMinRawEmgRateHz) + " to " +
                formatDouble(kMaxRawEmgRateHz) + ", not " + quotedForMessage(value));
      rec.header.sampleRateHz = *v;
    }
  }
  if (in.line() != kRawEmgColumns)
    in.fail("expected the column header \"" + std::string(kRawEmgColumns) + "\", found " +
            quotedForMessage(in.line()));

  const double rate = rec.header.sampleRateHz;
  rec.samples.reserve(text.size() / 32);
  rec.sampleIndices.reserve(text.size() / 32);
  while (in.next()) {
    if (in.line().empty()) {
      if (in.atEnd()) break;  // one blank line at the very end is tolerated
      in.fail("empty line");
    }
    in.split(10, "sample_index, time_s and 8 channels");
    const std::int64_t index = in.integer(0, 0, (1LL << 53), "sample_index");
    if (!rec.sampleIndices.empty() && index <= rec.sampleIndices.back())
      in.fail("sample_index " + std::to_string(index) + " does not follow " +
              std::to_string(rec.sampleIndices.back()));
    // a longer loss is no recording to replay: readers would stretch over it (DESIGN: a stale
    // link is given up after seconds, not minutes)
    const std::int64_t previous = rec.sampleIndices.empty() ? -1 : rec.sampleIndices.back();
    const double lostS = static_cast<double>(index - previous - 1) / rate;
    if (lostS > kMaxRawEmgGapS)
      in.fail("sample_index " + std::to_string(index) + " after " +
              (previous < 0 ? std::string("the start") : std::to_string(previous)) + " leaves " +
              formatDouble(lostS) + " s without samples, more than the " +
              formatDouble(kMaxRawEmgGapS) + " s a raw-EMG log may lose; split the log there");
    const double timeS = in.number(1, "time_s");
    const double expected = static_cast<double>(index) / rate;
    if (std::abs(timeS - expected) > 1e-6 * std::max(1.0, expected))
      in.fail("time_s " + formatDouble(timeS) + " disagrees with sample_index " +
              std::to_string(index) + " at " + formatDouble(rate) + " Hz");
    rec.samples.push_back(in.channels(2));
    rec.sampleIndices.push_back(index);
  }
  if (rec.samples.empty()) in.failFile("no samples");
  return rec;
}

EmgRecording readRawEmgFile(const std::string& path) {
  return parseRawEmg(readTextFile(path), path);
}

}  // namespace acrl
