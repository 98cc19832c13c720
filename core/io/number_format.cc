#include "core/io/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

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

// The 8 digits of x < 10^8 as ASCII, leading zeros included, the first in the lowest byte (the
// first in memory once stored): the halves, quarters and digits are split in parallel, one
// lane each, with multiplications that divide exactly in their lanes' ranges (y / 100 is
// y·5243 >> 19 for y < 10^4, z / 10 is z·103 >> 10 for z < 100).
inline std::uint64_t eightDigits(std::uint32_t x) {
  const std::uint64_t halves = (x / 10000) | (std::uint64_t{x % 10000} << 32);
  const std::uint64_t hundreds = ((halves * 5243) >> 19) & 0x0000007F0000007Full;
  const std::uint64_t quarters = hundreds | ((halves - hundreds * 100) << 16);
  const std::uint64_t tens = ((quarters * 103) >> 10) & 0x000F000F000F000Full;
  const std::uint64_t digits = tens | ((quarters - tens * 10) << 8);
  return digits | 0x3030303030303030ull;
}

inline void store8(char* out, std::uint64_t bytes) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  bytes = __builtin_bswap64(bytes);
#endif
  std::memcpy(out, &bytes, 8);
}

// Writes d·10^exponent (d < 10^17 without trailing zeros, the exponent form's exponent
// below 100 in magnitude), after a '-' if `negative`, laid out as std::to_chars lays out its
// shortest digits: plain or in exponent form, whichever is shorter, plain on a tie.
char* layOut(char* out, bool negative, std::uint64_t d, int exponent) {
  // the n digits of d (< 10^17): 64 - clz(d) bits are log10(2) = 1233 / 4096 digits each,
  // give or take one; d·10^(17-n) has the same digits, then zeros, 17 in all, the first
  // nonzero: the first in `top`, the next 16 in the ASCII words a and b
  int n = ((64 - __builtin_clzll(d)) * 1233 >> 12) + 1;
  n -= d < kPow10[n - 1] ? 1 : 0;
  const std::uint64_t d17 = d * kPow10[17 - n];
  const std::uint64_t top = d17 / kPow10[16];
  const std::uint64_t rest = d17 - top * kPow10[16];
  const std::uint64_t a = eightDigits(static_cast<std::uint32_t>(rest / 100000000));
  const std::uint64_t b = eightDigits(static_cast<std::uint32_t>(rest % 100000000));
  const char first = static_cast<char>('0' + top);
  const int point = n + exponent;  // digits before the decimal point, in plain form
  const int scientific = point - 1;
  const int magnitude = scientific < 0 ? -scientific : scientific;
  const int scientificLength = n + (n > 1 ? 1 : 0) + 4;  // |scientific| < 100 here
  const int plainLength = exponent >= 0 ? n + exponent : point > 0 ? n + 1 : n + 1 - scientific;

  // stored 8 bytes at a time, past the end of the text (within kDoubleRoom)
  *out = '-';
  char* const at = out + (negative ? 1 : 0);
  if (plainLength <= scientificLength) {
    if (exponent >= 0) {  // a whole number: its digits, then up to 5 zeros (else exponent form)
      at[0] = first;
      store8(at + 1, a);
      store8(at + 9, b);
      store8(at + 17, 0x3030303030303030ull);
    } else if (point <= 0) {  // "0.", at most 3 zeros (else exponent form), the digits
      store8(at, 0x3030303030302E30ull);
      at[2 - point] = first;
      store8(at + 3 - point, a);
      store8(at + 11 - point, b);
    } else if (point == 1) {
      at[0] = first;
      at[1] = '.';
      store8(at + 2, a);
      store8(at + 10, b);
    } else {  // the digits, then those after the point again, one place on
      at[0] = first;
      store8(at + 1, a);
      store8(at + 9, b);
      const int shift = 8 * (point - 1);  // bytes of a before the point, in bits
      if (point <= 8) {
        store8(at + point + 1, (a >> shift) | (b << (64 - shift)));
        store8(at + point + 9, b >> shift);
      } else {
        store8(at + point + 1, b >> (shift - 64));
      }
      at[point] = '.';
    }
    return at + plainLength;
  }
  at[0] = first;
  at[1] = '.';
  store8(at + 2, a);
  store8(at + 10, b);
  char* tail = at + (n > 1 ? n + 1 : 1);
  tail[0] = 'e';
  tail[1] = scientific < 0 ? '-' : '+';
  tail[2] = static_cast<char>('0' + magnitude / 10);
  tail[3] = static_cast<char>('0' + magnitude % 10);
  return tail + 4;
}

#if defined(__SIZEOF_INT128__)
__extension__ typedef unsigned __int128 Wide;  // exact products of a mantissa and 5^k

// 5^k, k = 0..27 (5^27 < 2^63)
struct PowersOfFive {
  std::uint64_t p[28] = {};
  constexpr PowersOfFive() {
    p[0] = 1;
    for (int k = 1; k < 28; ++k) p[k] = p[k - 1] * 5;
  }
};
constexpr PowersOfFive kPow5;

