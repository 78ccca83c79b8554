#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace synopset::protocol {

/// What a binary frame carries (header field `kind`).
enum class FrameKind : std::uint16_t { stream_jpeg = 0, screenshot_jpeg = 1, screenshot_png = 2 };

/// The fixed 40-byte little-endian header before every binary image message (SPEC §5).
struct FrameHeader {
  static constexpr std::size_t kSize = 40;
  static constexpr std::uint16_t kVersion = 1;

  std::uint32_t sequence = 0;
  std::uint32_t frame = 0;  ///< 0-based frame index
  std::int64_t step = 0;
  std::uint32_t level_milli = 1000;  ///< level x 1000
  std::uint16_t width = 0;
  std::uint16_t height = 0;
  std::uint32_t payload_length = 0;
  FrameKind kind = FrameKind::stream_jpeg;

  bool operator==(const FrameHeader&) const = default;
};

/// Writes the 40 header bytes (magic "SYNF", version 1, header length 40, reserved 0).
std::array<std::uint8_t, FrameHeader::kSize> encode_header(const FrameHeader& header);
/// Rewrites the `sequence` field of an encoded frame (header + payload) in place: a frame is encoded
/// once, before its sequence number is known, and numbered when it is sent. Asserts that `frame`
/// holds at least a header.
void write_sequence(std::span<std::uint8_t> frame, std::uint32_t sequence);
/// Reads a header; empty when fewer than 40 bytes, a wrong magic, version or header length, or an
/// unknown kind.
std::optional<FrameHeader> decode_header(const std::uint8_t* data, std::size_t size);

}  // namespace synopset::protocol
