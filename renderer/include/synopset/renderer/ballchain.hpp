#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// Ballchain input for one chain (SPEC §4): control points with their nucleotide coordinate, a
/// radius, colours per nucleotide, and shading/colour-scheme blends. Used by levels 1-5 and the
/// transitions between them.
struct ChainSpec {
  std::vector<glm::vec3> points;  ///< control points, world units, >= 1
  std::vector<float> c;           ///< nucleotide coordinate of each point, non-decreasing, same size
  bool smooth = true;             ///< true: Catmull-Rom spline through the points; false: straight
                                  ///< segments with sharp bends (schematics)
  float radius = 1.0f;            ///< world units
  std::vector<Rgba8> inside;      ///< per nucleotide c = 0, 1, ...: inside (identity) colour
  std::vector<Rgba8> contour;     ///< per nucleotide: contour (status) colour; same size as inside
  /// per colour entry: the global nucleotide index it stands for (picking); missing entries are -1
  std::vector<std::int32_t> nucleotides;
  float shade3d = 1.0f;         ///< 0 flat .. 1 3D
  float sequential_mix = 0.0f;  ///< 0 per-nucleotide, 1 progress-bar scheme (transitions pre-blend)
  float u0 = 0.0f, u1 = 1.0f;   ///< this chain's part of the sequential bar
  float halo = 1.0f;
  float depth_scale = 1.0f;  ///< 1 round spheres .. 0.02 flat discs (see ChainParams)
  bool square_ends = false;  ///< cut at the end points (no round caps; see ChainParams)
};

/// Sphere density and culling.
struct BallchainOptions {
  float spacing = 0.6f;          ///< sphere spacing as a fraction of the radius
  float min_spacing_px = 0.75f;  ///< never closer than this on screen (tiny, far-away chains)
  bool cull = true;              ///< drop spheres outside the view frustum
};

/// Samples the chain's spline with impostor spheres dense enough to look solid and appends them,
/// their chain entry and colours to `out`. Pure (no GL).
void append_ballchain(const ChainSpec& chain, const View& view, DrawLayer& out,
                      const BallchainOptions& options = {});

/// The spline itself (for tests and transitions): points along the chain at arc-length spacing
/// `step` (world units), with their c. Straight chains give exact polyline points.
struct SplineSample {
  glm::vec3 p;
  float c;
  glm::vec3 tangent;  ///< unit
};
std::vector<SplineSample> sample_chain(const ChainSpec& chain, float step);

}  // namespace synopset::renderer
