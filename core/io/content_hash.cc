#include "core/io/content_hash.h"

#include <algorithm>
#include <cstring>

namespace acrl {
namespace {

constexpr std::uint64_t kLaneFactor = 0xBF58476D1CE4E5B9ull;

inline std::uint64_t word(const unsigned char* bytes) {
  std::uint64_t w;
  std::memcpy(&w, bytes, sizeof w);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  w = __builtin_bswap64(w);
#endif
  return w;
}

inline std::uint64_t take(std::uint64_t lane, std::uint64_t w) {
  const std::uint64_t x = lane ^ w;
  return ((x << 29) | (x >> 35)) * kLaneFactor;
}

// MurmurHash3's 64-bit finaliser: every bit of the input reaches every bit of the output
inline std::uint64_t finalise(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xFF51AFD7ED558CCDull;
  x ^= x >> 33;
  x *= 0xC4CEB9FE1A85EC53ull;
  x ^= x >> 33;
  return x;
}

}  // namespace

void ContentHash::update(const char* data, std::size_t size) {
  const auto* p = reinterpret_cast<const unsigned char*>(data);
  m_size += size;
  if (m_pendingSize > 0) {  // complete the block an earlier call began
    const std::size_t n = std::min(size, kBlock - m_pendingSize);
    std::memcpy(m_pending + m_pendingSize, p, n);
    m_pendingSize += n;
    p += n;
    size -= n;
    if (m_pendingSize < kBlock) return;
    for (int j = 0; j < 4; ++j) m_lanes[j] = take(m_lanes[j], word(m_pending + 8 * j));
    m_pendingSize = 0;
  }
  std::uint64_t a = m_lanes[0], b = m_lanes[1], c = m_lanes[2], d = m_lanes[3];
  for (; size >= kBlock; p += kBlock, size -= kBlock) {
    a = take(a, word(p));
    b = take(b, word(p + 8));
    c = take(c, word(p + 16));
    d = take(d, word(p + 24));
  }
  m_lanes[0] = a;
  m_lanes[1] = b;
  m_lanes[2] = c;
  m_lanes[3] = d;
  std::memcpy(m_pending, p, size);
  m_pendingSize = size;
}

std::uint64_t ContentHash::digest() const {
  std::uint64_t lanes[4] = {m_lanes[0], m_lanes[1], m_lanes[2], m_lanes[3]};
  // the words of the last, incomplete block go to the lanes in turn, the last one zero-padded
  unsigned char tail[kBlock] = {};
  std::memcpy(tail, m_pending, m_pendingSize);
  for (std::size_t j = 0; 8 * j < m_pendingSize; ++j) lanes[j] = take(lanes[j], word(tail + 8 * j));
  std::uint64_t h = finalise(m_size);
  for (const std::uint64_t lane : lanes) h = finalise(h ^ lane);
  return h;
}

std::uint64_t ContentHash::of(std::string_view text) {
  ContentHash hash;
  hash.update(text);
  return hash.digest();
}

std::uint64_t fnv1a64(const char* data, std::size_t size, std::uint64_t hash) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace acrl
