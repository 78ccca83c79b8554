#include "synopset/analysis/smoothed_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/unwrap.hpp"

namespace synopset::analysis {
namespace {

// Running sums are recomputed from the cached frames after this many incremental updates, so rounding
// cannot accumulate over long playback.
constexpr std::size_t kRebuildEvery = 1024;
// Frames kept beyond the window on each side (cheap reversal of direction).
constexpr std::size_t kMargin = 2;

}  // namespace

FrameProvider provider_for(const trajectory::TrajectoryStore& store,
                           std::shared_ptr<parallel::ThreadBudget> readers) {
  return {[&store] { return store.frame_count(); },
          [&store](std::size_t f, trajectory::Frame& out) { store.read_frame(f, out); }, std::move(readers)};
}

SmoothedTrajectory::SmoothedTrajectory(const trajectory::Topology& topology, FrameProvider provider,
                                       int radius)
    : topology_(topology), provider_(std::move(provider)), radius_(std::max(radius, 0)) {}

SmoothedTrajectory::SmoothedTrajectory(const trajectory::Topology& topology,
                                       const trajectory::TrajectoryStore& store, int radius)
    : SmoothedTrajectory(topology, provider_for(store), radius) {}

void SmoothedTrajectory::set_radius(int radius) {
  radius_ = std::max(radius, 0);
}

// Frames [first, first + count), in parallel on the provider's readers when it has them.
std::vector<trajectory::Frame> SmoothedTrajectory::read_frames(std::size_t first, std::size_t count) {
  std::vector<trajectory::Frame> out(count);
  for (std::size_t k = 0; k < count && !spare_.empty(); ++k) {
    out[k] = std::move(spare_.back());
    spare_.pop_back();
  }
  spare_.clear();  // none kept beyond what is read
  auto read = [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) provider_.read(first + k, out[k]);
  };
  if (count > 1 && provider_.readers)
    parallel::parallel_for(*provider_.readers, count, 1, read);
  else
    read(0, count);
  return out;
}

// Appends the next `count` frames, each unwrapped against the one before it (the first of an empty
// cache is made whole and anchors the images).
void SmoothedTrajectory::append_frames(std::size_t count) {
  for (auto& f : read_frames(cache_first_ + cache_.size(), count)) {
    std::vector<glm::dvec3> centres;
    if (cache_.empty()) {
      make_strands_whole(topology_, f);
      strand_centres_into(topology_, f, centres);
    } else {
      unwrap_against(topology_, cache_centres_.back(), f, centres);
    }
    cache_.push_back(std::move(f));
    cache_centres_.push_back(std::move(centres));
  }
}

// Prepends the `count` frames before the cache, each unwrapped against the one after it.
void SmoothedTrajectory::prepend_frames(std::size_t count) {
  auto frames = read_frames(cache_first_ - count, count);
  for (std::size_t k = count; k-- > 0;) {
    std::vector<glm::dvec3> centres;
    unwrap_against(topology_, cache_centres_.front(), frames[k], centres);
    cache_.push_front(std::move(frames[k]));
    cache_centres_.push_front(std::move(centres));
    --cache_first_;
  }
}

// Makes the cache hold [lo, hi] (inclusive). Extends it when it touches the range; otherwise starts afresh
// at lo (new images, so the sums are dropped).
void SmoothedTrajectory::ensure_cached(std::size_t lo, std::size_t hi) {
  const bool empty = cache_.empty();
  const std::size_t first = cache_first_, last = first + cache_.size();  // [first, last)
  if (empty || hi + 1 < first || lo > last) {
    for (auto& f : cache_) recycle(std::move(f));
    cache_.clear();
    cache_centres_.clear();
    have_sums_ = false;
    cache_first_ = lo;
    append_frames(hi - lo + 1);
    return;
  }
  if (cache_first_ > lo) prepend_frames(cache_first_ - lo);
  if (cache_first_ + cache_.size() <= hi) append_frames(hi + 1 - cache_first_ - cache_.size());
}

void SmoothedTrajectory::trim_cache(std::size_t lo, std::size_t hi) {
  while (!cache_.empty() && cache_first_ + kMargin < lo) {
    recycle(std::move(cache_.front()));
    cache_.pop_front();
    cache_centres_.pop_front();
    ++cache_first_;
  }
  while (!cache_.empty() && cache_first_ + cache_.size() > hi + kMargin + 1) {
    recycle(std::move(cache_.back()));
    cache_.pop_back();
    cache_centres_.pop_back();
  }
}

// Keeps a dropped frame's buffers for the next read, at most as many as the cache held (memory stays
// bounded by the window).
void SmoothedTrajectory::recycle(trajectory::Frame&& f) {
  if (spare_.size() < cache_.size()) spare_.push_back(std::move(f));
}

