#include "core/io/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__) && !defined(ACRL_NUMBER_FORMAT_PORTABLE)
#include <emmintrin.h>
#define ACRL_NUMBER_FORMAT_SSE2 1
#endif

namespace acrl {
namespace {

constexpr std::uint64_t kPow10[19] = {1ull,
                                      10ull,
                                      100ull,
                                      1000ull,
                                      10000ull,
                                      100000ull,
                                      1000000ull,
                                      10000000ull,
                                      100000000ull,
                                      1000000000ull,
                                      10000000000ull,
                                      100000000000ull,
                                      1000000000000ull,
                                      10000000000000ull,
                                      100000000000000ull,
                                      1000000000000000ull,
                                      10000000000000000ull,
                                      100000000000000000ull,
                                      1000000000000000000ull};

constexpr std::uint64_t kZeroChars = 0x3030303030303030ull;  // "00000000"

inline void store8(char* out, std::uint64_t bytes) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  bytes = __builtin_bswap64(bytes);
#endif
  std::memcpy(out, &bytes, 8);
}

// The 16 digits of high·10^8 + low (both below 10^8) as ASCII, leading zeros included, the
// first in the lowest byte of `first8` (the first in memory once stored), the last 8 in
// `last8`. Each number is halved into 4-digit parts, each part into 2-digit ones, each of
// those into digits, with multiplications that divide exactly in their ranges (y / 10^4 is
// y·3518437209 >> 45 for y < 10^8, y / 100 is y·5243 >> 19 for y < 10^4, y / 10 is
// y·6554 >> 16 for y < 100), all the parts of a level at once.
#if defined(ACRL_NUMBER_FORMAT_SSE2)
inline void sixteenDigits(std::uint32_t high, std::uint32_t low, std::uint64_t& first8,
                          std::uint64_t& last8) {
  const __m128i x = _mm_set_epi64x(low, high);  // one number per 64-bit lane
  const __m128i q = _mm_srli_epi64(_mm_mul_epu32(x, _mm_set1_epi64x(3518437209u)), 45);
  const __m128i r = _mm_sub_epi64(x, _mm_mul_epu32(q, _mm_set1_epi64x(10000)));
  const __m128i fours = _mm_or_si128(q, _mm_slli_epi64(r, 32));  // 4-digit parts, 32-bit lanes
  const __m128i h = _mm_srli_epi16(_mm_mulhi_epu16(fours, _mm_set1_epi32(5243)), 3);
  const __m128i l = _mm_sub_epi16(fours, _mm_mullo_epi16(h, _mm_set1_epi32(100)));
  const __m128i twos = _mm_or_si128(h, _mm_slli_epi32(l, 16));  // 2-digit parts, 16-bit lanes
  const __m128i t = _mm_mulhi_epu16(twos, _mm_set1_epi16(6554));
  const __m128i u = _mm_sub_epi16(twos, _mm_mullo_epi16(t, _mm_set1_epi16(10)));
  const __m128i digits = _mm_or_si128(_mm_or_si128(t, _mm_slli_epi16(u, 8)), _mm_set1_epi8('0'));
  first8 = static_cast<std::uint64_t>(_mm_cvtsi128_si64(digits));
  last8 = static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(digits, digits)));
}
#else
// the same, one number at a time in the lanes of a 64-bit word (its tens are z·103 >> 10)
inline std::uint64_t eightDigits(std::uint32_t x) {
  const std::uint64_t halves = (x / 10000) | (std::uint64_t{x % 10000} << 32);
  const std::uint64_t hundreds = ((halves * 5243) >> 19) & 0x0000007F0000007Full;
  const std::uint64_t quarters = hundreds | ((halves - hundreds * 100) << 16);
  const std::uint64_t tens = ((quarters * 103) >> 10) & 0x000F000F000F000Full;
  const std::uint64_t digits = tens | ((quarters - tens * 10) << 8);
  return digits | kZeroChars;
}
inline void sixteenDigits(std::uint32_t high, std::uint32_t low, std::uint64_t& first8,
                          std::uint64_t& last8) {
  first8 = eightDigits(high);
  last8 = eightDigits(low);
}
#endif

