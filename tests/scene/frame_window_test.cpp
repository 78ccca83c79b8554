// The frame window: frames smoothed over a radius that may change per image, one new frame read per step.
#include <cmath>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "frame_window.hpp"
#include "synopset/analysis/display.hpp"
#include "synopset/scene/levels.hpp"

using namespace synopset;
namespace tr = synopset::trajectory;

namespace {

tr::Topology two_strands() {
  return tr::parse_topology("20 2 5->3\nACGTACGTAC\nGTACGTACGT\n", "two.top");
}

/// Frame f: strands along x drifting along y (no box crossing, so unwrapped = as written).
tr::Frame make_frame(const tr::Topology& top, int f) {
  tr::Frame fr;
  fr.step = 1000 * f;
  fr.box = glm::dvec3(100.0);
  fr.columns = 9;
  fr.resize(top.size());
  for (std::size_t i = 0; i < top.size(); ++i) {
    const int s = top.strand_of[i], k = top.index_in_strand[i];
    fr.r[i] = glm::dvec3(20.0 + 0.7 * k, 30.0 + 1.5 * s + 0.05 * f, 40.0 + 0.3 * std::sin(0.7 * f + k));
    fr.a1[i] = glm::dvec3(0, 1, 0);
    fr.a3[i] = glm::dvec3(1, 0, 0);
  }
  return fr;
}

/// In-memory frames behind a provider that counts reads.
struct Frames {
  std::vector<tr::Frame> frames;
  std::size_t reads = 0;
  analysis::FrameProvider provider() {
    return {[this] { return frames.size(); },
            [this](std::size_t f, tr::Frame& out) {
              ++reads;
              out = frames.at(f);
            },
            nullptr};
  }
};

Frames make_frames(const tr::Topology& top, int n) {
  Frames d;
  for (int f = 0; f < n; ++f) d.frames.push_back(make_frame(top, f));
  return d;
}

double max_distance(const tr::Frame& a, const tr::Frame& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::length(a.r[i] - b.r[i]));
  return m;
}

}  // namespace

TEST_CASE("stepping through the Snakes reads one new frame per image", "[scene][smoothing]") {
  const auto top = two_strands();
  Frames data = make_frames(top, 80);
  scene::FrameWindow window(top, data.provider());
  tr::Frame smoothed;
  window.at(30.0, 12, smoothed);
  CHECK(data.reads == 25);  // the window [18, 42] once
  for (int f = 31; f < 50; ++f) {
    const std::size_t before = data.reads;
    window.at(f, 12, smoothed);
    INFO("frame " << f);
    CHECK(data.reads - before == 1);
    // The smoothed frame is the window mean.
    glm::dvec3 mean(0.0);
    for (int k = f - 12; k <= f + 12; ++k) mean += data.frames[std::size_t(k)].r[3];
    CHECK(glm::length(smoothed.r[3] - mean / 25.0) < 1e-9);
  }
  // Sub-frame times between the same frames read at most the one frame entering the window.
  const std::size_t before = data.reads;
  window.at(49.5, 12, smoothed);
  CHECK(data.reads - before <= 1);
}

TEST_CASE("playing at fractional levels reads one new frame per image, also while 5 -> 6 runs",
          "[scene][smoothing]") {
  // A level held during playback keeps its radius; a transition changes it from image to image. Reads
  // must not grow per frame either way (the window's cached frames carry over).
  const auto top = two_strands();
  for (double level : {4.5, 5.0, 5.2, 5.5, 5.9, 6.0, 6.5}) {
    Frames data = make_frames(top, 80);
    scene::FrameWindow window(top, data.provider());
    tr::Frame out;
    const int r = scene::smoothing_radius(level);
    window.at(20.25, r, out);  // between frames 20 and 21
    CHECK(data.reads == std::size_t(2 * r + 2));
    for (int f = 21; f < 40; ++f) {
      const std::size_t before = data.reads;
      window.at(f + 0.25, r, out);
      INFO("level " << level << " frame " << f);
      CHECK(data.reads - before <= 1);
    }
  }
  // 5 -> 6 while playing: the radius shrinks from 12 to 0, one image per frame: no image reads more than
  // the frame entering the window, and the whole transition reads no more than one frame per image.
  Frames data = make_frames(top, 80);
  scene::FrameWindow window(top, data.provider());
  tr::Frame out;
  window.at(20.0, 12, out);
  const std::size_t start = data.reads;
  for (int k = 1; k <= 25; ++k) {
    const std::size_t before = data.reads;
    window.at(20.0 + k, scene::smoothing_radius(5.0 + k / 25.0), out);
    INFO("image " << k);
    CHECK(data.reads - before <= 1);
    if (k == 25) CHECK(max_distance(out, data.frames[45]) == 0.0);  // level 6: the raw frame
  }
  CHECK(data.reads - start <= 25);
  // 6 -> 5 (the window grows again): at most the two frames at its ends per step of the radius, plus
  // the one entering it.
  for (int k = 1; k <= 12; ++k) {
    const std::size_t before = data.reads;
    window.at(45.0 + k, k, out);
    CHECK(data.reads - before <= 3);
  }
}

TEST_CASE("switching one smoothing window between radius 0 and 12 re-reads the window each image",
          "[scene][smoothing]") {
  // What the server's scene builder did before the frame window (issue 20): the cost being avoided.
  const auto top = two_strands();
  Frames data = make_frames(top, 80);
  analysis::SmoothedTrajectory smooth(top, data.provider());
  tr::Frame raw, smoothed;
  smooth.set_radius(12);
  smooth.at_time_into(30.0, smoothed);
  const std::size_t before = data.reads;
  for (int f = 31; f < 41; ++f) {
    smooth.set_radius(0);
    smooth.at_time_into(f, raw);
    smooth.set_radius(12);
    smooth.at_time_into(f, smoothed);
  }
  CHECK(data.reads - before > 10 * 15);
}

TEST_CASE("raw frames above level 6 read one frame per step and are the frames themselves",
          "[scene][smoothing]") {
  const auto top = two_strands();
  Frames data = make_frames(top, 40);
  scene::FrameWindow window(top, data.provider());
  tr::Frame raw;
  window.at(10.0, 0, raw);
  for (int f = 11; f < 30; ++f) {
    const std::size_t before = data.reads;
    window.at(f, 0, raw);
    CHECK(data.reads - before == 1);
    CHECK(max_distance(raw, data.frames[std::size_t(f)]) == 0.0);
  }
  window.at(29.5, 0, raw);
  tr::Frame expected;
  analysis::interpolate_frames_into(data.frames[29], data.frames[30], 0.5, expected);
  CHECK(max_distance(raw, expected) < 1e-12);
  window.reset();
  const std::size_t before = data.reads;
  window.at(29.0, 0, raw);
  CHECK(data.reads - before == 1);  // forgotten: read again
}