void SmoothedTrajectory::add_to_sums(std::size_t frame, double sign) {
  const trajectory::Frame& f = cached(frame);
  for (std::size_t i = 0; i < f.size(); ++i) {
    sum_r_[i] += sign * f.r[i];
    sum_a1_[i] += sign * f.a1[i];
    sum_a3_[i] += sign * f.a3[i];
  }
}

// Moves the summed window to [lo, hi] (both cached, and so is the old window when it overlaps).
void SmoothedTrajectory::set_window(std::size_t lo, std::size_t hi) {
  const bool overlap = have_sums_ && lo <= win_hi_ && hi >= win_lo_;
  if (!overlap || ++updates_since_rebuild_ > kRebuildEvery) {
    const std::size_t n = topology_.size();
    sum_r_.assign(n, glm::dvec3(0.0));
    sum_a1_.assign(n, glm::dvec3(0.0));
    sum_a3_.assign(n, glm::dvec3(0.0));
    for (std::size_t f = lo; f <= hi; ++f) add_to_sums(f, 1.0);
    updates_since_rebuild_ = 0;
  } else {
    for (std::size_t f = win_lo_; f < lo; ++f) add_to_sums(f, -1.0);
    for (std::size_t f = hi + 1; f <= win_hi_; ++f) add_to_sums(f, -1.0);
    for (std::size_t f = lo; f < win_lo_; ++f) add_to_sums(f, 1.0);
    for (std::size_t f = win_hi_ + 1; f <= hi; ++f) add_to_sums(f, 1.0);
  }
  win_lo_ = lo;
  win_hi_ = hi;
  have_sums_ = true;
}

const trajectory::Frame& SmoothedTrajectory::smoothed(std::size_t frame) {
  const std::size_t n = provider_.count();
  if (frame >= n)
    throw std::out_of_range("SmoothedTrajectory::smoothed: frame " + std::to_string(frame) + " of " +
                            std::to_string(n));
  const auto r = static_cast<std::size_t>(radius_);
  const std::size_t lo = frame >= r ? frame - r : 0, hi = std::min(n - 1, frame + r);
  // The old window must stay cached until it has been subtracted.
  const bool overlap = have_sums_ && lo <= win_hi_ && hi >= win_lo_;
  if (overlap)
    ensure_cached(std::min(lo, win_lo_), std::max(hi, win_hi_));
  else
    ensure_cached(lo, hi);
  set_window(lo, hi);
  trim_cache(lo, hi);
  const trajectory::Frame& centre = cached(frame);
  const double inv = 1.0 / static_cast<double>(hi - lo + 1);
  out_.step = centre.step;
  out_.box = centre.box;
  out_.energy = centre.energy;
  out_.has_energy = centre.has_energy;
  out_.columns = centre.columns;
  out_.resize(centre.size());
  for (std::size_t i = 0; i < centre.size(); ++i) {
    out_.r[i] = sum_r_[i] * inv;
    out_.a1[i] = sum_a1_[i];
    out_.a3[i] = sum_a3_[i];
    orthonormalise(out_.a1[i], out_.a3[i]);
  }
  return out_;
}

const trajectory::Frame& SmoothedTrajectory::unwrapped(std::size_t frame) {
  const std::size_t n = provider_.count();
  if (frame >= n)
    throw std::out_of_range("SmoothedTrajectory::unwrapped: frame " + std::to_string(frame) + " of " +
                            std::to_string(n));
  // Extending keeps the images of the cached frames (and the sums) valid.
  if (!cache_.empty() && frame + 1 >= cache_first_ && frame <= cache_first_ + cache_.size())
    ensure_cached(std::min(frame, cache_first_), std::max(frame, cache_first_ + cache_.size() - 1));
  else
    ensure_cached(frame, frame);
  unwrapped_out_ = cached(frame);
  return unwrapped_out_;
}

void SmoothedTrajectory::at_time_into(double t, trajectory::Frame& out) {
  const std::size_t n = provider_.count();
  if (n == 0) throw std::out_of_range("SmoothedTrajectory::at_time_into: no frames");
  t = std::clamp(t, 0.0, static_cast<double>(n - 1));
  const auto i = static_cast<std::size_t>(std::floor(t));
  const double w = t - static_cast<double>(i);
  if (i + 1 >= n || w == 0.0) {
    out = smoothed(i);
    return;
  }
  tmp_a_ = smoothed(i);
  tmp_b_ = smoothed(i + 1);
  interpolate_frames_into(tmp_a_, tmp_b_, w, out);
}

}  // namespace synopset::analysis
