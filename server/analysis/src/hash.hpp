// Private: a small 64-bit hash (FNV-1a over 8-byte words, then a final mix) for cache keys and checksums.
#pragma once
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace synopset::analysis::detail {

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      word(w);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, p + i, n - i);
    word(tail ^ (static_cast<std::uint64_t>(n - i) << 56));
  }
  void word(std::uint64_t w) { h_ = (h_ ^ w) * 0x100000001b3ull; }
  void text(std::string_view s) {
    word(s.size());
    bytes(s.data(), s.size());
  }
  template <class T>
  void values(const std::vector<T>& v) {
    word(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t value() const {
    std::uint64_t x = h_;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdull;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ull;
    return x ^ (x >> 33);
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace synopset::analysis::detail
