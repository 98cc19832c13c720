#include "core/io/atomic_file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/io/text_file.h"

namespace acrl {

namespace {
constexpr std::size_t kBufferBytes = 1 << 16;
}  // namespace

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path, std::string suffix,
                                   bool keepUnfinished)
    : m_path(std::move(path)), m_temp(m_path.string() + suffix), m_keepUnfinished(keepUnfinished) {
  m_fd = ::open(m_temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (m_fd < 0) fail("cannot create " + m_temp.string(), errno);
  m_buffer.reserve(kBufferBytes);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (m_fd < 0) return;
  if (m_keepUnfinished) drain();  // what was written so far
  ::close(m_fd);
  if (!m_keepUnfinished) std::remove(m_temp.c_str());
}

void AtomicFileWriter::fail(const std::string& what, int error) const {
  throw FileError(what + ": " + std::strerror(error));
}

namespace {

// write(2) until all of it is written; false with errno set on a failure
bool writeAll(int fd, const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

bool AtomicFileWriter::drain() {
  const bool ok = writeAll(m_fd, m_buffer.data(), m_buffer.size());
  m_buffer.clear();  // a failed file is not retried: the error is the caller's
  return ok;
}

void AtomicFileWriter::write(std::string_view text) {
  if (m_fd < 0) throw std::logic_error("AtomicFileWriter::write() after commit()");
  if (m_buffer.size() + text.size() > kBufferBytes && !drain())
    fail("cannot write " + named().string(), errno);
  if (text.size() >= kBufferBytes) {  // large pieces go straight out
    if (!writeAll(m_fd, text.data(), text.size())) fail("cannot write " + named().string(), errno);
    return;
  }
  m_buffer.append(text);
}

void AtomicFileWriter::flush() {
  if (m_fd >= 0 && !drain()) fail("cannot write " + named().string(), errno);
}

void AtomicFileWriter::commit() {
  if (m_fd < 0) throw std::logic_error("AtomicFileWriter::commit() called twice");
  // on the disk before the rename, so that even a power cut leaves the old file or the new one
  const bool written = drain() && ::fsync(m_fd) == 0;
  const int writeError = errno;
  const bool closed = ::close(m_fd) == 0;
  const int closeError = errno;
  m_fd = -1;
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
  const bool read =
      size >= 0 && ::pread(fd, tail.data(), tail.size(), from) == static_cast<ssize_t>(tail.size());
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
