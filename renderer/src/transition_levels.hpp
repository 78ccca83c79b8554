#pragma once
// Levels 5-7 and the six transitions (private; dispatch.cpp maps levels to them).
#include <vector>

#include "level5_precise_snakes.hpp"
#include "representation.hpp"
#include "synopset/renderer/draw_list.hpp"

namespace synopset::renderer::detail {

const Representation& precise_snakes_representation();
const Representation& all_nt_representation();
const Representation& atomistic_representation();

/// Transition k -> k+1 at progress t (TransitionBuilder).
void build_transition(int k, float t, const Scene& scene, const View& view, DrawList& out);
/// The 3 -> 4 view: from the fixed front camera to the orbit camera (ViewBuilder).
View transition_view_3to4(const Scene& scene, float level);
/// The 4 -> 5 view: camera aim and distance interpolated (ViewBuilder).
View transition_view_4to5(const Scene& scene, float level);

/// Sphere spacing floor of the snakes, output pixels: far away (large structures) tubes are a few
/// pixels wide and closer spheres add overdraw and vertex work but nothing visible.
inline constexpr float kSnakeMinSpacingPx = 1.5f;

/// One Ballchain layer of snakes: per-strand chains (one point per nucleotide) cut at breaks, the
/// heatbar colouring, `break_after` = the links broken in the target (flags per strand and point;
/// nullptr: cut where a link is longer than the break distance).
void add_snake_layer(const Scene& scene, const View& view, const std::vector<StrandChain>& chains,
                     const std::vector<std::vector<std::uint8_t>>* break_after, float opacity, DrawList& out,
                     float min_spacing_px = kSnakeMinSpacingPx);
/// Break flags of the snakes' target geometry: flags[s][j] = 1 when the link j -> j+1 of strand s
/// is longer than the break distance.
std::vector<std::vector<std::uint8_t>> snake_breaks(const std::vector<StrandChain>& chains);

}  // namespace synopset::renderer::detail
