#pragma once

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

/// Reads a whole file. Throws FileError.
std::string readTextFile(const std::filesystem::path& path);

/// Writes `text` to `path` through a temporary file in the same folder that is renamed over
/// the target once complete, so a full disk or a crash never leaves a half-written file.
/// Throws FileError (the target is then untouched).
void writeTextFileAtomic(const std::filesystem::path& path, std::string_view text);

}  // namespace acrl
