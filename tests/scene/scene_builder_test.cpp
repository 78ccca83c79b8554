// The scenes of the one pipeline: what each level is given, centring, the deterministic first camera.
#include <algorithm>
#include <filesystem>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "../net/temp_dir.hpp"
#include "synopset/renderer/ballchain.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/renderer/view.hpp"
#include "synopset/scene/scene_builder.hpp"

using namespace synopset;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const scene::Source> duplex_pbc(const fs::path& cache) {
  // New-format topology, a small box and coordinates outside it: wrapping matters.
  const fs::path dir = fs::path(SYNOPSET_TRIMMED_RUNS) / "duplex20-pbc";
  scene::SourceFiles f;
  f.topology = dir / "new_generated.top";
  f.trajectory = dir / "trajectory.dat";
  f.model_dir = dir;
  trajectory::StoreOptions so;
  so.cache_dir = cache;
  std::vector<std::string> warnings;
  return scene::Source::load(f, so, warnings);
}

renderer::Scene build(const std::shared_ptr<const scene::Source>& source, const scene::View& view) {
  renderer::Scene s;
  scene::SceneBuilder(source).build(view, s);
  return s;
}

std::shared_ptr<const scene::Source> tetrahedron(const fs::path& cache) {
  // Four circular strands, minimum images matter.
  const fs::path dir = fs::path(SYNOPSET_TRIMMED_RUNS) / "tetrahedron-25C";
  scene::SourceFiles f;
  f.topology = dir / "tetra.top";
  f.trajectory = dir / "trajectory.dat";
  f.design = dir / "designed_pairs.txt";
  f.model_dir = dir;
  trajectory::StoreOptions so;
  so.cache_dir = cache;
  std::vector<std::string> warnings;
  return scene::Source::load(f, so, warnings);
}

/// Distance from p to the polyline through `line`.
float distance_to_polyline(glm::vec3 p, const std::vector<glm::vec3>& line) {
  float best = line.empty() ? 1e30f : glm::distance(p, line.front());
  for (std::size_t j = 0; j + 1 < line.size(); ++j) {
    const glm::vec3 d = line[j + 1] - line[j];
    const float len2 = glm::dot(d, d);
    const float u = len2 > 0.0f ? std::clamp(glm::dot(p - line[j], d) / len2, 0.0f, 1.0f) : 0.0f;
    best = std::min(best, glm::distance(p, line[j] + u * d));
  }
  return best;
}

/// Fraction of the nucleotides' backbone sites (what All-NT draws) lying within `radius` of their
/// strand's snake centreline: the Catmull-Rom spline (renderer::sample_chain, finely sampled) through
/// the sites the Snakes are drawn from, `snake`, cut where consecutive sites are more than 2.5 apart
/// (SPEC §3). Before issue 19 the scene gave the Snakes their own smoothed sites
/// (Scene::smoothed_backbone) and All-NT the raw ones: 0-19 % of the sites lay inside at 5.2.
double fraction_inside_snakes(const renderer::Scene& s, const std::vector<glm::vec3>& snake, float radius) {
  std::size_t inside = 0, total = 0;
  for (const auto& strand : s.strands) {
    std::vector<std::vector<glm::vec3>> pieces;
    renderer::ChainSpec chain;
    auto flush = [&] {
      if (chain.points.empty()) return;
      std::vector<glm::vec3> line;
      for (const auto& sample : renderer::sample_chain(chain, 0.01f)) line.push_back(sample.p);
      pieces.push_back(std::move(line));
      chain.points.clear();
      chain.c.clear();
    };
    for (std::int32_t nt : strand.nucleotides) {
      const glm::vec3 p = snake[std::size_t(nt)];
      if (!chain.points.empty() && glm::distance(chain.points.back(), p) > 2.5f) flush();
      chain.c.push_back(float(chain.points.size()));
      chain.points.push_back(p);
    }
    flush();
    for (std::int32_t nt : strand.nucleotides) {
      float d = 1e30f;
      for (const auto& line : pieces)
        d = std::min(d, distance_to_polyline(s.backbone[std::size_t(nt)], line));
      inside += d <= radius;
      ++total;
    }
  }
  return total == 0 ? 0.0 : double(inside) / double(total);
}

/// Mean distance between the backbone sites of two scenes of the same dataset.
double mean_site_distance(const renderer::Scene& a, const renderer::Scene& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.backbone.size(); ++i) sum += glm::distance(a.backbone[i], b.backbone[i]);
  return a.backbone.empty() ? 0.0 : sum / double(a.backbone.size());
}

bool same_camera(const renderer::Camera& a, const renderer::Camera& b) {
  return a.target == b.target && a.distance == b.distance && a.yaw == b.yaw && a.pitch == b.pitch &&
         a.fov_y_deg == b.fov_y_deg && a.auto_camera == b.auto_camera;
}

}  // namespace

