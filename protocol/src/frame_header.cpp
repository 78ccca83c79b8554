#include "synopset/protocol/frame_header.hpp"

#include <cassert>

namespace synopset::protocol {
namespace {

constexpr std::size_t kSequenceOffset = 8;

template <typename T>
void put_le(std::uint8_t* out, T value) {
  auto u = static_cast<std::uint64_t>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) out[i] = static_cast<std::uint8_t>(u >> (8 * i));
}

template <typename T>
T get_le(const std::uint8_t* in) {
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) u |= static_cast<std::uint64_t>(in[i]) << (8 * i);
  return static_cast<T>(u);
}

}  // namespace

std::array<std::uint8_t, FrameHeader::kSize> encode_header(const FrameHeader& h) {
  std::array<std::uint8_t, FrameHeader::kSize> out{};
  out[0] = 'S';
  out[1] = 'Y';
  out[2] = 'N';
  out[3] = 'F';
  put_le<std::uint16_t>(&out[4], FrameHeader::kVersion);
  put_le<std::uint16_t>(&out[6], FrameHeader::kSize);
  put_le(&out[kSequenceOffset], h.sequence);
  put_le(&out[12], h.frame);
  put_le(&out[16], h.step);
  put_le(&out[24], h.level_milli);
  put_le(&out[28], h.width);
  put_le(&out[30], h.height);
  put_le(&out[32], h.payload_length);
  put_le(&out[36], static_cast<std::uint16_t>(h.kind));
  put_le<std::uint16_t>(&out[38], 0);
  return out;
}

void write_sequence(std::span<std::uint8_t> frame, std::uint32_t sequence) {
  assert(frame.size() >= FrameHeader::kSize && "write_sequence: not a frame");
  put_le(frame.data() + kSequenceOffset, sequence);
}

std::optional<FrameHeader> decode_header(const std::uint8_t* d, std::size_t size) {
  if (size < FrameHeader::kSize) return std::nullopt;
  if (d[0] != 'S' || d[1] != 'Y' || d[2] != 'N' || d[3] != 'F') return std::nullopt;
  if (get_le<std::uint16_t>(d + 4) != FrameHeader::kVersion) return std::nullopt;
  if (get_le<std::uint16_t>(d + 6) != FrameHeader::kSize) return std::nullopt;
  const auto kind = get_le<std::uint16_t>(d + 36);
  if (kind > 2) return std::nullopt;
  FrameHeader h;
  h.sequence = get_le<std::uint32_t>(d + kSequenceOffset);
  h.frame = get_le<std::uint32_t>(d + 12);
  h.step = get_le<std::int64_t>(d + 16);
  h.level_milli = get_le<std::uint32_t>(d + 24);
  h.width = get_le<std::uint16_t>(d + 28);
  h.height = get_le<std::uint16_t>(d + 30);
  h.payload_length = get_le<std::uint32_t>(d + 32);
  h.kind = static_cast<FrameKind>(kind);
  return h;
}

}  // namespace synopset::protocol
