#pragma once
// Private: the simulated frames a scene draws, at continuous time, from one window of unwrapped frames.
#include <cstddef>
#include <optional>

#include "synopset/analysis/smoothed_trajectory.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::scene {

/// Raw (unwrapped) and time-smoothed frames at playback time t, in the same periodic images, from a
/// single SmoothedTrajectory: the raw frame comes from the smoothing window's own cached frames, so
/// asking for both reads no frame twice, and stepping to the next frame reads one new frame (issue 20:
/// switching one window between radius 0 and R re-read about 2R frames per image). Not thread-safe.
class FrameWindow {
 public:
  FrameWindow(const trajectory::Topology& topology, analysis::FrameProvider provider);

  /// The unwrapped frame at time t (clamped to the trajectory; interpolated between floor(t) and
  /// floor(t) + 1, SPEC §3), without smoothing.
  void raw_at(double t, trajectory::Frame& raw);
  /// The same raw frame, and the frame smoothed over `radius` frames (>= 0) in the same images.
  void raw_and_smoothed_at(double t, int radius, trajectory::Frame& raw, trajectory::Frame& smoothed);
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
