#pragma once
// zstd-compressed trajectories made in tests, as oxDNA's `trajectory_compression` writes them.
#include <zstd.h>

#include <catch2/catch.hpp>

#include <string>

namespace synopset::test {

/// oxDNA's 8-byte header: `OXD`, 0x01, header version 1, compression level 3, 2 reserved bytes.
inline const std::string kOxdHeader("OXD\x01\x01\x03\x00\x00", 8);

/// `text` as one zstd frame (level 3).
inline std::string zstd_frame(const std::string& text) {
  std::string out(ZSTD_compressBound(text.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), text.data(), text.size(), 3);
  REQUIRE(!ZSTD_isError(n));
  out.resize(n);
  return out;
}

}  // namespace synopset::test
