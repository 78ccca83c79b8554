// Unwrapping, temporal smoothing, sub-frame interpolation, display wrapping and break flags.
#include <catch2/catch.hpp>
#include <cmath>
#include <condition_variable>
#include <mutex>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/smoothed_trajectory.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

constexpr double kBox = 20.0;

// Two strands of 10 nucleotides, straight along x, 0.7 apart.
tr::Topology two_strands() {
  return tr::parse_topology("20 2 5->3\nACGTACGTAC\nGTACGTACGT\n", "two.top");
}

// Frame f of a motion: strand s's nucleotide k at base(s) + (0.7 k, 0, 0) + motion(f).
tr::Frame make_frame(const tr::Topology& top, std::int64_t f, glm::dvec3 motion) {
  tr::Frame fr;
  fr.step = 1000 * f;
  fr.box = glm::dvec3(kBox);
  fr.columns = 9;
  fr.resize(top.size());
  for (std::size_t i = 0; i < top.size(); ++i) {
    const int s = top.strand_of[i], k = top.index_in_strand[i];
    fr.r[i] = glm::dvec3(2.0 + 0.7 * k, 5.0 + 1.5 * s, 7.0) + motion;
    fr.a1[i] = glm::normalize(glm::dvec3(0.1 * std::sin(0.3 * f + k), 1.0, 0.0));
    fr.a3[i] = glm::dvec3(1, 0, 0);
    glm::dvec3 a1 = fr.a1[i];
    orthonormalise(a1, fr.a3[i]);
  }
  return fr;
}

// A provider over in-memory frames, counting reads.
struct Frames {
  std::vector<tr::Frame> frames;
  std::size_t reads = 0;
  FrameProvider provider() {
    return {[this] { return frames.size(); },
            [this](std::size_t f, tr::Frame& out) {
              ++reads;
              out = frames.at(f);
            },
            nullptr};
  }
};

void wrap_each(tr::Frame& f) {
  for (auto& r : f.r) r -= f.box * glm::floor(r / f.box);
}

// Largest |a - b - shift| where shift is the per-nucleotide nearest box multiple of a - b.
double distance_modulo_box(const glm::dvec3& a, const glm::dvec3& b, glm::dvec3 box) {
  return glm::length(minimum_image(a - b, box));
}

}  // namespace

TEST_CASE("a constant structure survives smoothing exactly, ends included", "[smoothing]") {
  const auto top = two_strands();
  Frames data;
  for (int f = 0; f < 40; ++f) data.frames.push_back(make_frame(top, 0, glm::dvec3(0)));
  for (auto& fr : data.frames) fr.a1 = data.frames[0].a1;
  SmoothedTrajectory sm(top, data.provider(), 12);
  for (std::size_t f = 0; f < 40; ++f) {
    const tr::Frame& s = sm.smoothed(f);
    for (std::size_t i = 0; i < top.size(); ++i) {
      REQUIRE(glm::length(s.r[i] - data.frames[f].r[i]) < 1e-12);
      REQUIRE(glm::length(s.a1[i] - data.frames[f].a1[i]) < 1e-12);
    }
  }
}

TEST_CASE("linear motion survives smoothing away from the ends, the window is clipped at the ends",
          "[smoothing]") {
  const auto top = two_strands();
  const glm::dvec3 v(0.05, -0.02, 0.01);
  const int n = 60, R = 12;
  Frames data;
  for (int f = 0; f < n; ++f) data.frames.push_back(make_frame(top, f, v * double(f)));
  SmoothedTrajectory sm(top, data.provider(), R);
  for (int f = 0; f < n; ++f) {
    const tr::Frame& s = sm.smoothed(static_cast<std::size_t>(f));
    const int lo = std::max(0, f - R), hi = std::min(n - 1, f + R);
    const glm::dvec3 expected_shift = v * (0.5 * (lo + hi) - f);  // mean of the clipped window
    for (std::size_t i = 0; i < top.size(); ++i) {
      const glm::dvec3 d = s.r[i] - data.frames[f].r[i];
      INFO("frame " << f << " nucleotide " << i);
      if (f >= R && f < n - R) REQUIRE(glm::length(d) < 1e-9);
      REQUIRE(glm::length(d - expected_shift) < 1e-9);
    }
    CHECK(s.step == data.frames[f].step);
  }
  // Sequential stepping read each frame about once.
  CHECK(data.reads < static_cast<std::size_t>(n + 4 * R));
}

