#pragma once
// Which data a level needs (SPEC §3, §4): pure rules of the scene pipeline.

namespace synopset::scene {

/// True when the level draws simulated positions: levels above 4 (the 4 -> 5 transition on). At 4 and
/// below the schematics need only the design structure, so no trajectory window is read.
bool draws_simulation(double level);

/// True when the level draws time-smoothed backbone sites: the Precise Snakes and the transitions
/// into and out of them, (4, 6).
bool draws_smoothed_sites(double level);

/// Smoothing radius in frames: the full radius (analysis::kDefaultSmoothingRadius) up to level 5,
/// shrinking linearly (rounded) to 0 over the 5 -> 6 transition, 0 from 6 on.
int smoothing_radius(double level);

}  // namespace synopset::scene
