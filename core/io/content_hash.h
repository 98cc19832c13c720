#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace acrl {

/// The 64-bit hash of a file's bytes that an output folder's manifest lists ("lanes64",
/// docs/design.md section 9, "Output folders' manifest"): enough to see that a file is not the one
/// the program wrote, not a defence against someone who means to forge one. The bytes are read as
/// 8-byte little-endian words, dealt in turn to four lanes, each of which takes a word as
///   lane = rotl(lane ^ word, 29) · 0xBF58476D1CE4E5B9
/// (a last word of 1 to 7 bytes is padded with zeros); the four lanes, the byte count first,
/// are then folded through the MurmurHash3 finaliser. Four independent lanes of whole words
/// make it about twenty times cheaper than FNV-1a, which takes one byte at a time; the result
/// does not depend on how the bytes are split over update() calls.
class ContentHash {
 public:
  static constexpr const char* kName = "lanes64";

  void update(const char* data, std::size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  /// The hash of every byte given so far (update() may go on after it).
  std::uint64_t digest() const;
  std::uint64_t size() const { return m_size; }

  /// The hash of `text` alone.
  static std::uint64_t of(std::string_view text);

 private:
  static constexpr std::size_t kBlock = 32;  // one word for each of the four lanes
  std::uint64_t m_lanes[4] = {0x9E3779B97F4A7C15ull, 0x3C6EF372FE94F82Aull, 0xDAA66D2C7DDF743Full,
                              0x78DDE6E5FD29F054ull};
  unsigned char m_pending[kBlock] = {};  // bytes of a block not yet complete
  std::size_t m_pendingSize = 0;
  std::uint64_t m_size = 0;
};

/// FNV-1a, 64 bits, of `size` bytes, continuing from `hash`: the hash the manifests of earlier
/// versions list, still checked when such a folder is replaced.
std::uint64_t fnv1a64(const char* data, std::size_t size,
                      std::uint64_t hash = 14695981039346656037ull);

}  // namespace acrl
