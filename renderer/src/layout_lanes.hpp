#pragma once
// Private: lanes for generated 2D layouts (issue 18), so strands that share a helix run side by side
// instead of on top of each other, and their crossovers do not cut through one another.
#include "synopset/renderer/layout.hpp"

namespace synopset::renderer::detail {

/// Moves every segment of the layout's x, y polylines sideways onto a lane: segments that run along
/// one another (parallel, closer than a helix, overlapping) get different lanes `lane_width` apart; a
/// segment takes the side its strand's neighbouring segments leave towards (the side of its
/// crossovers), longer segments the lanes nearer the shared axis, so the crossovers of the long ones
/// (scaffold) pass only ends of the short ones (staples). Corners are where the moved lines meet.
void assign_lanes(Layout& layout, float lane_width);

/// Pulls strand ends (their first and last control points) back along their segment until that
/// segment crosses no other: a strand's free end carries no structure, so it never has to cut through.
void retract_crossing_ends(Layout& layout);

}  // namespace synopset::renderer::detail
