#pragma once
#include <cmath>
#include <cstdint>

namespace synopset::demo {

/// Writes v in fixed notation with `Decimals` digits after the point (no exponent) and returns the end.
/// Much faster than printf-style formatting; |v| must stay below 9e12.
template <int Decimals>
inline char* put_fixed(char* p, double v) {
  constexpr std::int64_t kScale = [] {
    std::int64_t s = 1;
    for (int i = 0; i < Decimals; ++i) s *= 10;
    return s;
  }();
  // Round half away from zero without a libm call (llround was a visible share of the writer's time).
  const double scaled = v * static_cast<double>(kScale);
  std::int64_t q = static_cast<std::int64_t>(scaled + (scaled >= 0 ? 0.5 : -0.5));
  if (q < 0) {
    *p++ = '-';
    q = -q;
  }
  std::uint64_t ip = static_cast<std::uint64_t>(q / kScale), fp = static_cast<std::uint64_t>(q % kScale);
  char tmp[24];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + ip % 10);
    ip /= 10;
  } while (ip != 0);
  while (n > 0) *p++ = tmp[--n];
  *p++ = '.';
  for (int i = Decimals - 1; i >= 0; --i) {
    p[i] = static_cast<char>('0' + fp % 10);
    fp /= 10;
  }
  return p + Decimals;
}

/// Writes an unsigned integer in decimal.
inline char* put_uint(char* p, std::uint64_t v) {
  char tmp[24];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) *p++ = tmp[--n];
  return p;
}

}  // namespace synopset::demo
