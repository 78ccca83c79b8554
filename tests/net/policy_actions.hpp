#pragma once
// Helpers of the StreamPolicy tests (stream_policy_test.cpp, lockstep_test.cpp): actions by kind, and a
// rendered frame as the render path hands it back.
#include <cstdint>
#include <memory>
#include <vector>

#include "stream_policy.hpp"
#include "synopset/protocol/frame_header.hpp"

namespace synopset::net::test_support {

/// The actions of kind T, in order.
template <typename T>
std::vector<T> all(const Actions& actions) {
  std::vector<T> out;
  for (const auto& a : actions)
    if (const auto* x = std::get_if<T>(&a)) out.push_back(*x);
  return out;
}

/// A rendered frame as the render path hands it back: a header with sequence 0 and a payload.
inline std::shared_ptr<std::vector<std::uint8_t>> frame_bytes() {
  protocol::FrameHeader h;
  h.payload_length = 2;
  const auto head = protocol::encode_header(h);
  auto out = std::make_shared<std::vector<std::uint8_t>>(head.begin(), head.end());
  out->push_back(0xFF);
  out->push_back(0xD8);
  return out;
}

}  // namespace synopset::net::test_support
