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

void FrameWindow::raw_at(double t, trajectory::Frame& raw) {
  // Radius 0 moves and trims the window to the frames at t; the raw frame is then read from it, exactly
  // as raw_and_smoothed_at gives it.
  smooth_->set_radius(0);
  smooth_->at_time_into(t, scratch_);
  unwrapped_at(t, raw);
}

void FrameWindow::raw_and_smoothed_at(double t, int radius, trajectory::Frame& raw,
                                      trajectory::Frame& smoothed) {
  smooth_->set_radius(radius);
  smooth_->at_time_into(t, smoothed);
  unwrapped_at(t, raw);  // the window just read holds floor(t) and floor(t) + 1: no read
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
