#pragma once
// Which data a level needs (SPEC §3, §4): pure rules of the scene pipeline.

namespace synopset::scene {

/// True when the level draws simulated positions: levels above 4 (the 4 -> 5 transition on). At 4 and
/// below the schematics need only the design structure, so no trajectory window is read.
bool draws_simulation(double level);

/// Smoothing radius in frames of the simulated positions every layer of the level is drawn from: the
/// full radius (analysis::kDefaultSmoothingRadius) on (4, 5] (the Precise Snakes and the morph into
/// them), shrinking linearly (rounded) to 0 over the 5 -> 6 transition, where the snakes and the
/// nucleotides growing out of them share it; 0 (raw) from 6 on, and at 4 and below (nothing simulated).
int smoothing_radius(double level);

}  // namespace synopset::scene
