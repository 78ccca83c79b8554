#include <algorithm>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "fixture_io.hpp"
#include "synopset/protocol/frame_header.hpp"

using namespace synopset::protocol;

namespace {
std::vector<std::uint8_t> from_hex(const std::string& hex) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2)
    out.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  return out;
}
}  // namespace

TEST_CASE("the frame header fixture encodes and decodes exactly", "[protocol]") {
  const auto fx = nlohmann::json::parse(read_fixture("other/frame_header.json"));
  const auto& f = fx.at("fields");
  FrameHeader h;
  h.sequence = f.at("sequence");
  h.frame = f.at("frame");
  h.step = f.at("step");
  h.level_milli = f.at("level_milli");
  h.width = f.at("width");
  h.height = f.at("height");
  h.payload_length = f.at("payload_length");
  h.kind = static_cast<FrameKind>(f.at("kind").get<int>());
  const auto bytes = encode_header(h);
  const auto expected = from_hex(fx.at("hex"));
  REQUIRE(expected.size() == FrameHeader::kSize);
  CHECK(std::vector<std::uint8_t>(bytes.begin(), bytes.end()) == expected);
  auto back = decode_header(expected.data(), expected.size());
  REQUIRE(back);
  CHECK(*back == h);
}

TEST_CASE("header fields sit at their SPEC offsets, little-endian", "[protocol]") {
  FrameHeader h;
  h.sequence = 0x01020304;
  h.step = -2;
  h.kind = FrameKind::screenshot_png;
  const auto b = encode_header(h);
  CHECK(std::string(b.begin(), b.begin() + 4) == "SYNF");
  CHECK(b[4] == 1);
  CHECK(b[6] == 40);
  CHECK(b[8] == 0x04);
  CHECK(b[11] == 0x01);
  CHECK(b[16] == 0xfe);
  CHECK(b[23] == 0xff);
  CHECK(b[36] == 2);
}

TEST_CASE("bad headers are rejected", "[protocol]") {
  auto b = encode_header(FrameHeader{});
  CHECK(decode_header(b.data(), 39) == std::nullopt);
  auto bad_magic = b;
  bad_magic[0] = 'X';
  CHECK(decode_header(bad_magic.data(), bad_magic.size()) == std::nullopt);
  auto bad_kind = b;
  bad_kind[36] = 9;
  CHECK(decode_header(bad_kind.data(), bad_kind.size()) == std::nullopt);
  CHECK(decode_header(b.data(), b.size()).has_value());
}

TEST_CASE("write_sequence numbers an encoded frame and leaves every other byte alone", "[protocol]") {
  FrameHeader h;
  h.sequence = 0;
  h.frame = 77;
  h.step = 123456789;
  h.payload_length = 3;
  h.kind = FrameKind::stream_jpeg;
  const auto head = encode_header(h);
  std::vector<std::uint8_t> frame(head.begin(), head.end());
  frame.insert(frame.end(), {0xFF, 0xD8, 0x01});
  const auto before = frame;
  write_sequence(frame, 0xA1B2C3D4);
  auto back = decode_header(frame.data(), frame.size());
  REQUIRE(back);
  auto expected = h;
  expected.sequence = 0xA1B2C3D4;
  CHECK(*back == expected);
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (i < 8 || i >= 12) CHECK(frame[i] == before[i]);
  // The same as encoding the header with the number in the first place.
  const auto direct = encode_header(expected);
  CHECK(std::equal(direct.begin(), direct.end(), frame.begin()));
}
