#pragma once
// Picking (issue 22): which nucleotide the image shows at a pixel, from the draw list the GPU drew.
#include <cstdint>
#include <optional>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// What an image shows at one pixel.
struct PickResult {
  bool hit = false;              ///< a primitive covers the pixel (false: background)
  std::int32_t nucleotide = -1;  ///< global index of the nucleotide drawn there; -1: none
  /// Where the Progress Bar's sequential colours are drawn (level 1; from 1 -> 2 on, every piece is a
  /// strand and names its nucleotides): the part of the bar at the pixel (correct, single, unbonded or
  /// incorrect; single_bonded is in the incorrect part), and `nucleotide` is -1 (no nucleotide order).
  std::optional<Status> band;
  float depth = 0.0f;  ///< view depth of the surface hit (world units)
};

/// The surface nearest the eye at pixel (x, y) of `list`'s image (pixels, origin top-left, +y down; the
/// centre of the pixel containing (x, y) is sampled), found as the GPU finds it: impostor spheres by the
/// fragment shader's ray / sphere (flattened ellipsoid) test, square chain ends cut at the same c, the
/// colour entry chosen by the same rounding of c; unit meshes under their transforms (exact spheres and
/// open cylinders: their tessellation differs only at silhouettes); only what lies between the near and
/// far planes. Layers cross-fade during transitions: the nearest hit of the most opaque layer that has
/// one (the later layer on a tie). Pure, any thread; O(primitives).
PickResult pick_draw_list(const DrawList& list, double x, double y);

/// build_draw_list(scene) then pick_draw_list: what render(scene) shows at (x, y). Throws like
/// build_draw_list.
PickResult pick(const Scene& scene, double x, double y);

}  // namespace synopset::renderer
