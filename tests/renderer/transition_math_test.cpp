// Pure tests of the transition geometry (SPEC §4, issue 6): exact end points, head-first crawl,
// the 4->5 centroid, the smoothing radius.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "transition_math.hpp"

using namespace synopset::renderer;

namespace {

StrandChain line_chain(glm::vec3 start, glm::vec3 step, int n, float radius) {
  StrandChain c;
  c.radius = radius;
  for (int i = 0; i < n; ++i) c.points.push_back(start + static_cast<float>(i) * step);
  return c;
}

Scene three_strand_scene() {
  Scene s;
  int next = 0;
  for (int len : {5, 8, 3}) {
    SceneStrand st;
    st.id = static_cast<int>(s.strands.size()) + 1;
    for (int i = 0; i < len; ++i) st.nucleotides.push_back(next++);
    s.strands.push_back(st);
  }
  return s;
}

float max_distance(const StrandChain& a, const StrandChain& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < a.points.size(); ++i) m = std::max(m, glm::distance(a.points[i], b.points[i]));
  return m;
}

}  // namespace

TEST_CASE("split_level separates representation and progress", "[transition]") {
  CHECK(split_level(1.0f).k == 1);
  CHECK(split_level(1.0f).t == 0.0f);
  CHECK(split_level(2.35f).k == 2);
  CHECK(split_level(2.35f).t == Approx(0.35f));
  CHECK(split_level(7.0f).k == 7);
  CHECK(split_level(7.0f).t == 0.0f);
  CHECK(split_level(9.0f).k == 7);
  CHECK(split_level(0.0f).k == 1);
}

TEST_CASE("the progress bar splits into one piece per strand in heatbar order", "[transition]") {
  Scene scene = three_strand_scene();
  scene.strand_order = {2, 0, 1};
  const StrandChain bar = line_chain({0, 0, 0}, {1, 0, 0}, 16, 2.0f);
  const auto pieces = split_progress_bar(bar, scene);
  REQUIRE(pieces.size() == 3);
  CHECK(pieces[2].points.size() == 3);
  CHECK(pieces[2].points.front().x == 0.0f);
  CHECK(pieces[0].points.front().x == 3.0f);
  CHECK(pieces[1].points.front().x == 8.0f);
  CHECK(pieces[1].points.back().x == 15.0f);
  const auto parts = progress_bar_parts(scene);
  CHECK(parts[2].x == 0.0f);
  CHECK(parts[0].x == Approx(3.0f / 16.0f));
  CHECK(parts[1].y == Approx(1.0f));
}

TEST_CASE("1->2 crawl: progress 0 is the bar piece, 1 the heatbar, head before tail", "[transition]") {
  const StrandChain from = line_chain({-10, 0, 0}, {0.5f, 0, 0}, 12, 1.5f);
  const StrandChain to = line_chain({3, 7, 0}, {0.8f, 0, 0}, 12, 0.6f);
  StrandChain out;
  crawl_into(from, to, 0.0f, out);
  CHECK(max_distance(out, from) == 0.0f);
  CHECK(out.radius == from.radius);
  crawl_into(from, to, 1.0f, out);
  CHECK(max_distance(out, to) == 0.0f);
  CHECK(out.radius == to.radius);

  // Arrival progress of each point: the first t after which it stays within 1e-4 of its target.
  const int steps = 1000;
  std::vector<int> arrived(12, -1);
  for (int i = 0; i <= steps; ++i) {
    crawl_into(from, to, static_cast<float>(i) / steps, out);
    for (std::size_t j = 0; j < 12; ++j) {
      const bool there = glm::distance(out.points[j], to.points[j]) < 1e-4f;
      if (there && arrived[j] < 0) arrived[j] = i;
      if (!there) arrived[j] = -1;
    }
  }
  CHECK(arrived[0] >= 0);
  CHECK(arrived[0] <= static_cast<int>(kCrawlHeadPhase * steps) + 1);
  for (std::size_t j = 1; j < 12; ++j) CHECK(arrived[j] > arrived[0]);

  // The body follows the head: during the slide the distance between neighbours never grows past the
  // source spacing or the connector's straight line, and the motion is continuous.
  StrandChain prev;
  crawl_into(from, to, 0.0f, prev);
  for (int i = 1; i <= 100; ++i) {
    crawl_into(from, to, i / 100.0f, out);
    CHECK(max_distance(out, prev) < 0.6f);
    prev = out;
  }
}

