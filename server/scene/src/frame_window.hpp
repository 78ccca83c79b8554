#pragma once
// Private: the simulated frame a scene draws, at continuous time, from one window of unwrapped frames.
#include <optional>

#include "synopset/analysis/smoothed_trajectory.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::scene {

/// The frame at playback time t smoothed over a radius that may change from image to image (the
/// 5 -> 6 transition shrinks it), from a single SmoothedTrajectory whose cached frames carry over:
/// stepping to the next frame at a fixed radius reads one new frame, shrinking the radius reads none,
/// growing it by one reads at most two (issue 20: switching one window between radius 0 and R re-read
/// about 2R frames per image). Not thread-safe.
class FrameWindow {
 public:
  FrameWindow(const trajectory::Topology& topology, analysis::FrameProvider provider);

  /// The unwrapped frame at time t (clamped to the trajectory; interpolated between floor(t) and
  /// floor(t) + 1, SPEC §3), smoothed over `radius` frames; radius 0 gives the unwrapped frames
  /// exactly (no running sums).
  void at(double t, int radius, trajectory::Frame& out);
  /// Forgets the cached frames (the trajectory was re-indexed: frame numbers changed meaning).
  void reset();

 private:
  void unwrapped_at(double t, trajectory::Frame& out);
  const trajectory::Topology& topology_;
  analysis::FrameProvider provider_;
  std::optional<analysis::SmoothedTrajectory> smooth_;
  trajectory::Frame a_, b_, scratch_;
};

}  // namespace synopset::scene
