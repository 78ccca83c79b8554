#pragma once
#include <filesystem>

#include "synopset/demo/tile.hpp"

namespace synopset::demo {

/// Writes the tile's Schematic-2D (`.finalShape`) and Schematic-3D (`.finalShape3D`) layouts (SPEC §2):
/// one tab-separated line per strand, `id` then `k x y z` groups at the strand's corners.
void write_layouts(const std::filesystem::path& file2d, const std::filesystem::path& file3d,
                   const Tile& tile);

}  // namespace synopset::demo
