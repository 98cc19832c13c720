// ContentHash, the manifest's hash of a file's bytes, and FNV-1a, the hash of earlier manifests.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "core/io/content_hash.h"

namespace acrl {
namespace {

// The hash as its definition reads (content_hash.h), one byte at a time: byte i is byte i % 8
// of word i / 8, and word k goes to lane k % 4.
std::uint64_t byDefinition(const std::string& bytes) {
  const auto rotl = [](std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); };
  const auto fmix = [](std::uint64_t x) {
    x ^= x >> 33;
    x *= 0xFF51AFD7ED558CCDull;
    x ^= x >> 33;
    x *= 0xC4CEB9FE1A85EC53ull;
    return x ^ (x >> 33);
  };
  std::uint64_t lanes[4] = {0x9E3779B97F4A7C15ull, 0x3C6EF372FE94F82Aull, 0xDAA66D2C7DDF743Full,
                            0x78DDE6E5FD29F054ull};
  const std::size_t words = (bytes.size() + 7) / 8;
  for (std::size_t k = 0; k < words; ++k) {
    std::uint64_t w = 0;
    for (std::size_t b = 0; b < 8 && 8 * k + b < bytes.size(); ++b)
      w |= std::uint64_t{static_cast<unsigned char>(bytes[8 * k + b])} << (8 * b);
    lanes[k % 4] = rotl(lanes[k % 4] ^ w, 29) * 0xBF58476D1CE4E5B9ull;
  }
  std::uint64_t h = fmix(bytes.size());
  for (const std::uint64_t lane : lanes) h = fmix(h ^ lane);
  return h;
}

std::string randomBytes(std::mt19937_64& rng, std::size_t size) {
  std::string s(size, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xFF);
  return s;
}

TEST(ContentHash, IsItsDefinitionForEveryLengthAndEveryByte) {
  std::mt19937_64 rng(1);
  for (std::size_t size = 0; size < 300; ++size) {
    const std::string bytes = randomBytes(rng, size);
    EXPECT_EQ(ContentHash::of(bytes), byDefinition(bytes)) << size;
  }
  const std::string large = randomBytes(rng, 1000003);
  EXPECT_EQ(ContentHash::of(large), byDefinition(large));
}

TEST(ContentHash, DoesNotDependOnHowTheBytesAreSplit) {
  std::mt19937_64 rng(2);
  const std::string bytes = randomBytes(rng, 5000);
  for (int trial = 0; trial < 200; ++trial) {
    ContentHash hash;
    std::size_t at = 0;
    while (at < bytes.size()) {
      const std::size_t n = std::min<std::size_t>(rng() % 70, bytes.size() - at);
      hash.update(bytes.data() + at, n);
      at += n;
    }
    EXPECT_EQ(hash.digest(), ContentHash::of(bytes)) << trial;
    EXPECT_EQ(hash.size(), bytes.size());
  }
}

TEST(ContentHash, SeesEveryChangedBitAndTheLength) {
  std::mt19937_64 rng(3);
  const std::string bytes = randomBytes(rng, 77);
  const std::uint64_t h = ContentHash::of(bytes);
  for (std::size_t i = 0; i < bytes.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string changed = bytes;
      changed[i] = static_cast<char>(changed[i] ^ (1 << bit));
      EXPECT_NE(ContentHash::of(changed), h) << i << " " << bit;
    }
  // trailing zero bytes fall in the zero padding of the last word: the length tells them apart
  EXPECT_NE(ContentHash::of(std::string("ab")), ContentHash::of(std::string("ab\0", 3)));
  EXPECT_NE(ContentHash::of(""), ContentHash::of(std::string(8, '\0')));
}

TEST(ContentHash, KeepsTheValuesThatManifestsOnTheDiskList) {
  // a change of the definition would make every earlier folder's files look the user's;
  // the values were worked out with a separate, arbitrary-precision script of the definition
  EXPECT_EQ(ContentHash::of(""), 0xbbcba99bc31e0857ull);
  EXPECT_EQ(ContentHash::of("ab\n"), 0x252c4202997b08d3ull);
  EXPECT_EQ(ContentHash::of("step,time_s\r\n0,0\r\n"), 0xbf9a62f731130ba1ull);
}

TEST(Fnv1a64, GivesThePublishedTestVectors) {
  // from the FNV reference (isthe.com/chongo/tech/comp/fnv), 64-bit FNV-1a
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ull);
  // continued over two pieces, as a file is read
  EXPECT_EQ(fnv1a64("bar", 3, fnv1a64("foo", 3)), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace acrl