TEST_CASE("a strand crossing the box, wrapped per nucleotide, gives no jump in smoothed output",
          "[smoothing]") {
  const auto top = two_strands();
  const glm::dvec3 v(0.4, 0.15, -0.1);  // crosses the box several times over 120 frames
  const int n = 120;
  Frames data;
  std::vector<tr::Frame> truth;
  for (int f = 0; f < n; ++f) {
    truth.push_back(make_frame(top, f, v * double(f)));
    data.frames.push_back(truth.back());
    wrap_each(data.frames.back());
  }
  SmoothedTrajectory sm(top, data.provider(), 12);
  glm::dvec3 offset0{};
  for (int f = 0; f < n; ++f) {
    const tr::Frame s = sm.smoothed(static_cast<std::size_t>(f));
    // Away from the ends the smoothed positions equal the true ones up to one whole-box offset, the
    // same for every nucleotide and every frame (one continuous image).
    if (f == 12) offset0 = s.r[0] - truth[f].r[0];
    if (f >= 12 && f < n - 12)
      for (std::size_t i = 0; i < top.size(); ++i) {
        INFO("frame " << f << " nucleotide " << i);
        REQUIRE(glm::length(s.r[i] - truth[f].r[i] - offset0) < 1e-9);
      }
    if (f > 0) {
      const tr::Frame& prev_raw = sm.unwrapped(static_cast<std::size_t>(f - 1));
      (void)prev_raw;
    }
  }
  const double l = glm::length(offset0 / kBox - glm::round(offset0 / kBox));
  CHECK(l < 1e-9);
  // Consecutive smoothed frames move by at most |v| (no box-length jump).
  tr::Frame prev = sm.smoothed(0);
  for (int f = 1; f < n; ++f) {
    const tr::Frame& s = sm.smoothed(static_cast<std::size_t>(f));
    for (std::size_t i = 0; i < top.size(); ++i)
      REQUIRE(glm::length(s.r[i] - prev.r[i]) < glm::length(v) + 1e-9);
    prev = s;
  }
}

TEST_CASE("a strand jumping by one box length (fix_diffusion) gives no jump", "[smoothing]") {
  const auto top = two_strands();
  Frames data;
  const int n = 50;
  for (int f = 0; f < n; ++f) {
    tr::Frame fr = make_frame(top, f, glm::dvec3(0.02 * f, 0, 0));
    if (f >= 20)  // strand 2 jumps by +L in x, strand 1 by -L in y
      for (std::size_t i = 0; i < top.size(); ++i)
        fr.r[i] += top.strand_of[i] ? glm::dvec3(kBox, 0, 0) : glm::dvec3(0, -kBox, 0);
    data.frames.push_back(fr);
  }
  SmoothedTrajectory sm(top, data.provider(), 12);
  tr::Frame prev = sm.smoothed(0);
  for (int f = 1; f < n; ++f) {
    const tr::Frame& s = sm.smoothed(static_cast<std::size_t>(f));
    for (std::size_t i = 0; i < top.size(); ++i) {
      INFO("frame " << f);
      REQUIRE(glm::length(s.r[i] - prev.r[i]) < 0.02 + 1e-9);
    }
    prev = s;
  }
}

TEST_CASE("a jump of the playhead re-anchors images, display wrapping makes it invisible",
          "[smoothing][display]") {
  const auto top = two_strands();
  Frames data;
  const int n = 200;
  for (int f = 0; f < n; ++f) {
    data.frames.push_back(make_frame(top, f, glm::dvec3(0.3, 0.1, 0.05) * double(f)));
    wrap_each(data.frames.back());
  }
  SmoothedTrajectory sequential(top, data.provider(), 5), jumping(top, data.provider(), 5);
  for (int f = 0; f <= 150; ++f) sequential.smoothed(static_cast<std::size_t>(f));
  tr::Frame a = sequential.smoothed(150);
  tr::Frame b = jumping.smoothed(150);
  wrap_for_display(a.r, a.box, PbcMode::center);
  wrap_for_display(b.r, b.box, PbcMode::center);
  for (std::size_t i = 0; i < top.size(); ++i) REQUIRE(glm::length(a.r[i] - b.r[i]) < 1e-9);
}