// Writes d·10^exponent (0 < d < 10^17, trailing zeros allowed; the exponent form's exponent
// below 100 in magnitude), after a '-' if `negative`, laid out as std::to_chars lays out its
// shortest digits: plain or in exponent form, whichever is shorter, plain on a tie. (Always
// inlined: it is most of the work for a short number, and a call would cost as much again.)
inline __attribute__((always_inline)) char* layOut(char* out, bool negative, std::uint64_t d,
                                                   int exponent) {
  // d has n digits (64 - clz(d) bits are log10(2) = 1233 / 4096 digits each, give or take
  // one); d·10^(17-n) has the same ones, then zeros, 17 in all, the first nonzero: that one
  // in `first`, the next 16 as ASCII in da and db, and `digits` of them significant, up to
  // the last nonzero (the '0' bytes at the end of db, then of da, are zeros)
  int n = ((64 - __builtin_clzll(d)) * 1233 >> 12) + 1;
  n -= d < kPow10[n - 1] ? 1 : 0;
  const std::uint64_t d17 = d * kPow10[17 - n];
  const std::uint64_t top = d17 / kPow10[16];
  const std::uint64_t rest = d17 - top * kPow10[16];
  const std::uint64_t high = rest / 100000000;
  std::uint64_t da, db;
  sixteenDigits(static_cast<std::uint32_t>(high),
                static_cast<std::uint32_t>(rest - high * 100000000), da, db);
  const char first = static_cast<char>('0' + top);
  const std::uint64_t az = da ^ kZeroChars, bz = db ^ kZeroChars;
  const int zeros = bz != 0 ? __builtin_clzll(bz) / 8 : az != 0 ? 8 + __builtin_clzll(az) / 8 : 16;
  const int digits = 17 - zeros;
  const int point = n + exponent;  // digits before the decimal point, in plain form
  exponent = point - digits;       // value reads as the digits·10^exponent

  const int scientific = point - 1;
  const int magnitude = scientific < 0 ? -scientific : scientific;
  const int scientificLength = digits + (digits > 1 ? 1 : 0) + 4;  // |scientific| < 100 here
  const int plainLength = exponent >= 0 ? point : point > 0 ? digits + 1 : digits + 1 - scientific;

  // stored 8 bytes at a time, past the end of the text (within kDoubleRoom)
  *out = '-';
  char* const at = out + (negative ? 1 : 0);
  if (plainLength <= scientificLength) {
    if (exponent >= 0) {  // a whole number: its digits, then up to 5 zeros (else exponent form)
      at[0] = first;
      store8(at + 1, da);
      store8(at + 9, db);
      store8(at + 17, kZeroChars);
    } else if (point <= 0) {  // "0.", at most 3 zeros (else exponent form), the digits
      store8(at, 0x3030303030302E30ull);
      at[2 - point] = first;
      store8(at + 3 - point, da);
      store8(at + 11 - point, db);
    } else if (point == 1) {
      at[0] = first;
      at[1] = '.';
      store8(at + 2, da);
      store8(at + 10, db);
    } else {  // the digits, then those after the point again, one place on
      at[0] = first;
      store8(at + 1, da);
      store8(at + 9, db);
      const int shift = 8 * (point - 1);  // bytes of da before the point, in bits
      if (point <= 8) {
        store8(at + point + 1, (da >> shift) | (db << (64 - shift)));
        store8(at + point + 9, db >> shift);
      } else {
        store8(at + point + 1, db >> (shift - 64));
      }
      at[point] = '.';
    }
    return at + plainLength;
  }
  at[0] = first;
  at[1] = '.';
  store8(at + 2, da);
  store8(at + 10, db);
  char* tail = at + (digits > 1 ? digits + 1 : 1);
  tail[0] = 'e';
  tail[1] = scientific < 0 ? '-' : '+';
  tail[2] = static_cast<char>('0' + magnitude / 10);
  tail[3] = static_cast<char>('0' + magnitude % 10);
  return tail + 4;
}

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 Wide;  // exact products of a mantissa and 5^k

