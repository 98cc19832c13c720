#include "core/io/atomic_file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/io/text_file.h"

namespace acrl {

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path, std::string suffix,
                                   bool keepUnfinished)
    : m_path(std::move(path)), m_temp(m_path.string() + suffix), m_keepUnfinished(keepUnfinished) {
  m_file = std::fopen(m_temp.c_str(), "wb");
  if (!m_file) fail("cannot create " + m_temp.string(), errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!m_file) return;
  std::fclose(m_file);  // flushes what was written
  if (!m_keepUnfinished) std::remove(m_temp.c_str());
}

void AtomicFileWriter::fail(const std::string& what, int error) const {
  throw FileError(what + ": " + std::strerror(error));
}

void AtomicFileWriter::write(std::string_view text) {
  if (!m_file) throw std::logic_error("AtomicFileWriter::write() after commit()");
  if (std::fwrite(text.data(), 1, text.size(), m_file) != text.size())
    fail("cannot write " + m_temp.string(), errno);
}

void AtomicFileWriter::flush() {
  if (m_file && std::fflush(m_file) != 0) fail("cannot write " + m_temp.string(), errno);
}

void AtomicFileWriter::commit() {
  if (!m_file) throw std::logic_error("AtomicFileWriter::commit() called twice");
  // on the disk before the rename, so that even a power cut leaves the old file or the new one
  const bool written = std::fflush(m_file) == 0 && ::fsync(::fileno(m_file)) == 0;
  const int writeError = errno;
  const bool closed = std::fclose(m_file) == 0;
  const int closeError = errno;
  m_file = nullptr;
  if (!written || !closed) {
    if (!m_keepUnfinished) std::remove(m_temp.c_str());
    fail("cannot write " + m_path.string(), written ? closeError : writeError);
  }
  std::error_code ec;
  std::filesystem::rename(m_temp, m_path, ec);
  if (ec) {
    if (!m_keepUnfinished) std::remove(m_temp.c_str());
    throw FileError("cannot write " + m_path.string() + ": " + ec.message());
  }
}

void AtomicFileWriter::commitWrittenFile(const std::filesystem::path& temp,
                                         const std::filesystem::path& path,
                                         std::string_view trailer) {
  const auto reject = [&](const std::string& why) {
    std::remove(temp.c_str());
    throw FileError("cannot write " + path.string() + ": " + why);
  };
  const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) reject(std::strerror(errno));
  const off_t size = ::lseek(fd, 0, SEEK_END);
  const off_t from = size > 1024 ? size - 1024 : 0;
  std::string tail(static_cast<std::size_t>(size > 0 ? size - from : 0), '\0');
  const bool read = size >= 0 && ::pread(fd, tail.data(), tail.size(), from) ==
                                     static_cast<ssize_t>(tail.size());
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!read || tail.find(trailer) == std::string::npos)
    reject("the file came out incomplete (is the disk full?)");
  if (!synced) reject(std::strerror(error));
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) reject(ec.message());
}

}  // namespace acrl
