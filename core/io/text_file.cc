#include "core/io/text_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace acrl {

std::string readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FileError("cannot read " + path.string() + ": it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot open " + path.string() + ": " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError("cannot read " + path.string());
  return buffer.str();
}

void writeTextFileAtomic(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path temp = path;
  temp += ".partial";
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw FileError("cannot create " + temp.string() + ": " + std::strerror(errno));
  // flushed to the disk before the rename, so even a power cut leaves the old file or the new
  bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  written = written && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int writeErrno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(temp.c_str());
    throw FileError("cannot write " + path.string() + ": " +
                    std::strerror(written ? errno : writeErrno));
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw FileError("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace acrl
