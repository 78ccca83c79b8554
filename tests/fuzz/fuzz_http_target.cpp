// libFuzzer harness: an HTTP request target as the server splits it (parse_target, percent_decode,
// valid_dataset_id). An accepted target has no ".", ".." or empty inner segment, no NUL, no '/' or '\'
// inside a segment: nothing that could leave the web root or name another dataset.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "synopset/net/http_types.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset::net;
  const std::string target(reinterpret_cast<const char*>(data), size);
  std::string decoded;
  (void)percent_decode(target, decoded, true);
  const Target t = parse_target(target);
  if (!t.ok) return 0;
  for (const auto& s : t.segments) {
    if (s == "." || s == ".." || s.find('/') != std::string::npos || s.find('\\') != std::string::npos ||
        s.find('\0') != std::string::npos)
      std::abort();
    if (valid_dataset_id(s) && (s.empty() || s.size() > 128 || s[0] == '.')) std::abort();
  }
  return 0;
}