// The decimal scale of each binary exponent e of value = m·2^e (2^52 <= m < 2^53) for which
// the search below is exact in 128 bits: k = -floor(e·log10(2)), so that 1 <= 2^e·10^k < 10
// and value·10^k has 16 or 17 digits before the point; and the 128-bit F = 5^k·2^(64-s)
// (k <= 27, so 5^k < 2^63), with s such that value·10^k = 4m·5^k / 2^s: then 4m·F has
// value·10^k's whole part in its upper 64 bits and its fraction in the lower 64. Outside
// these e (magnitudes below about 1.5e-11 or above 9e15) std::to_chars writes the number.
struct Scale {
  std::uint64_t low = 0, high = 0;  // F; 0: e not covered
  int k = 0;
};
constexpr int kLowestE = -95;
constexpr int kScaleCount = 96;  // e = -95 .. 0
struct Scales {
  Scale at[kScaleCount] = {};
  constexpr Scales() {
    for (int i = 0; i < kScaleCount; ++i) {
      const int e = kLowestE + i;
      // k = -floor(e·log10(2)) = ceil(-e·log10(2)) for e <= 0: 78913 / 2^18 is log10(2)
      // to 6 digits, near enough for these e
      const int k = (-e * 78913 + 262143) / 262144;
      const int s = 2 - e - k;
      if (k > 27 || s < 2 || s >= 64) continue;
      std::uint64_t p5 = 1;
      for (int j = 0; j < k; ++j) p5 *= 5;
      at[i] = {p5 << (64 - s), p5 >> s, k};
    }
  }
};
constexpr Scales kScales;

// The shortest digits of a normal `value` that is not a power of two, of magnitude between
// about 1.5e-11 and 9e15, the same text as std::to_chars writes, at `out` (room for
// kDoubleRoom), or nullptr for any other value (the caller then asks std::to_chars). With
// value = m·2^e, the numbers that read back as `value` are those strictly inside (or, for an
// even m, on the edges of) the interval between the midpoints to its two neighbours,
// (4m ± 2)·2^(e-2). Scaled by 10^k, value and the interval's ends are exact in 128 bits, and
// the interval is between 1 and 10 wide: so it holds at most one multiple of 10, which, if
// there is one, has the fewest digits (its trailing zeros are dropped when it is laid out);
// else the fewest are those of value·10^k, and of the whole numbers in the interval the one
// nearest to it (an exact tie: the even one) is floor(value·10^k) or the next.
inline __attribute__((always_inline)) char* writeShortest(char* out, double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const int biased = static_cast<int>(bits >> 52) & 0x7FF;
  constexpr std::uint64_t kHidden = std::uint64_t{1} << 52;
  const std::uint64_t fraction = bits & (kHidden - 1);
  const unsigned index = static_cast<unsigned>(biased - 1075 - kLowestE);
  if (index >= static_cast<unsigned>(kScaleCount) || fraction == 0) return nullptr;
  const Scale& scale = kScales.at[index];
  const Wide f = (Wide{scale.high} << 64) | scale.low;
  if (f == 0) return nullptr;
  const std::uint64_t m = fraction | kHidden;
  // value·10^k and the interval's ends, whole parts above, fractions below bit 64
  const Wide v = Wide{4 * m} * scale.low + (Wide{4 * m * scale.high} << 64);
  const Wide upper = v + 2 * f;
  const Wide lower = v - 2 * f;
  const auto whole = [](Wide x) { return static_cast<std::uint64_t>(x >> 64); };
  const auto exact = [](Wide x) { return static_cast<std::uint64_t>(x) == 0; };
  const bool edgesIn = (m & 1) == 0;  // an even m: the midpoints read back as `value`
  const std::uint64_t vi = whole(v);  // floor(value·10^k)
  // the smallest and the largest whole number in the interval
  const std::uint64_t low = whole(lower) + (!exact(lower) || !edgesIn ? 1 : 0);
  const std::uint64_t high = whole(upper) - (exact(upper) && !edgesIn ? 1 : 0);
  const std::uint64_t below10 = vi / 10 * 10;
  std::uint64_t d;
  if (below10 >= low) {
    d = below10;
  } else if (below10 + 10 <= high) {
    d = below10 + 10;
  } else {
    const std::uint64_t fractionOfV = static_cast<std::uint64_t>(v);
    constexpr std::uint64_t kHalf = std::uint64_t{1} << 63;
    const bool upNearer = fractionOfV > kHalf || (fractionOfV == kHalf && (vi & 1) != 0);
    d = (upNearer && vi + 1 <= high) || vi < low ? vi + 1 : vi;
  }
  return layOut(out, (bits >> 63) != 0, d, -scale.k);
}
#else
char* writeShortest(char*, double) { return nullptr; }  // std::to_chars writes them all
#endif

}  // namespace

