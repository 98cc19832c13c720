#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace acrl {

/// A file written under a temporary name beside it (`path` + `suffix`) and renamed over `path`
/// by commit(), after it is flushed to the disk: a reader finds the old file or the whole new
/// one, never half of it, even after a crash or a power cut. Written in as many pieces as the
/// caller likes, so a large file is never held in memory whole.
///
/// Destroyed without commit(), the temporary file is removed, or kept when `keepUnfinished`
/// (a recording: what was written so far must not be lost). Throws FileError (text_file.h),
/// naming the file and the reason. Not thread-safe.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path, std::string suffix = ".partial",
                            bool keepUnfinished = false);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view text);
  /// Hands what was written to the operating system (a crash of this process then loses none).
  void flush();
  /// Flushes to the disk, closes, and renames the file into place. Only once.
  void commit();

  /// For a file that another library writes by name (a figure: Qt opens the file itself):
  /// `temp` was written in its place, and is checked to end with `trailer` within its last
  /// kilobyte (a file cut short by a full disk does not), synced and renamed over `path`.
  /// Otherwise `temp` is removed and FileError names `path`, which is left as it was.
  static void commitWrittenFile(const std::filesystem::path& temp,
                                const std::filesystem::path& path, std::string_view trailer);

  const std::filesystem::path& path() const { return m_path; }
  const std::filesystem::path& tempPath() const { return m_temp; }
  bool committed() const { return m_fd < 0; }

 private:
  [[noreturn]] void fail(const std::string& what, int error) const;
  bool drain();  // writes the buffer out; false with errno set on a failure
  // the file a write error names: the one the data ends up in, or stays in if unfinished
  const std::filesystem::path& named() const { return m_keepUnfinished ? m_temp : m_path; }

  std::filesystem::path m_path;
  std::filesystem::path m_temp;
  bool m_keepUnfinished;
  // a plain descriptor and our own buffer, not stdio: every byte goes through write(2), where
  // the tests' full-disk layer (and any other interposer) sees it
  int m_fd = -1;
  std::string m_buffer;
};

}  // namespace acrl
