#include "core/io/text_buffer.h"

#include <algorithm>
#include <cstring>

namespace acrl {

void TextBuffer::append(std::string_view text) {
  char* const at = room(text.size());
  if (!text.empty()) std::memcpy(at, text.data(), text.size());
  m_size += text.size();
}

void TextBuffer::grow(std::size_t bytes) {
  const std::size_t capacity = std::max(m_size + bytes, 2 * m_capacity);
  std::unique_ptr<char[]> data(new char[capacity]);  // default-initialised: not zeroed
  if (m_size != 0) std::memcpy(data.get(), m_data.get(), m_size);
  m_data = std::move(data);
  m_capacity = capacity;
}

}  // namespace acrl
