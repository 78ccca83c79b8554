// libFuzzer harness: topology text (both formats). Only ParseError may escape parse_topology; a parsed
// topology is self-consistent (every strand's nucleotides exist, neighbours are in range).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset::trajectory;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Topology t;
  try {
    t = parse_topology(text, "fuzz.top");
  } catch (const ParseError&) {
    return 0;
  }
  const auto n = static_cast<std::int32_t>(t.size());
  for (std::size_t s = 0; s < t.strand_count(); ++s) {
    (void)t.sequence_5to3(s);
    for (std::int32_t id : t.strands[s].five_to_three)
      if (id < 0 || id >= n) std::abort();
  }
  for (std::int32_t i = 0; i < n; ++i)
    if (t.n3[i] >= n || t.n5[i] >= n || t.strand_of[i] < 0 ||
        t.strand_of[i] >= static_cast<std::int32_t>(t.strand_count()))
      std::abort();
  return 0;
}