TEST_CASE("1->2 crawl: every strand of a split bar reaches its place head first", "[transition]") {
  Scene scene = three_strand_scene();
  const StrandChain bar = line_chain({-8, 0, 0}, {1, 0, 0}, 16, 2.0f);
  const auto pieces = split_progress_bar(bar, scene);
  std::vector<StrandChain> targets = {line_chain({-4, 6, 0}, {0.9f, 0, 0}, 5, 0.5f),
                                      line_chain({-4, 3, 0}, {0.9f, 0, 0}, 8, 0.5f),
                                      line_chain({-4, 0, 0}, {0.9f, 0, 0}, 3, 0.5f)};
  for (std::size_t s = 0; s < 3; ++s) {
    StrandChain at_head, out;
    crawl_into(pieces[s], targets[s], kCrawlHeadPhase, at_head);
    CHECK(glm::distance(at_head.points.front(), targets[s].points.front()) < 1e-4f);
    CHECK(glm::distance(at_head.points.back(), targets[s].points.back()) > 0.1f);
  }
  CHECK(bar_to_heatbars(0.0f).sequential_mix == 1.0f);
  CHECK(bar_to_heatbars(0.0f).shade3d == 0.0f);
  CHECK(bar_to_heatbars(1.0f).sequential_mix == 0.0f);
  CHECK(bar_to_heatbars(1.0f).shade3d == 1.0f);
}

TEST_CASE("2->3 and 3->4 interpolate control points linearly", "[transition]") {
  const StrandChain a = line_chain({0, 0, 0}, {1, 0, 0}, 6, 1.0f);
  const StrandChain b = line_chain({2, 4, -3}, {0, 1, 0}, 6, 0.5f);
  StrandChain out;
  lerp_chain_into(a, b, 0.0f, out);
  CHECK(max_distance(out, a) == 0.0f);
  lerp_chain_into(a, b, 1.0f, out);
  CHECK(max_distance(out, b) == 0.0f);
  lerp_chain_into(a, b, 0.25f, out);
  for (std::size_t j = 0; j < 6; ++j) {
    const glm::vec3 expect = a.points[j] + 0.25f * (b.points[j] - a.points[j]);
    CHECK(glm::distance(out.points[j], expect) < 1e-5f);
  }
  CHECK(out.radius == Approx(0.875f));
  // 2->3 moves along those straight lines eased out: from 0 at t = 0 to 1 at t = 1, never back.
  CHECK(heatbars_to_schematic(0.0f) == 0.0f);
  CHECK(heatbars_to_schematic(1.0f) == 1.0f);
  float last = 0.0f;
  for (int i = 1; i <= 20; ++i) {
    const float w = heatbars_to_schematic(0.05f * float(i));
    CHECK(w > last);
    last = w;
  }
  CHECK(heatbars_to_schematic(0.5f) == Approx(0.75f));
}