// The shortest digits of a normal `value` of magnitude between about 1e-11 and 1e16, the
// same text as std::to_chars writes, at `out` (room for kDoubleRoom), or nullptr for a value
// outside that range (the caller then asks std::to_chars). It is the textbook search, done exactly
// in integers: with value = m·2^e, the numbers that read back as `value` are those strictly inside
// (or, for an even m, on the edges of) the interval between the midpoints to its two neighbours,
// (4m - 2)·2^(e-2) and (4m + 2)·2^(e-2) (4m - 1 below a power of two, whose lower neighbour
// is half as far). Scaled by 10^k so that value·10^k has 17 digits before the point, all
// three are (4m + c)·5^k / 2^s, exact in 128 bits. Trailing digits are dropped while a
// number with one digit fewer still lies in the interval; of the numbers with the fewest
// digits, the one nearest to `value` is written (an exact tie: the even one), laid out
// plain or in exponent form, whichever is shorter, plain on a tie, as std::to_chars does.
char* writeShortest(char* out, double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const bool negative = (bits >> 63) != 0;
  const int biased = static_cast<int>(bits >> 52) & 0x7FF;
  if (biased == 0) return nullptr;  // subnormal
  constexpr std::uint64_t kHidden = std::uint64_t{1} << 52;
  const std::uint64_t fraction = bits & (kHidden - 1);
  const std::uint64_t m = fraction | kHidden;
  const int e = biased - 1075;  // value = m·2^e, 2^52 <= m < 2^53
  // t = floor(log10(2^(e + 52))) <= log10(value); 78913 / 2^18 is log10(2) to 6 digits
  const int x = (e + 52) * 78913;
  const int t = x >= 0 ? x / 262144 : -((-x + 262143) / 262144);
  const int k = 16 - t;  // value·10^k in [10^16, 2·10^17)
  if (k < 0 || k > 27) return nullptr;
  const int s = -(e - 2 + k);  // (4m + c)·5^k / 2^s is (4m + c)·2^(e-2)·10^k
  if (s < 2 || s >= 64) return nullptr;
  const std::uint64_t p5 = kPow5.p[k];
  const Wide nv = Wide{4 * m} * p5;  // one 64 x 64 bit product
  const Wide nh = nv + 2 * Wide{p5};
  const Wide nl = nv - (fraction == 0 && biased > 1 ? 1 : 2) * Wide{p5};
  // x / 2^s and the remainder's bits, for 2 <= s < 64
  const std::uint64_t mask = (std::uint64_t{1} << s) - 1;
  const auto whole = [s](Wide n) {
    return (static_cast<std::uint64_t>(n) >> s) | (static_cast<std::uint64_t>(n >> 64) << (64 - s));
  };
  if (static_cast<std::uint64_t>(nh >> 64) >> (s - 2) != 0) return nullptr;  // nh / 2^s >= 2^62
  const bool edgesIn = (m & 1) == 0;  // an even m: the midpoints read back as `value`
  std::uint64_t vi = whole(nv);
  const std::uint64_t vf = static_cast<std::uint64_t>(nv) & mask;  // value·10^k = vi + vf / 2^s
  std::uint64_t high = whole(nh);
  if ((static_cast<std::uint64_t>(nh) & mask) == 0 && !edgesIn) --high;
  std::uint64_t low = whole(nl);
  if ((static_cast<std::uint64_t>(nl) & mask) != 0 || !edgesIn) ++low;
  if (vi < kPow10[16] || low > high) return nullptr;

  // candidates are d·10^j, low <= d <= high; vi keeps value·10^(k-j) rounded down, with the
  // digit dropped last and whether all dropped below it (and vf) were zero. Most numbers keep
  // 15 to 17 digits (j <= 2), chosen here without a branch on the data; a shorter one goes on.
  const std::uint64_t low1 = (low + 9) / 10, high1 = high / 10;
  const std::uint64_t low2 = (low + 99) / 100, high2 = high / 100;
  const std::uint64_t vi1 = vi / 10, vi2 = vi / 100;
  const bool one = low1 <= high1, two = low2 <= high2;  // two implies one
  int j = two ? 2 : one ? 1 : 0;
  unsigned lastDropped = static_cast<unsigned>(two ? vi1 % 10 : vi % 10);
  bool restZero = vf == 0 && (!two || vi % 10 == 0);
  low = two ? low2 : one ? low1 : low;
  high = two ? high2 : one ? high1 : high;
  vi = two ? vi2 : one ? vi1 : vi;
  if (two) {
    while (true) {
      const std::uint64_t l = (low + 9) / 10, h = high / 10;
      if (l > h) break;
      low = l;
      high = h;
      restZero = restZero && lastDropped == 0;
      lastDropped = static_cast<unsigned>(vi % 10);
      vi /= 10;
      ++j;
    }
  }
  // the nearest d to value·10^(k-j): below, at or above one half past vi
  const std::uint64_t half = std::uint64_t{1} << (s - 1);
  const int side = j == 0 ? (vf > half) - (vf < half)
                          : (lastDropped > 5) - (lastDropped < 5) + (lastDropped == 5 && !restZero);
  std::uint64_t d = vi + (side > 0 || (side == 0 && (vi & 1) != 0) ? 1 : 0);
  d = d < low ? low : d > high ? high : d;
  if (d >= kPow10[17]) return nullptr;  // cannot happen: 17 digits always suffice
  int exponent = j - k;                 // value reads as d·10^exponent
  while (d % 10 == 0) {
    d /= 10;
    ++exponent;
  }

  return layOut(out, negative, d, exponent);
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
  if (std::fabs(value) < 1e5) {
    const auto whole = static_cast<std::int64_t>(value);
    if (static_cast<double>(whole) == value) return writeInt(out, whole);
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
      auto d = static_cast<std::uint64_t>(q < 0 ? -q : q);
      int exponent = -3;
      while (d % 10 == 0) {
        d /= 10;
        ++exponent;
      }
      return layOut(out, q < 0, d, exponent);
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
