#pragma once
#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// All-NT sizes and the base-colour distance (SPEC §4 level 6), world (oxDNA) units.
struct AllNtStyle {
  float backbone_radius = 0.22f;
  float backbone_stick_radius = 0.09f;
  float base_stick_radius = 0.07f;
  glm::vec3 base_semi_axes{0.30f, 0.18f, 0.08f};  ///< along a1, a2, a3
  /// A nucleotide whose ellipsoid's long semi-axis is smaller, in pixels of the internal resolution
  /// (the quality preset's), is drawn with the coarse unit meshes.
  float coarse_below_px = 8.0f;
  /// When every ellipsoid's long semi-axis is smaller than this (10^5 nucleotides seen whole), all are
  /// drawn with the tiny unit meshes.
  float tiny_below_px = 2.0f;
  float base_offset = 0.25f;  ///< base ellipsoid centre = r + base_offset a1
  /// Closer to the eye than this, a base ellipsoid shows its base type colour instead of its status.
  float base_colour_distance = 25.0f;
};

/// Instance counts of an All-NT build (for tests and benchmarks).
struct AllNtCounts {
  std::size_t backbone_spheres = 0, backbone_sticks = 0, base_ellipsoids = 0, base_sticks = 0;
  std::size_t base_coloured = 0;  ///< ellipsoids showing the base type colour
};

/// Appends All-NT geometry to `layer`: backbone spheres (strand colour, impostor spheres with one chain
/// per strand), then two mesh batches, ellipsoids (meshes[0]) and sticks (meshes[1]): sticks along the
/// backbone (strand colour, broken like the snakes), base ellipsoids oriented by a1/a3 and sticks to them
/// (status colour; ellipsoids near the eye show the base type colour). `growth` in [0, 1] scales the
/// nucleotide parts out of the backbone (5 -> 6 transition; 1 = full size). Instances outside the view
/// are culled.
AllNtCounts append_all_nt(const Scene& scene, const View& view, float growth, DrawLayer& layer,
                          const AllNtStyle& style = {});

}  // namespace synopset::renderer
