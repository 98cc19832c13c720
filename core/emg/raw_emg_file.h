#pragma once

// The application's own raw-EMG log: what `acrl-cli myo record` writes and what the EMG tools
// replay. A UTF-8 text file, LF line ends:
//
//   # acrl raw-emg 1
//   # emg_mode: raw
//   # firmware: 1.5.1970
//   # battery_percent: 87
//   # started_utc: 2024-05-01T09:30:00Z
//   # sample_rate_hz: 200
//   sample_index,time_s,ch0,ch1,ch2,ch3,ch4,ch5,ch6,ch7
//   0,0,-3,1,0,2,-1,0,4,-2
//   1,0.005,...
//
// The first line names the format and its version. Each `# key: value` line is one header
// field; readers skip keys they do not know. Then the CSV header, then one row per sample:
// sample_index is the position on the 200 Hz timeline (strictly increasing; a jump marks lost
// samples), time_s = sample_index / sample_rate_hz, and the eight int8 channels. The file
// holds no participant identity.

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/device/myo_protocol.h"
#include "core/emg/emg_recording.h"
#include "core/io/atomic_file_writer.h"

namespace acrl {

/// The longest stretch without samples that a raw-EMG log may hold, at its start or between two
/// rows: a reader's memory then grows with the file's size, never with a number in it.
inline constexpr double kMaxRawEmgGapS = 60.0;
/// The sample rates a raw-EMG log may state (the Myo's is 200 Hz). Bounded for the same reason:
/// a rate of 1e12 would let a 60 s gap span 6e13 positions.
inline constexpr double kMinRawEmgRateHz = 1.0;
inline constexpr double kMaxRawEmgRateHz = 10000.0;

/// A sample that RawEmgWriter::append() refuses because it would follow the last one after
/// more than kMaxRawEmgGapS without samples: such a log would not read back (parseRawEmg()
/// refuses it), so the writer never writes one. The file stays as it was, valid; the recorder
/// ends the recording there (acrl-cli myo record: as a lost link, exit 6).
class RawEmgGapError : public std::invalid_argument {
 public:
  RawEmgGapError(const std::string& what, double gapS)
      : std::invalid_argument(what), m_gapS(gapS) {}
  double gapS() const { return m_gapS; }

 private:
  double m_gapS;
};

/// Writes a raw-EMG log. The samples go to `path + ".part"`, which is flushed to the operating
/// system at least once per second of samples and renamed to `path` by finish(): a crash
/// loses at most about a second, and a file named `path` is always complete.
///
/// Not thread-safe: append from one thread (the recorder's).
class RawEmgWriter {
 public:
  /// Creates `path + ".part"` (replacing any such file) and writes the header. Throws
  /// acrl::FileError naming the file and the reason, or std::invalid_argument for a header
  /// field holding a line break, or a sample rate outside [kMinRawEmgRateHz, kMaxRawEmgRateHz].
  RawEmgWriter(const std::string& path, const RawEmgHeader& header);
  /// Closes the .part file without renaming it: what was appended stays on disk.
  ~RawEmgWriter() = default;
  RawEmgWriter(const RawEmgWriter&) = delete;
  RawEmgWriter& operator=(const RawEmgWriter&) = delete;

  /// Appends the sample at timeline position `sampleIndex` (>= 0; time_s = sampleIndex /
  /// sampleRateHz). Throws std::invalid_argument unless indices strictly increase (gaps are
  /// allowed), RawEmgGapError (nothing written) for a gap of more than kMaxRawEmgGapS since the
  /// last sample or the start, std::logic_error after finish(), FileError if the write fails.
  void append(std::int64_t sampleIndex, const myo::EmgSample& channels);
  /// Flushes, syncs and closes the file and renames it to the final path. Throws FileError
  /// (the .part file is then left in place) or std::logic_error if called twice.
  void finish();

  /// The file written until finish(): path + ".part".
  const std::string& partPath() const { return m_partPath; }
  const std::string& path() const { return m_path; }
  std::int64_t samplesWritten() const { return m_written; }

 private:
  std::string m_path;
  std::string m_partPath;
  double m_sampleRateHz;
  std::int64_t m_flushEvery;  // samples per flush: one second's worth
  AtomicFileWriter m_file;    // the .part file, kept if never finished
  std::int64_t m_lastIndex = -1;
  std::int64_t m_written = 0;
  std::int64_t m_sinceFlush = 0;
  std::string m_row;  // reused, so appending a sample does not allocate
};

/// The first line of every raw-EMG log.
inline constexpr const char* kRawEmgMagic = "# acrl raw-emg 1";
/// The CSV header that follows the `#` lines.
inline constexpr const char* kRawEmgColumns = "sample_index,time_s,ch0,ch1,ch2,ch3,ch4,ch5,ch6,ch7";

/// Parses a raw-EMG log held in `text`; `sourceName` names it in errors. Throws EmgFileError
/// naming the line (and the column, for a field) for a missing or wrong first line or column
/// header, a header field given twice, a sample_rate_hz outside [kMinRawEmgRateHz,
/// kMaxRawEmgRateHz], a row without ten fields, a channel outside -128..127, an index that does
/// not increase, a gap of more than kMaxRawEmgGapS, a time_s that disagrees with the index, and
/// for a file with no samples. A leading UTF-8 byte-order mark is skipped. The result has no
/// labels.
EmgRecording parseRawEmg(const std::string& text, const std::string& sourceName);
/// Reads and parses a raw-EMG log. Throws acrl::FileError if it cannot be read, EmgFileError.
EmgRecording readRawEmgFile(const std::string& path);

}  // namespace acrl
