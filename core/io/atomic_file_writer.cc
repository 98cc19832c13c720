#include "core/io/atomic_file_writer.h"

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

}  // namespace acrl
