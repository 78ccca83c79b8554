#include "frame_window.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "synopset/analysis/display.hpp"

namespace synopset::scene {

FrameWindow::FrameWindow(const trajectory::Topology& topology, analysis::FrameProvider provider)
    : topology_(topology), provider_(std::move(provider)) {
  reset();
}

void FrameWindow::reset() {
  smooth_.emplace(topology_, provider_, 0);
}

void FrameWindow::at(double t, int radius, trajectory::Frame& out) {
  smooth_->set_radius(radius);
  if (radius > 0) {
    smooth_->at_time_into(t, out);
    return;
  }
  // Radius 0 moves and trims the window to the frames at t; the frame is then copied from the cache,
  // exact (the running sums would round).
  smooth_->at_time_into(t, scratch_);
  unwrapped_at(t, out);
}

void FrameWindow::unwrapped_at(double t, trajectory::Frame& out) {
  const std::size_t n = provider_.count();
  if (n == 0) throw std::out_of_range("FrameWindow: no frames");
  t = std::clamp(t, 0.0, static_cast<double>(n - 1));
  const auto i = static_cast<std::size_t>(std::floor(t));
  const double w = t - static_cast<double>(i);
  if (i + 1 >= n || w == 0.0) {
    out = smooth_->unwrapped(i);
    return;
  }
  a_ = smooth_->unwrapped(i);
  b_ = smooth_->unwrapped(i + 1);
  analysis::interpolate_frames_into(a_, b_, w, out);
}

}  // namespace synopset::scene