TEST_CASE("4->5: translate to the mean nucleotide position, then morph into the snakes", "[transition]") {
  std::vector<StrandChain> schematic = {line_chain({0, 0, 0}, {1, 0, 0}, 10, 1.0f),
                                        line_chain({0, 2, 0}, {1, 0, 0}, 10, 1.0f)};
  std::vector<StrandChain> snakes = {line_chain({50, 10, 3}, {0.3f, 0.5f, 0}, 10, 0.4f),
                                     line_chain({51, 12, 4}, {0.2f, -0.5f, 0.1f}, 10, 0.4f)};
  const glm::vec3 mean = chains_centroid(snakes) + glm::vec3(0.2f, -0.1f, 0.3f);
  const glm::vec3 centroid = chains_centroid(schematic);

  auto at = [&](float t) {
    const glm::vec3 off = schematic_offset(centroid, mean, t);
    std::vector<StrandChain> out(2);
    for (std::size_t s = 0; s < 2; ++s) schematic_to_snake_into(schematic[s], off, snakes[s], t, out[s]);
    return out;
  };
  const auto t0 = at(0.0f);
  for (std::size_t s = 0; s < 2; ++s) CHECK(max_distance(t0[s], schematic[s]) == 0.0f);
  const auto t1 = at(1.0f);
  for (std::size_t s = 0; s < 2; ++s) CHECK(max_distance(t1[s], snakes[s]) == 0.0f);

  // When the morph starts the schematic's centroid sits on the mean nucleotide position, shape intact.
  const auto start = at(kTranslatePhase);
  CHECK(glm::distance(chains_centroid(start), mean) < 1e-4f);
  CHECK(glm::distance(start[0].points[3] - start[0].points[0],
                      schematic[0].points[3] - schematic[0].points[0]) < 1e-5f);
  CHECK(morph_weight(kTranslatePhase) == 0.0f);
  CHECK(morph_weight(1.0f) == 1.0f);

  // Halfway through the translation, half the offset.
  CHECK(glm::distance(chains_centroid(at(kTranslatePhase / 2)), centroid + 0.5f * (mean - centroid)) < 1e-4f);
}

TEST_CASE("4->5 camera: aim follows the translation, distance interpolated", "[transition][camera]") {
  Camera c4, c5;
  c4.target = {0, 0, 0};
  c4.distance = 100.0f;
  c5.target = {40, 1, 0};
  c5.distance = 30.0f;
  const glm::vec3 centroid(0.0f), mean(40.0f, 0.0f, 0.0f);
  CHECK(camera_4to5(c4, c5, centroid, mean, 0.0f).target == c4.target);
  CHECK(camera_4to5(c4, c5, centroid, mean, 0.0f).distance == c4.distance);
  CHECK(camera_4to5(c4, c5, centroid, mean, 1.0f).target == c5.target);
  CHECK(camera_4to5(c4, c5, centroid, mean, 1.0f).distance == c5.distance);
  CHECK(glm::distance(camera_4to5(c4, c5, centroid, mean, kTranslatePhase).target, mean) < 1e-4f);
  CHECK(camera_4to5(c4, c5, centroid, mean, 0.5f).distance == Approx(65.0f));
}

TEST_CASE("5->6 and 6->7 blends run from source to target", "[transition]") {
  CHECK(snakes_to_meshes(0.0f).snake_opacity == 1.0f);
  CHECK(snakes_to_meshes(0.0f).mesh_opacity == 0.0f);
  CHECK(snakes_to_meshes(0.0f).mesh_growth == 0.0f);
  CHECK(snakes_to_meshes(1.0f).snake_opacity == 0.0f);
  CHECK(snakes_to_meshes(1.0f).mesh_growth == 1.0f);
  CHECK(meshes_to_atoms(0.0f).mesh_opacity == 1.0f);
  CHECK(meshes_to_atoms(0.0f).atom_opacity == 0.0f);
  CHECK(meshes_to_atoms(1.0f).mesh_opacity == 0.0f);
  CHECK(meshes_to_atoms(1.0f).atom_opacity == 1.0f);
  // One layer is always opaque, so mid-way both read at full contrast against the background.
  for (float t : {0.0f, 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) {
    CHECK(std::max(snakes_to_meshes(t).snake_opacity, snakes_to_meshes(t).mesh_opacity) == 1.0f);
    CHECK(std::max(meshes_to_atoms(t).mesh_opacity, meshes_to_atoms(t).atom_opacity) == 1.0f);
  }
  CHECK(snakes_to_meshes(0.5f).snake_opacity == 1.0f);
  CHECK(snakes_to_meshes(0.5f).mesh_opacity == 1.0f);
}
