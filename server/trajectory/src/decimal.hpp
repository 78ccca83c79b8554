// Private: decimal numbers of the common shape `[-]D+[.D+][(e|E)[+-]D+]`, converted or only checked
// without the general machinery (the hot path of every frame read). Anything else returns nullptr and
// the caller asks fast_float / std::from_chars, so what is accepted and the values produced are exactly
// theirs.
#pragma once
#include <bit>
#include <cstdint>
#include <cstring>

namespace synopset::trajectory::detail {

inline bool is_digit(char c) {
  return static_cast<unsigned char>(c - '0') < 10;
}

inline constexpr std::uint64_t kZeros = 0x3030303030303030ull;  // "00000000"

// Loads 8 bytes at p (the caller guarantees them) and returns a mask with the high bit of every byte
// that is not an ASCII digit set, at least up to and including the first such byte (the bytes before it
// pass no borrow or carry on).
inline std::uint64_t non_digit_mask(const char* p, std::uint64_t& word) {
  std::memcpy(&word, p, 8);
  return ((word + 0x4646464646464646ull) | (word - kZeros)) & 0x8080808080808080ull;
}

// The value of eight ASCII digits, the first character the most significant (SWAR: pairs, then quads,
// then the whole).
inline std::uint64_t eight_digits_value(std::uint64_t word) {
  word -= kZeros;
  word = (word * 10) + (word >> 8);
  word = (((word & 0x000000FF000000FFull) * 0x000F424000000064ull) +
          (((word >> 16) & 0x000000FF000000FFull) * 0x0000271000000001ull)) >>
         32;
  return word & 0xFFFFFFFFull;
}

// Digits at p into m (m = 10 m + d for each); `count` gets how many. Stops at the first non-digit or
// at end. Eight bytes at a time where that many are readable.
inline const char* digits_into(const char* p, const char* end, std::uint64_t& m, int& count) {
  static constexpr std::uint64_t kPow10[8] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
  const char* const start = p;
  if constexpr (std::endian::native == std::endian::little) {
    std::uint64_t word;
    while (end - p >= 8) {
      const std::uint64_t mask = non_digit_mask(p, word);
      if (mask == 0) {
        m = m * 100000000ull + eight_digits_value(word);  // may wrap past 19 digits: rejected by count
        p += 8;
        continue;
      }
      const int c = std::countr_zero(mask) >> 3;  // digits before the first non-digit
      if (c > 0) {
        // Those c digits as the last of eight, after (8 - c) zeros.
        const int shift = 8 * (8 - c);
        m = m * kPow10[c] + eight_digits_value((word << shift) | (kZeros >> (64 - shift)));
        p += c;
      }
      count += static_cast<int>(p - start);
      return p;
    }
  }
  while (p < end && is_digit(*p)) m = m * 10 + static_cast<unsigned>(*p++ - '0');
  count += static_cast<int>(p - start);
  return p;
}

// Skips digits at p; returns the end.
inline const char* skip_digits(const char* p, const char* end) {
  if constexpr (std::endian::native == std::endian::little) {
    std::uint64_t word;
    while (end - p >= 8) {
      const std::uint64_t mask = non_digit_mask(p, word);
      if (mask != 0) return p + (std::countr_zero(mask) >> 3);
      p += 8;
    }
  }
  while (p < end && is_digit(*p)) ++p;
  return p;
}

// The exponent part after 'e'/'E' at p (p is past the letter): at most 4 digits, else nullptr.
inline const char* exponent_into(const char* p, const char* end, int& e) {
  bool negative = false;
  if (p < end && (*p == '-' || *p == '+')) negative = *p++ == '-';
  const char* const start = p;
  int v = 0;
  while (p < end && is_digit(*p) && p - start < 5) v = v * 10 + (*p++ - '0');
  if (p == start || p - start > 4) return nullptr;
  e = negative ? -v : v;
  return p;
}

/// Converts a number of the common shape at p with Clinger's fast path: at most 19 digits, mantissa at
/// most 2^53 and decimal exponent within +-22, so that one correctly rounded multiplication or division
/// of two exact doubles gives the correctly rounded value (what fast_float and from_chars return).
/// Returns the end of the number, or nullptr when the text is not of that shape or outside those bounds.
[[gnu::always_inline]] inline const char* parse_plain_decimal(const char* p, const char* end, double& v) {
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  std::uint64_t m = 0;
  int int_digits = 0, frac_digits = 0, e = 0;
  // The integer part is short in oxDNA files (centres of a few digits, unit vectors "0"): one at a time.
  for (const char* const start = p; p < end && is_digit(*p); ++p) {
    m = m * 10 + static_cast<unsigned>(*p - '0');
    int_digits = static_cast<int>(p - start) + 1;
  }
  if (int_digits == 0) return nullptr;
  if (p < end && *p == '.') {
    p = digits_into(p + 1, end, m, frac_digits);
    if (frac_digits == 0) return nullptr;
  }
  if (int_digits + frac_digits > 19 || m > (std::uint64_t{1} << 53)) return nullptr;
  if (p < end && (*p | 0x20) == 'e') {  // 'e' or 'E'
    p = exponent_into(p + 1, end, e);
    if (p == nullptr || e - frac_digits < -22 || e - frac_digits > 22) return nullptr;
  }
  e -= frac_digits;  // within [-22, 22]: without an exponent part, frac_digits <= 19
  double x = static_cast<double>(m);
  x = e < 0 ? x / kPow10[-e] : x * kPow10[e];
  v = negative ? -x : x;
  return p;
}

/// Checks that a number of the common shape starts at p, without converting it; returns its end or
/// nullptr (then the caller decides with the general parser). At most 19 digits and a two-digit exponent,
/// so the value is far inside double's range: every text accepted here is a number for fast_float and
/// for from_chars alike (the latter refuses out-of-range text).
inline const char* skip_plain_decimal(const char* p, const char* end) {
  if (p < end && *p == '-') ++p;
  const char* q = p;
  while (q < end && is_digit(*q)) ++q;  // short, as above
  if (q == p) return nullptr;
  std::ptrdiff_t digits = q - p;
  if (q < end && *q == '.') {
    p = q + 1;
    q = skip_digits(p, end);
    if (q == p) return nullptr;
    digits += q - p;
  }
  if (digits > 19) return nullptr;
  if (q < end && (*q == 'e' || *q == 'E')) {
    p = q + 1;
    if (p < end && (*p == '-' || *p == '+')) ++p;
    q = skip_digits(p, end);
    if (q == p || q - p > 2) return nullptr;
  }
  return q;
}

}  // namespace synopset::trajectory::detail
