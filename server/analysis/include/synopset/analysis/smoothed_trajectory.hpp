#pragma once
#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/parallel/thread_budget.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis {

/// Where SmoothedTrajectory gets frames: the current frame count and a reader (may throw ParseError).
struct FrameProvider {
  std::function<std::size_t()> count;
  std::function<void(std::size_t frame, trajectory::Frame& out)> read;
  /// When set, frames needed at once (a jump needs 2R + 1) are read in parallel on these workers, and
  /// `read` must be safe to call from several threads. Parsing dominates a jump at 10^5 nucleotides.
  std::shared_ptr<parallel::ThreadBudget> readers;
};

/// A provider reading from a store (which must outlive it), in parallel on `readers` when given.
FrameProvider provider_for(const trajectory::TrajectoryStore& store,
                           std::shared_ptr<parallel::ThreadBudget> readers = nullptr);

/// Default smoothing radius in frames (SPEC §3; the paper's 12).
inline constexpr int kDefaultSmoothingRadius = 12;

/// Unwrapped and time-smoothed frames near a playhead (SPEC §3). Keeps a cache of unwrapped frames
/// around the last requested frame and running sums over the window [i - R, i + R] clipped to the
/// trajectory, so stepping to i +- 1 reads one new frame; a jump re-reads 2R + 1 frames. All frames in the
/// cache are in the same periodic images (continuity by strand centre, strands made whole); after a
/// jump the images are re-anchored, which display wrapping hides. Smoothed r is the window mean; a1/a3
/// are the normalised, re-orthonormalised window means; step and box are frame i's. Not thread-safe (one
/// per playback session). Frame counts are read from the provider on each call, so a growing
/// trajectory widens windows near its end.
class SmoothedTrajectory {
 public:
  SmoothedTrajectory(const trajectory::Topology& topology, FrameProvider provider,
                     int radius = kDefaultSmoothingRadius);
  /// Same, reading from a store.
  SmoothedTrajectory(const trajectory::Topology& topology, const trajectory::TrajectoryStore& store,
                     int radius = kDefaultSmoothingRadius);

  /// Changes R (>= 0; 0 = no smoothing). Keeps the cached frames.
  void set_radius(int radius);
  int radius() const { return radius_; }

  /// Smoothed frame i (< count). The reference stays valid until the next non-const call.
  const trajectory::Frame& smoothed(std::size_t frame);
  /// Unwrapped (not smoothed) frame i, in the same images as smoothed(). Valid until the next call.
  const trajectory::Frame& unwrapped(std::size_t frame);
  /// Playback at continuous time `t` in frames (clamped to [0, count - 1]): interpolates between
  /// frames floor(t) and floor(t) + 1, smoothed when radius > 0 (SPEC §3 sub-frame interpolation).
  void at_time_into(double t, trajectory::Frame& out);

 private:
  void ensure_cached(std::size_t lo, std::size_t hi);
  std::vector<trajectory::Frame> read_frames(std::size_t first, std::size_t count);
  void append_frames(std::size_t count);
  void prepend_frames(std::size_t count);
  void add_to_sums(std::size_t frame, double sign);
  void set_window(std::size_t lo, std::size_t hi);
  void trim_cache(std::size_t lo, std::size_t hi);
  void recycle(trajectory::Frame&& f);
  const trajectory::Frame& cached(std::size_t frame) const { return cache_[frame - cache_first_]; }

  const trajectory::Topology& topology_;
  FrameProvider provider_;
  int radius_;
  std::deque<trajectory::Frame> cache_;  // unwrapped frames cache_first_ .. cache_first_ + size - 1
  std::deque<std::vector<glm::dvec3>> cache_centres_;
  std::size_t cache_first_ = 0;
  std::size_t win_lo_ = 0, win_hi_ = 0;  // window in the sums, inclusive; meaningless when !have_sums_
  bool have_sums_ = false;
  std::size_t updates_since_rebuild_ = 0;
  std::vector<glm::dvec3> sum_r_, sum_a1_, sum_a3_;
  // Frames dropped from the cache, whose buffers the next reads fill again: at 10^5 nt a frame is 12 MB
  // that would otherwise be allocated, zeroed and faulted in for every frame played.
  std::vector<trajectory::Frame> spare_;
  trajectory::Frame out_, unwrapped_out_, tmp_a_, tmp_b_;
};

}  // namespace synopset::analysis
