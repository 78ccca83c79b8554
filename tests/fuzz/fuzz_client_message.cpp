// libFuzzer harness: a client WebSocket text message. parse_client_message never throws; a parsed
// message serialises to JSON that parses back to the same type.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "synopset/protocol/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset::protocol;
  const auto parsed = parse_client_message(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!parsed) return 0;
  const auto again = parse_client_message(to_json(*parsed.message));
  if (!again || std::strcmp(type_name(*again.message), type_name(*parsed.message)) != 0) std::abort();
  return 0;
}
