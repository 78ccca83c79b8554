#include "layout_files.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace synopset::demo {
namespace {

struct Corner {
  std::int32_t k;  // index within the strand (file order)
  int helix, bp;
  bool scaffold;
};

// The rows where a strand turns: its ends and both sides of every crossover.
std::vector<Corner> corners(const Tile& tile, std::int32_t first, std::int32_t length) {
  std::vector<Corner> out;
  const auto& sites = tile.sites();
  const bool scaffold = tile.strand_of()[static_cast<std::size_t>(first)] == 0;
  for (std::int32_t k = 0; k < length; ++k) {
    const auto& s = sites[static_cast<std::size_t>(first + k)];
    const bool turn_before = k == 0 || sites[static_cast<std::size_t>(first + k - 1)].helix != s.helix;
    const bool turn_after =
        k + 1 == length || sites[static_cast<std::size_t>(first + k + 1)].helix != s.helix;
    if (turn_before || turn_after) out.push_back({k, s.helix, s.bp, scaffold});
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void write_lines(const std::filesystem::path& path, const Tile& tile, bool three_d) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  const double h_max = tile.helices() - 1, bp_max = tile.helix_bp() - 1;
  for (std::size_t s = 0; s < tile.strands().size(); ++s) {
    const auto [first, length] = tile.strands()[s];
    out << s + 1;
    for (const Corner& c : corners(tile, first, length)) {
      double x, y, z;
      if (three_d) {  // the helix axis, scaffold and staples a little apart so both tubes show
        const glm::dvec3 p = tile.axis_point(c.helix, c.bp);
        x = p.x;
        y = p.y;
        z = c.scaffold ? -0.35 : 0.35;
      } else {  // [-0.9, 0.9]^2, helix 0 on top; staples drawn a quarter spacing toward their partner helix
        x = -0.9 + 1.8 * c.bp / (bp_max > 0 ? bp_max : 1);
        y = 0.9 - 1.8 * c.helix / (h_max > 0 ? h_max : 1);
        if (!c.scaffold) y += (c.helix % 2 == 0 ? -0.25 : 0.25) * 1.8 / (h_max > 0 ? h_max : 1);
        z = -0.1;
      }
      out << '\t' << c.k << '\t' << num(x) << '\t' << num(y) << '\t' << num(z);
    }
    out << '\n';
  }
  if (!out.flush()) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace

void write_layouts(const std::filesystem::path& file2d, const std::filesystem::path& file3d,
                   const Tile& tile) {
  write_lines(file2d, tile, false);
  write_lines(file3d, tile, true);
}

}  // namespace synopset::demo
