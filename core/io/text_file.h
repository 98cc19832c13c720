#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace acrl {

/// A file that could not be read or written; what() names the file and the reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a whole file, byte for byte (a byte-order mark is the parsers' to drop). Throws
/// FileError.
std::string readTextFile(const std::filesystem::path& path);

// ---- what every reader of the application's text formats shares -------------------------

/// The UTF-8 byte-order mark that some editors (Notepad, Excel's "CSV UTF-8") put first.
inline constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";
/// `text` without a leading UTF-8 byte-order mark: every parser starts with this, so a file
/// saved by such an editor reads as it shows (and line 1's columns count from what is seen).
std::string_view withoutByteOrderMark(std::string_view text);

/// The longest piece of a file a message echoes, in bytes.
inline constexpr std::size_t kMaxEchoedBytes = 40;
/// `text` as a message may show it, in double quotes: printable ASCII as it is, a quote or a
/// backslash escaped, and every other byte (control characters, binary junk, and the bytes of
/// non-ASCII UTF-8 too) as \xNN, so that no raw byte of a file ever reaches a terminal. Past
/// `maxBytes` it is cut, with "..." and the full length in bytes.
std::string quotedForMessage(std::string_view text, std::size_t maxBytes = kMaxEchoedBytes);

/// A place in a text file, both 1-based; column counts bytes from the line's start (after a
/// byte-order mark on line 1), 0 when the place is a whole line.
struct TextPosition {
  int line = 1;
  int column = 1;
};
/// The line and column of byte `offset` of `text` (LF ends a line; a CR before it is part of it).
TextPosition textPositionOf(std::string_view text, std::size_t offset);
/// "<name> line L, column C: " as the readers' messages start ("<name> line L: " for column 0,
/// "<name>: " for line 0; without the name when it is empty).
std::string textLocation(const std::string& name, int line, int column = 0);

/// Writes `text` to `path` through a temporary file in the same folder that is renamed over
/// the target once complete, so a full disk or a crash never leaves a half-written file.
/// Throws FileError (the target is then untouched).
void writeTextFileAtomic(const std::filesystem::path& path, std::string_view text);

}  // namespace acrl