TEST_CASE("frames read in parallel smooth exactly as frames read one by one", "[smoothing]") {
  const auto top = two_strands();
  Frames data;
  const int n = 120;
  for (int f = 0; f < n; ++f) {
    data.frames.push_back(make_frame(top, f, glm::dvec3(0.3, 0.1, 0.05) * double(f)));
    wrap_each(data.frames.back());
  }
  // Each parallel read waits (up to a second) for a second read to be in flight: reads that overlap
  // show the window is read at once, not one frame after another.
  std::mutex m;
  std::condition_variable cv;
  int in_flight = 0, most = 0;
  FrameProvider parallel = data.provider();
  parallel.read = [&](std::size_t f, tr::Frame& out) {
    std::unique_lock lock(m);
    most = std::max(most, ++in_flight);
    cv.notify_all();
    cv.wait_for(lock, std::chrono::seconds(1), [&] { return in_flight > 1; });
    out = data.frames.at(f);
    --in_flight;
  };
  parallel.readers = std::make_shared<synopset::parallel::ThreadBudget>(4);
  SmoothedTrajectory one_by_one(top, data.provider(), 6), at_once(top, parallel, 6);
  // A jump, steps both ways, a jump back, a radius change: the same frames to the last bit.
  for (std::size_t f : {60, 61, 62, 59, 58, 100, 99, 7, 0, 119}) {
    INFO("frame " << f);
    const tr::Frame a = one_by_one.smoothed(f);
    const tr::Frame b = at_once.smoothed(f);
    for (std::size_t i = 0; i < top.size(); ++i) {
      REQUIRE(a.r[i] == b.r[i]);
      REQUIRE(a.a1[i] == b.a1[i]);
      REQUIRE(a.a3[i] == b.a3[i]);
    }
  }
  one_by_one.set_radius(9);
  at_once.set_radius(9);
  REQUIRE(one_by_one.smoothed(30).r == at_once.smoothed(30).r);
  CHECK(most >= 2);
}

TEST_CASE("radius 0 gives the unwrapped frame, sub-frame interpolation is linear and orthonormal",
          "[smoothing]") {
  const auto top = two_strands();
  Frames data;
  for (int f = 0; f < 10; ++f) data.frames.push_back(make_frame(top, f, glm::dvec3(0.1 * f, 0, 0)));
  SmoothedTrajectory sm(top, data.provider(), 0);
  const tr::Frame u = sm.unwrapped(4);
  const tr::Frame s = sm.smoothed(4);
  for (std::size_t i = 0; i < top.size(); ++i) REQUIRE(glm::length(u.r[i] - s.r[i]) < 1e-12);
  tr::Frame mid;
  sm.at_time_into(4.25, mid);
  for (std::size_t i = 0; i < top.size(); ++i) {
    const glm::dvec3 expected = 0.75 * data.frames[4].r[i] + 0.25 * data.frames[5].r[i];
    REQUIRE(glm::length(mid.r[i] - expected) < 1e-12);
    REQUIRE(glm::length(mid.a1[i]) == Approx(1.0).margin(1e-12));
    REQUIRE(glm::length(mid.a3[i]) == Approx(1.0).margin(1e-12));
    REQUIRE(std::fabs(glm::dot(mid.a1[i], mid.a3[i])) < 1e-12);
  }
  CHECK(mid.step == data.frames[4].step);
  sm.at_time_into(100.0, mid);  // clamped to the last frame
  CHECK(mid.step == data.frames[9].step);
}

TEST_CASE("unwrapping real frames wrapped per nucleotide: whole strands, continuous centres", "[unwrap]") {
  TempDir tmp;
  const Dataset d = dataset("duplex20-melt");  // duplex20-melt wanders far outside its box of 20
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  Unwrapper unwrapper(top);
  tr::Frame raw, f;
  std::vector<glm::dvec3> raw_centres, offset0;
  std::vector<std::uint8_t> breaks;
  for (std::size_t k = 0; k < store->frame_count(); ++k) {
    store->read_frame(k, raw);
    f = raw;
    wrap_each(f);
    unwrapper.next(f);
    backbone_breaks_into(top, f, Model::oxdna2, breaks);
    INFO("frame " << k);
    for (auto b : breaks) REQUIRE(b == 0);
    // Same geometry as the raw frame, each nucleotide moved by whole box lengths only.
    for (std::size_t i = 0; i < top.size(); ++i) REQUIRE(distance_modulo_box(f.r[i], raw.r[i], f.box) < 1e-9);
    // The raw file is continuous in time (it wanders far outside the box): the unwrapped strand centres
    // follow it up to one whole-box offset per strand, fixed over the whole run.
    strand_centres_into(top, raw, raw_centres);
    if (k == 0)
      for (std::size_t s = 0; s < top.strand_count(); ++s)
        offset0.push_back(unwrapper.centres()[s] - raw_centres[s]);
    for (std::size_t s = 0; s < top.strand_count(); ++s)
      REQUIRE(glm::length(unwrapper.centres()[s] - raw_centres[s] - offset0[s]) < 1e-9);
  }
  CHECK(glm::length(raw_centres[0] - glm::dvec3(10.0)) > 20.0);  // it did wander out of the box
}

