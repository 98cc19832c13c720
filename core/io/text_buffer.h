#pragma once

#include <cstddef>
#include <memory>
#include <string_view>
#include <utility>

namespace acrl {

/// Text that a writer fills in place, a few hundred bytes at a time: a per-step CSV is millions
/// of numbers written straight into it. Unlike std::string::resize, asking for room does not
/// zero it first, and clear() keeps the memory, so that a buffer kept for many files touches
/// its pages once.
class TextBuffer {
 public:
  TextBuffer() = default;
  /// A moved-from buffer is empty, with no memory.
  TextBuffer(TextBuffer&& other) noexcept { *this = std::move(other); }
  TextBuffer& operator=(TextBuffer&& other) noexcept {
    m_data = std::move(other.m_data);
    m_size = std::exchange(other.m_size, 0);
    m_capacity = std::exchange(other.m_capacity, 0);
    return *this;
  }

  /// At least `bytes` writable bytes at end() (growing the buffer, which moves it, if needed).
  char* room(std::size_t bytes) {
    if (m_capacity - m_size < bytes) grow(bytes);
    return m_data.get() + m_size;
  }
  /// The text now ends at `end`, within the room last asked for.
  void setEnd(const char* end) { m_size = static_cast<std::size_t>(end - m_data.get()); }
  /// Makes room for at least `bytes` in all, so that filling that much moves nothing.
  void reserve(std::size_t bytes) {
    if (bytes > m_capacity) grow(bytes - m_size);
  }
  void append(std::string_view text);
  void clear() { m_size = 0; }

  std::string_view view() const { return {m_data.get(), m_size}; }
  std::size_t size() const { return m_size; }
  std::size_t capacity() const { return m_capacity; }

 private:
  void grow(std::size_t bytes);  // room for `bytes` more, at least doubling

  std::unique_ptr<char[]> m_data;
  std::size_t m_size = 0;
  std::size_t m_capacity = 0;
};

}  // namespace acrl
