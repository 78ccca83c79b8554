// Automatic camera (SPEC §4): every nucleotide stays in view in every frame of the melting duplex,
// whose strands drift far apart; the radius grows at once and shrinks slowly; the centre is smoothed.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"

using namespace synopset;
using renderer::AutoCamera;
using renderer::Camera;

namespace {

// The orbit camera's convention (scene.hpp): eye = target + distance * (cos p sin y, sin p, cos p cos y).
glm::mat4 view_proj(const Camera& c, float aspect) {
  const glm::vec3 dir(std::cos(c.pitch) * std::sin(c.yaw), std::sin(c.pitch),
                      std::cos(c.pitch) * std::cos(c.yaw));
  const glm::mat4 view = glm::lookAt(c.target + c.distance * dir, c.target, glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(c.fov_y_deg), aspect, 0.01f, 1e5f);
  return proj * view;
}

// Number of points outside the viewport (or behind the eye).
int outside(const std::vector<glm::vec3>& pts, const Camera& c, float aspect) {
  const glm::mat4 vp = view_proj(c, aspect);
  int n = 0;
  for (const glm::vec3& p : pts) {
    const glm::vec4 clip = vp * glm::vec4(p, 1.0f);
    if (clip.w <= 0.0f || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) ++n;
  }
  return n;
}

std::vector<glm::vec3> to_float(const std::vector<glm::dvec3>& r) {
  return std::vector<glm::vec3>(r.begin(), r.end());
}

}  // namespace

TEST_CASE("auto camera keeps every nucleotide of the melting duplex in view", "[camera]") {
  const std::filesystem::path dir = synopset::test::shared_data("oxdna-runs/duplex20-melt");
  const trajectory::Topology top = trajectory::read_topology(dir / "generated.top");
  const auto tmp = std::filesystem::temp_directory_path() / "synopset-camera-test-cache";
  std::filesystem::create_directories(tmp);
  trajectory::StoreOptions opts;
  opts.cache_dir = tmp;
  const auto store = trajectory::TrajectoryStore::open(dir / "trajectory.dat", top.size(), opts);
  REQUIRE(store->frame_count() >= 400);

  for (const analysis::PbcMode mode : {analysis::PbcMode::none, analysis::PbcMode::center}) {
    AutoCamera cam;
    Camera c;
    c.yaw = 0.4f;
    c.pitch = 0.3f;
    const float aspect = 16.0f / 9.0f;
    analysis::Unwrapper unwrap(top);
    trajectory::Frame f;
    int bad_frames = 0;
    float drift = 0.0f;
    glm::dvec3 first_mean(0.0);
    for (std::size_t i = 0; i < store->frame_count(); ++i) {
      store->read_frame(i, f);
      unwrap.next(f);
      std::vector<glm::dvec3> r = f.r;
      analysis::wrap_for_display(r, f.box, mode);
      const auto pts = to_float(r);
      cam.update(pts, 1.0f / 25.0f, aspect, c);
      CHECK(c.yaw == 0.4f);  // orientation kept
      CHECK(c.pitch == 0.3f);
      glm::dvec3 mean(0.0);
      for (const auto& p : r) mean += p;
      mean /= static_cast<double>(r.size());
      if (i == 0) first_mean = mean;
      drift = std::max(drift, static_cast<float>(glm::distance(mean, first_mean)));
      if (i >= 10 && outside(pts, c, aspect) > 0) ++bad_frames;
    }
    INFO("pbc mode " << analysis::to_string(mode) << ", drift of the mean " << drift);
    CHECK(bad_frames == 0);
    if (mode == analysis::PbcMode::none) CHECK(drift > 10.0f);  // the strands really wander
  }
  std::filesystem::remove_all(tmp);
}

TEST_CASE("auto camera radius grows at once and shrinks slowly, centre smoothed", "[camera]") {
  AutoCamera cam;
  Camera c;
  const float aspect = 1.0f;
  std::vector<glm::vec3> small = {{-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  std::vector<glm::vec3> big = {{-20, 0, 0}, {20, 0, 0}, {0, 1, 0}};
  cam.update(small, 0.04f, aspect, c);
  const float d_small = c.distance;
  cam.update(big, 0.04f, aspect, c);
  const float d_big = c.distance;
  CHECK(d_big > 5.0f * d_small);
  CHECK(outside(big, c, aspect) == 0);
  cam.update(small, 0.04f, aspect, c);
  CHECK(c.distance > 0.95f * d_big);  // one frame later it has barely shrunk
  for (int i = 0; i < 500; ++i) cam.update(small, 0.04f, aspect, c);
  CHECK(c.distance < 1.05f * d_small);  // 20 s later it frames the small structure again

  // A sudden jump of the structure: the aim point follows smoothly, yet nothing leaves the view.
  std::vector<glm::vec3> moved = small;
  for (auto& p : moved) p += glm::vec3(30, 0, 0);
  cam.update(moved, 0.04f, aspect, c);
  CHECK(c.target.x > 0.5f);
  CHECK(c.target.x < 15.0f);
  CHECK(outside(moved, c, aspect) == 0);
}

TEST_CASE("manual orbit, zoom, pan and switching the auto camera off", "[camera]") {
  AutoCamera cam;
  Camera c;
  std::vector<glm::vec3> pts = {{-3, 0, 0}, {3, 0, 0}};
  cam.update(pts, 0.04f, 1.0f, c);
  const float d = c.distance;
  cam.orbit(c, 100.0f, 0.0f, 720.0f);
  CHECK(c.yaw != 0.0f);
  cam.zoom(c, 2.0f);
  CHECK(c.distance == Approx(d / 2.0f));
  cam.update(pts, 0.04f, 1.0f, c);
  CHECK(c.distance == Approx(d / 2.0f).epsilon(0.01));  // the zoom survives the automatic framing
  cam.reset_manual();
  cam.update(pts, 0.04f, 1.0f, c);
  CHECK(c.distance == Approx(d).epsilon(0.01));
  const glm::vec3 before = c.target;
  cam.pan(c, 50.0f, 0.0f, 720.0f);
  CHECK(glm::distance(c.target, before) > 0.01f);
  cam.set_enabled(false);
  Camera fixed = c;
  cam.update({{100, 100, 100}}, 0.04f, 1.0f, c);
  CHECK(c.target == fixed.target);
  CHECK(c.distance == fixed.distance);
  CHECK(renderer::fit_distance(1.0f, 90.0f, 1.0f) == Approx(std::sqrt(2.0f)));
}