TEST_CASE("display wrapping: periodic centre, whole small structures, box mode, break flags", "[display]") {
  const auto top = two_strands();
  tr::Frame f = make_frame(top, 0, glm::dvec3(-5.0, 0, 0));  // x from -3 to 3.3: straddles the box edge
  tr::Frame wrapped = f;
  wrap_each(wrapped);
  const glm::dvec3 c = periodic_centre(wrapped.r, wrapped.box);
  glm::dvec3 mean(0.0);
  for (const auto& r : f.r) mean += r;
  mean /= double(f.r.size());
  CHECK(distance_modulo_box(c, mean, f.box) < 1e-9);
  std::vector<std::uint8_t> breaks;
  backbone_breaks_into(top, wrapped, Model::oxdna2, breaks);
  std::size_t broken = 0;
  for (auto b : breaks) broken += b;
  CHECK(broken == 2);  // each strand crosses x = 0 once
  tr::Frame centred = wrapped;
  wrap_for_display(centred.r, centred.box, PbcMode::center);
  backbone_breaks_into(top, centred, Model::oxdna2, breaks);
  for (auto b : breaks) CHECK(b == 0);
  for (std::size_t i = 0; i < f.size(); ++i)
    CHECK(glm::length(centred.r[i] - centred.r[0] - (f.r[i] - f.r[0])) < 1e-9);
  tr::Frame boxed = f;
  wrap_for_display(boxed.r, boxed.box, PbcMode::box);
  for (const auto& r : boxed.r)
    for (int k = 0; k < 3; ++k) CHECK((r[k] >= 0.0 && r[k] < kBox));
  tr::Frame none = f;
  wrap_for_display(none.r, none.box, PbcMode::none);
  CHECK(none.r == f.r);
  CHECK(parse_pbc_mode("centre") == PbcMode::center);
  CHECK(!parse_pbc_mode("wrap").has_value());
  // oxDNA1 and oxDNA2 backbone sites differ.
  CHECK(glm::length(backbone_site(Model::oxdna1, f.r[0], f.a1[0], f.a3[0]) - (f.r[0] - 0.4 * f.a1[0])) <
        1e-15);
  CHECK(glm::length(backbone_site(Model::oxdna2, f.r[0], f.a1[0], f.a3[0]) -
                    (f.r[0] - 0.34 * f.a1[0] + 0.3408 * glm::cross(f.a3[0], f.a1[0]))) < 1e-15);
}

TEST_CASE("stepping the window reads each new frame into the buffers of a frame it dropped", "[smoothing]") {
  // At 10^5 nucleotides a frame is 12 MB: allocated, zeroed and faulted in afresh for every frame played
  // it cost more than parsing it (issue 20 item 3).
  const auto top = two_strands();
  Frames data;
  for (int f = 0; f < 80; ++f)
    data.frames.push_back(make_frame(top, f, glm::dvec3(0.2, 0.1, 0.0) * double(f)));
  std::size_t reads = 0, into_fresh = 0;
  FrameProvider counting = data.provider();
  counting.read = [&](std::size_t f, tr::Frame& out) {
    ++reads;
    if (out.r.capacity() < top.size()) ++into_fresh;
    out = data.frames.at(f);
  };
  const int R = 4;
  SmoothedTrajectory sm(top, counting, R);
  sm.smoothed(10);  // the first window: every frame is new
  const std::size_t first_window = into_fresh;
  CHECK(first_window == reads);
  for (std::size_t f = 11; f < 40; ++f) sm.smoothed(f);  // one new frame per step
  sm.smoothed(70);                                       // a jump: a whole new window
  for (std::size_t f = 69; f > 60; --f) sm.smoothed(f);  // and steps back
  CHECK(reads > first_window + 29 + 2 * R);
  // Only while the cache grows to its margins (2 frames each side) may a read need new buffers: at most
  // margin + 1 reads each way before the first frame is dropped.
  CHECK(into_fresh - first_window <= 6);
  // Recycled buffers carry nothing over: the same frames as a fresh window's.
  for (std::size_t f : {39, 65, 61}) {
    INFO("frame " << f);
    SmoothedTrajectory fresh(top, data.provider(), R);
    const tr::Frame& expected = fresh.smoothed(f);
    const tr::Frame& got = sm.smoothed(f);
    for (std::size_t i = 0; i < top.size(); ++i) {
      REQUIRE(glm::length(got.r[i] - expected.r[i]) < 1e-9);  // running sums round differently
      REQUIRE(glm::length(got.a1[i] - expected.a1[i]) < 1e-9);
    }
  }
}
