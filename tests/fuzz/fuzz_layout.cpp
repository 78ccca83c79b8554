// libFuzzer harness: `.finalShape` / `.finalShape3D` layout text, parsed and resolved against a fixed
// topology shape (Snodin's plane: a 384-nt scaffold and 12 staples of 32). Only LayoutError may escape.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "synopset/renderer/layout.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset::renderer;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const std::vector<StrandShape> shapes = [] {
    std::vector<StrandShape> s{{1, 384, true}};
    for (int id = 2; id <= 13; ++id) s.push_back({id, 32, true});
    return s;
  }();
  try {
    const LayoutFile file = parse_layout(text, "fuzz.finalShape");
    const Layout layout = resolve_layout(file, shapes);
    (void)layout3d_to_world(layout, 20.0f);
    (void)fit_layout2d(layout, 320, 180);
  } catch (const LayoutError&) {
  }
  return 0;
}
