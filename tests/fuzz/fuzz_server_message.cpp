// libFuzzer harness: a server message, as a client reads it: JSON text (parse_server_message never
// throws; a parsed message round-trips through to_json) and the 40-byte binary frame header.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "synopset/protocol/frame_header.hpp"
#include "synopset/protocol/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset::protocol;
  if (const auto header = decode_header(data, size)) {
    const auto bytes = encode_header(*header);
    const auto back = decode_header(bytes.data(), bytes.size());
    if (!back || !(*back == *header)) std::abort();
  }
  const auto parsed = parse_server_message(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!parsed) return 0;
  const auto again = parse_server_message(to_json(*parsed.message));
  if (!again || std::strcmp(type_name(*again.message), type_name(*parsed.message)) != 0) std::abort();
  return 0;
}