char* writeInt(char* out, std::int64_t value) {
  if (static_cast<std::uint64_t>(value) < 10) {  // a count of a step: mostly 0
    *out = static_cast<char>('0' + value);
    return out + 1;
  }
  return std::to_chars(out, out + 20, value).ptr;
}

char* writeManyDigits(char* out, double value) {
  if (char* const end = writeShortest(out, value)) return end;
  return writeDouble(out, value);
}

char* writeDouble(char* out, double value) {
  if (std::isnan(value)) {
    std::memcpy(out, "nan", 3);
    return out + 3;
  }
  if (std::isinf(value)) {
    if (value < 0) *out++ = '-';
    std::memcpy(out, "inf", 3);
    return out + 3;
  }
  if (value == 0.0) {  // "-0" keeps the sign of negative zero
    if (std::signbit(value)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  // A whole number below 10^5 is its digits: no exponent form is shorter ("1e+04" ties
  // "10000", and a tie is written without exponent), as std::to_chars would write it.
  {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    const int biased = static_cast<int>(bits >> 52) & 0x7FF;
    const int shift = 1075 - biased;   // |value| = m / 2^shift
    if (shift >= 36 && shift <= 52) {  // 1 <= |value| < 2^17
      const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
      const std::uint64_t whole = m >> shift;
      if ((m & ((std::uint64_t{1} << shift) - 1)) == 0 && whole < 100000) {
        const auto signedWhole = static_cast<std::int64_t>(whole);
        return writeInt(out, (bits >> 63) != 0 ? -signedWhole : signedWhole);
      }
    }
  }
  // At most three digits after the point (a time, t·30 ms) and 15 in all: if q / 1000 reads
  // back as `value` for a whole q below 10^15, it is the one number of 15 or fewer digits that
  // does (two such numbers are further apart than the doubles near them), so its digits are
  // the shortest. A wrong guess of q only sends `value` on to the search below.
  const double scaled = value * 1000.0;
  if (std::fabs(scaled) < 1e15) {
    const auto q = static_cast<std::int64_t>(scaled + (scaled < 0 ? -0.5 : 0.5));
    // (q is whole: most values fail already there, before the division)
    if (q != 0 && static_cast<double>(q) == scaled && static_cast<double>(q) / 1000.0 == value) {
      return layOut(out, q < 0, static_cast<std::uint64_t>(q < 0 ? -q : q), -3);
    }
  }
  if (char* const end = writeShortest(out, value)) return end;
  return std::to_chars(out, out + kMaxDoubleChars, value).ptr;
}

void appendDouble(std::string& out, double value) {
  char buffer[kDoubleRoom];
  out.append(buffer, static_cast<std::size_t>(writeDouble(buffer, value) - buffer));
}

std::string formatDouble(double value) {
  std::string out;
  appendDouble(out, value);
  return out;
}

std::optional<double> parseDouble(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '+' && text.size() > 1 && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parseInt(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '+' && text.size() > 1 && text[1] != '-') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace acrl