TEST_CASE("levels 1-4 are given the design structure, above 4 the frame centred in the world frame",
          "[scene]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  const auto& t = source->scene_template();
  scene::View view;
  view.frame = 20;
  for (double level : {1.0, 3.0, 4.0}) {
    view.level = level;
    const auto s = build(source, view);
    CHECK(s.positions == t.design_positions);
    CHECK(s.a1.empty());
    CHECK(s.backbone.empty());
    CHECK(s.status.size() == source->topology().size());
  }
  for (double level : {4.5, 5.0, 5.5, 6.0, 7.0}) {
    view.level = level;
    const auto s = build(source, view);
    INFO("level " << level);
    REQUIRE(s.positions.size() == source->topology().size());
    CHECK(s.positions != t.design_positions);
    CHECK(glm::length(renderer::centroid(s.positions)) < 1e-3f);
    CHECK(s.a1.size() == s.positions.size());
    CHECK(s.backbone.size() == s.positions.size());
  }
}

TEST_CASE("pbc none shows the unwrapped frame, center wraps it whole", "[scene]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.frame = 30;
  view.level = 6.0;
  const auto centre = build(source, view);
  view.pbc = analysis::PbcMode::box;
  const auto box = build(source, view);
  view.pbc = analysis::PbcMode::none;
  const auto none = build(source, view);
  // Unwrapped strands are whole, and so is the centred image of a structure smaller than the box: the
  // same shape up to a translation. Wrapped into [0, L) the duplex is cut somewhere.
  float centre_none = 0.0f, centre_box = 0.0f;
  for (std::size_t i = 0; i < centre.positions.size(); ++i) {
    centre_none = std::max(centre_none, glm::distance(centre.positions[i], none.positions[i]));
    centre_box = std::max(centre_box, glm::distance(centre.positions[i], box.positions[i]));
  }
  CHECK(centre_none < 1e-3f);
  CHECK(centre_box > 1.0f);
}

TEST_CASE("a one-shot scene has the deterministic initial camera at every level", "[scene][camera]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.frame = 10;
  view.width = 640;
  view.height = 360;
  for (double level : {1.0, 3.5, 4.5, 5.0, 5.5, 7.0}) {
    view.level = level;
    INFO("level " << level);
    const auto a = build(source, view), b = build(source, view);
    CHECK(same_camera(a.camera, b.camera));
    CHECK(a.camera.auto_camera);
  }
  // A fixed camera starts at the structure's front camera.
  view.auto_camera = false;
  view.level = 5.0;
  const auto fixed = build(source, view);
  const auto front = renderer::front_camera(source->scene_template().structure_radius, 640, 360);
  CHECK(fixed.camera.target == front.target);
  CHECK(fixed.camera.distance == front.distance);
  CHECK_FALSE(fixed.camera.auto_camera);
}

TEST_CASE("the view's palette, quality, size and strand order reach the scene", "[scene]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.palette = renderer::Palette::cvd;
  view.quality = renderer::Quality::interactive;
  view.width = 320;
  view.height = 200;
  view.strand_order = {2, 1};
  const auto s = build(source, view);
  CHECK(s.palette == renderer::Palette::cvd);
  CHECK(s.quality == renderer::Quality::interactive);
  CHECK(s.width == 320);
  CHECK(s.height == 200);
  CHECK(s.strand_order == std::vector<int>{1, 0});
}

TEST_CASE("at level 5.2 the nucleotides lie inside the snakes they grow out of (one smoothing window)",
          "[scene][smoothing]") {
  // Paper, Precise Snakes > All-NT: both layers are smoothed during the transition, the window shrinking
  // to zero, so they stay co-located. The Snakes' tube radius (renderer kSnakeRadius) is 0.3.
  testing::TempDir tmp;
  for (const auto& source : {duplex_pbc(tmp.path() / "a"), tetrahedron(tmp.path() / "b")}) {
    scene::View view;
    view.level = 5.2;
    const auto frames = source->store()->frame_count();
    for (std::int64_t frame :
         {std::int64_t(frames / 4), std::int64_t(frames / 2), std::int64_t(frames - 2)}) {
      view.frame = frame;
      const auto s = build(source, view);
      INFO(source->topology().size() << " nucleotides, frame " << frame);
      REQUIRE(s.backbone.size() == s.positions.size());
      // The Snakes' sites are the scene's backbone sites (renderer backbone_sites: Scene::backbone).
      CHECK(fraction_inside_snakes(s, s.backbone, 0.3f) >= 0.99);
    }
  }
}

TEST_CASE("one smoothing window shrinks from the snakes' radius to zero across Snakes -> All-NT",
          "[scene][smoothing]") {
  testing::TempDir tmp;
  const auto source = duplex_pbc(tmp.path());
  scene::View view;
  view.frame = 20;  // the whole radius-12 window [8, 32] lies in the 40 frames
  auto at = [&](double level) {
    view.level = level;
    return build(source, view);
  };
  const auto raw = at(6.0), snakes = at(5.0);
  // Exact at the ends: level 5 is the radius-12 window (as in 4 -> 5), level 6 the raw frame.
  CHECK(mean_site_distance(snakes, at(4.5)) == 0.0);
  CHECK(mean_site_distance(raw, at(6.5)) == 0.0);
  const double d5 = mean_site_distance(snakes, raw), d52 = mean_site_distance(at(5.2), raw),
               d59 = mean_site_distance(at(5.9), raw);
  INFO("mean distance from the raw sites: 5.0 " << d5 << ", 5.2 " << d52 << ", 5.9 " << d59);
  CHECK(d5 > 0.05);
  CHECK(d52 > 0.5 * d5);  // the nucleotides are smoothed too, not drawn raw beside the snakes
  CHECK(d59 < d52);
  CHECK(d59 > 0.0);
}
