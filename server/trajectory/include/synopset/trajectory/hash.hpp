// The project's one 64-bit hash (FNV-1a over 8-byte words, then a final mix) for cache keys, cache file
// names and content checksums (index and SynopBond caches). Not cryptographic: it detects change.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace synopset::trajectory {

/// Incremental hash. The value depends on how the input is split into calls (each bytes() call ends
/// with its length), so writer and reader of a checksum must feed the same pieces.
class Hasher {
 public:
  /// Feeds n bytes.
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
  /// Feeds one 64-bit word.
  void word(std::uint64_t w) { h_ = (h_ ^ w) * 0x100000001b3ull; }
  /// Feeds a string with its length.
  void text(std::string_view s) {
    word(s.size());
    bytes(s.data(), s.size());
  }
  /// Feeds a vector of trivially copyable values with its size.
  template <class T>
  void values(const std::vector<T>& v) {
    word(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  /// The digest of everything fed so far.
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

/// Hash of one byte string.
inline std::uint64_t hash_bytes(const void* data, std::size_t n) {
  Hasher h;
  h.bytes(data, n);
  return h.value();
}

/// v as 16 lower-case hexadecimal digits (cache file names).
inline std::string hex64(std::uint64_t v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = kDigits[v & 15];
  return s;
}

}  // namespace synopset::trajectory
