// Pure tests of the rigid layout fits and the generated layouts (issue 18): fitted layouts sit closer
// to the structure, generated 2D layouts of the demo structures have no crossing strands, and the 3 -> 4
// and 4 -> 5 morphs of the plane do not collapse half-way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/display.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/demo/tile.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"
#include "test_scenes.hpp"
#include "transition_math.hpp"

using namespace synopset;
using namespace synopset::renderer;

namespace {

/// A structure as the scene builders see it: strands 5' -> 3', design positions in the world frame,
/// the given layouts (if any) as read.
struct Structure {
  std::vector<std::vector<std::int32_t>> strands;
  std::vector<glm::vec3> design;      ///< rotated into principal_world_frame
  std::vector<std::int32_t> partner;  ///< designed partner per nucleotide (-1: none)
  Layout layout2d, layout3d;          ///< given layouts, unfitted (3D in world units)
};

void orient(Structure& s) {
  const WorldFrame f = principal_world_frame(s.design);
  rotate_points(f.rotation, f.centre, s.design);
}

Structure load(const std::filesystem::path& top_path, const std::filesystem::path& conf,
               const std::filesystem::path& design, const std::filesystem::path& l2,
               const std::filesystem::path& l3) {
  const auto top = trajectory::read_topology(top_path);
  trajectory::StoreOptions opts;
  opts.use_cache = false;
  trajectory::Frame f;
  trajectory::TrajectoryStore::open(conf, top.size(), opts)->read_frame(0, f);
  analysis::make_strands_whole(top, f);
  analysis::wrap_for_display(f.r, f.box, analysis::PbcMode::center);
  Structure s;
  s.design.assign(f.r.begin(), f.r.end());
  orient(s);
  s.partner = analysis::load_design(design, top).partner;
  std::vector<StrandShape> shapes;
  for (const auto& st : top.strands) {
    s.strands.push_back(st.five_to_three);
    shapes.push_back({st.id, int(st.nucleotides.size()), !top.new_format});
  }
  s.layout2d = resolve_layout(read_layout(l2), shapes);
  s.layout3d = layout3d_to_world(resolve_layout(read_layout(l3), shapes), bounding_radius(s.design));
  return s;
}

Structure snodin() {
  const auto dir = synopset::test::shared_data("snodin-plane-37C");
  return load(dir / "generated.top", dir / "trajectory_sim_10Frame.dat", dir / "sim_10Frame.dance",
              dir / "plane.finalShape", dir / "plane.finalShape3D");
}

/// The demo dataset as `synopset demo` writes it (2 frames; its layouts are the demo's own files).
Structure demo_files() {
  const auto dir = std::filesystem::temp_directory_path() / "synopset-layout-fit-demo";
  demo::DemoOptions o;
  o.frames = 2;
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(1);
  demo::write_demo(dir, o);
  Structure s = load(dir / demo::kTopologyFile, dir / demo::kTrajectoryFile, dir / demo::kPairsFile,
                     dir / demo::kLayout2dFile, dir / demo::kLayout3dFile);
  std::filesystem::remove_all(dir);
  return s;
}

/// The demo tile made in-process (any size; no files).
Structure demo_tile(std::size_t nucleotides) {
  const demo::Tile tile(nucleotides);
  Structure s;
  for (const auto& nt : tile.design()) s.design.push_back(glm::vec3(nt.r));
  orient(s);
  s.partner = tile.partner();
  for (const auto& [first, length] : tile.strands()) {
    std::vector<std::int32_t> nts;  // rows run 3' -> 5': the 5' end is the last row
    for (std::int32_t k = length - 1; k >= 0; --k) nts.push_back(first + k);
    s.strands.push_back(nts);
  }
  return s;
}

/// RMSD between a layout's nucleotides (centred) and the structure's (centred).
float layout_rmsd(const Layout& layout, const Structure& s) {
  const auto pts = layout_nucleotide_points(layout, s.strands);
  std::vector<glm::vec3> a, b;
  for (std::size_t k = 0; k < pts.size(); ++k)
    for (std::size_t i = 0; i < pts[k].size(); ++i) {
      a.push_back(pts[k][i]);
      b.push_back(s.design[std::size_t(s.strands[k][i])]);
    }
  const glm::vec3 ca = centroid(a), cb = centroid(b);
  for (auto& p : a) p -= ca;
  for (auto& p : b) p -= cb;
  return rmsd(a, b);
}

Layout rotated(Layout l, const glm::mat3& q) {
  for (auto& s : l.strands)
    for (auto& p : s.points) p.p = q * p.p;
  return l;
}

/// Area of the xy bounding box of all chain points (the front camera's view of the schematic).
float projected_area(const std::vector<StrandChain>& chains) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (const auto& c : chains)
    for (const auto& p : c.points) {
      lo = glm::min(lo, glm::vec2(p));
      hi = glm::max(hi, glm::vec2(p));
    }
  return (hi.x - lo.x) * (hi.y - lo.y);
}

/// The 4 -> 5 geometry at progress t, through the transition math: schematic (the 3D layout's
/// nucleotides) translated and morphed into the structure's nucleotides.
std::vector<StrandChain> morph(const Layout& layout3d, const Structure& s, float t) {
  const auto pts = layout_nucleotide_points(layout3d, s.strands);
  std::vector<StrandChain> schematic(pts.size()), snake(pts.size()), out(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    schematic[k].points = pts[k];
    for (auto nt : s.strands[k]) snake[k].points.push_back(s.design[std::size_t(nt)]);
  }
  const glm::vec3 offset = schematic_offset(chains_centroid(schematic), chains_centroid(snake), t);
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (schematic[k].points.size() == snake[k].points.size())
      schematic_to_snake_into(schematic[k], offset, snake[k], t, out[k]);
  return out;
}

/// Largest distance between corresponding control points of two layouts of the same strands.
float max_point_distance(const Layout& a, const Layout& b) {
  REQUIRE(a.strands.size() == b.strands.size());
  float worst = 0.0f;
  for (std::size_t k = 0; k < a.strands.size(); ++k) {
    REQUIRE(a.strands[k].points.size() == b.strands[k].points.size());
    for (std::size_t i = 0; i < a.strands[k].points.size(); ++i)
      worst = std::max(worst, glm::distance(a.strands[k].points[i].p, b.strands[k].points[i].p));
  }
  return worst;
}

Layout mapped2d(Layout l, glm::mat2 m) {
  for (auto& s : l.strands)
    for (auto& p : s.points) p.p = glm::vec3(m * glm::vec2(p.p), p.p.z);
  return l;
}

/// The 3 -> 4 geometry at progress t as the transition builds it: level 3's points (the 2D layout on
/// the front view's target plane) moving linearly to level 4's (the 3D layout), all in the front view.
std::vector<StrandChain> morph_3to4(const Scene& scene, float t) {
  const View front = make_view(front_camera(scene.structure_radius, scene.width, scene.height), scene.width,
                               scene.height, scene.structure_radius);
  const auto a = schematic2d_chains(scene, front), b = schematic3d_chains(scene, front);
  std::vector<StrandChain> out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].points.size() == b[k].points.size()) lerp_chain_into(a[k], b[k], t, out[k]);
  return out;
}

/// Mean distance a nucleotide travels over 3 -> 4 (level 3 to level 4 world points, front view).
float mean_travel_3to4(const Scene& scene) {
  const auto a = morph_3to4(scene, 0.0f), b = morph_3to4(scene, 1.0f);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < a[k].points.size() && i < b[k].points.size(); ++i, ++n)
      sum += glm::distance(a[k].points[i], b[k].points[i]);
  return n ? float(sum / double(n)) : 0.0f;
}

}  // namespace

TEST_CASE("a fitted 2D layout is the same pose from any start, and a mirrored drawing is read mirrored",
          "[layout_fit]") {
  const Structure s = snodin();
  const Layout fitted = align_layout2d(s.layout2d, s.strands, s.design);
  // The authors' drawing turned by 90 degrees, or mirrored (a file drawn with y down) and turned,
  // comes back to the pose of the drawing as given: the fit is rigid and reads the handedness.
  const glm::mat2 quarter(0.0f, 1.0f, -1.0f, 0.0f), mirror(-1.0f, 0.0f, 0.0f, 1.0f);
  CHECK(max_point_distance(fitted, align_layout2d(mapped2d(s.layout2d, quarter), s.strands, s.design)) <
        1e-4f);
  CHECK(max_point_distance(
            fitted, align_layout2d(mapped2d(s.layout2d, quarter * mirror), s.strands, s.design)) < 1e-4f);
  // Rigid and normalised: the drawing's shape is kept, only scaled to [-1, 1].
  float extent = 0.0f;
  for (const auto& st : fitted.strands)
    for (const auto& p : st.points) extent = std::max({extent, std::abs(p.p.x), std::abs(p.p.y)});
  CHECK(extent == Approx(1.0f));
  const auto& a = s.layout2d.strands[0].points;
  const auto& b = fitted.strands[0].points;
  const float ratio = glm::distance(glm::vec2(b[0].p), glm::vec2(b[5].p)) /
                      glm::distance(glm::vec2(a[0].p), glm::vec2(a[5].p));
  const float ratio2 = glm::distance(glm::vec2(b[2].p), glm::vec2(b[9].p)) /
                       glm::distance(glm::vec2(a[2].p), glm::vec2(a[9].p));
  CHECK(ratio == Approx(ratio2).epsilon(1e-4));
}

TEST_CASE("mid-way through 3 -> 4 the plane keeps its projected area and strands move into place",
          "[layout_fit]") {
  const Scene fitted = renderer::test::snodin_world_scene(320, 180);
  Scene given = fitted;  // the authors' 2D layout as drawn, a quarter turn from the structure
  given.layout2d = renderer::test::snodin_scene(320, 180).layout2d;
  const float a0 = projected_area(morph_3to4(fitted, 0.0f)), a1 = projected_area(morph_3to4(fitted, 1.0f));
  const float mid = projected_area(morph_3to4(fitted, 0.5f)),
              mid_given = projected_area(morph_3to4(given, 0.5f));
  INFO("area at t = 0: " << a0 << ", t = 1: " << a1 << ", mid-way: " << mid
                         << ", mid-way unfitted: " << mid_given);
  CHECK(mid >= 0.7f * std::min(a0, a1));
  CHECK(mid_given < mid);  // the defect it fixes: the drawing as given shrinks on the way
  // and its nucleotides cross the picture to their places a quarter turn away.
  const float travel = mean_travel_3to4(fitted), travel_given = mean_travel_3to4(given);
  INFO("mean travel of a nucleotide: fitted " << travel << ", unfitted " << travel_given
                                              << " (structure radius " << fitted.structure_radius << ")");
  CHECK(travel < 0.5f * travel_given);
}

TEST_CASE("a fitted 3D layout is no farther from the structure than the unfitted one", "[layout_fit]") {
  for (const Structure& s : {snodin(), demo_files()}) {
    const Layout fitted = align_layout3d(s.layout3d, s.strands, s.design);
    const float before = layout_rmsd(s.layout3d, s), after = layout_rmsd(fitted, s);
    INFO("RMSD unfitted " << before << ", fitted " << after);
    CHECK(after <= before + 1e-4f);
    // Fitting is rigid and finds the same pose from any starting rotation.
    const glm::mat3 q = glm::mat3(glm::rotate(glm::mat4(1.0f), 2.0f, glm::normalize(glm::vec3(1, 2, 3))));
    CHECK(layout_rmsd(align_layout3d(rotated(s.layout3d, q), s.strands, s.design), s) ==
          Approx(after).margin(1e-3f));
    // Centred on the origin (levels 3 and 4 look at it).
    const auto pts = layout_nucleotide_points(fitted, s.strands);
    std::vector<glm::vec3> all;
    for (const auto& p : pts) all.insert(all.end(), p.begin(), p.end());
    CHECK(glm::length(centroid(all)) < 1e-3f);
  }
}

TEST_CASE("mid-way through 4 -> 5 the plane keeps its projected area", "[layout_fit]") {
  const Structure s = snodin();
  const Layout fitted = align_layout3d(s.layout3d, s.strands, s.design);
  const float a0 = projected_area(morph(fitted, s, 0.0f)), a1 = projected_area(morph(fitted, s, 1.0f));
  // t = 0.5 as the issue asks, and t = 0.65 where the morph weight is 0.5 (the geometry half-way).
  for (const float t : {0.5f, 0.65f}) {
    const float mid = projected_area(morph(fitted, s, t));
    INFO("t = " << t << ": area at t = 0: " << a0 << ", t = 1: " << a1 << ", mid-way: " << mid);
    CHECK(mid >= 0.7f * std::min(a0, a1));
    // The defect it fixes: the layout as given (not fitted) shrinks more on the way.
    const float mid_unfitted = projected_area(morph(s.layout3d, s, t));
    INFO("unfitted mid-way: " << mid_unfitted);
    CHECK(mid_unfitted < mid);
  }
}

TEST_CASE("generated 2D layouts of the demo structures have no crossing strands", "[layout_fit]") {
  for (std::size_t n : {std::size_t(768), std::size_t(20000)}) {
    const Structure s = demo_tile(n);
    const Layout l2 = generated_layout2d(s.strands, s.design, s.partner);
    INFO(n << " nucleotides, " << s.strands.size() << " strands");
    CHECK(count_crossings(l2) == 0);
  }
}

TEST_CASE("generated 2D and 3D layouts share one orientation", "[layout_fit]") {
  const Structure s = demo_tile(768);
  const Layout l3 = auto_layout3d(s.strands, s.design);
  const Layout l2 = auto_layout2d(l3);
  // The 2D layout is the 3D one seen from the front (lanes apart): the rotation between the two
  // control polygons is (almost) none.
  glm::dvec2 c2(0.0), c3(0.0);
  std::size_t n = 0;
  for (std::size_t k = 0; k < l2.strands.size(); ++k)
    for (std::size_t i = 0; i < l2.strands[k].points.size(); ++i, ++n) {
      c2 += glm::dvec2(l2.strands[k].points[i].p);
      c3 += glm::dvec2(l3.strands[k].points[i].p);
    }
  c2 /= double(n), c3 /= double(n);
  double cross = 0.0, dot = 0.0;
  for (std::size_t k = 0; k < l2.strands.size(); ++k)
    for (std::size_t i = 0; i < l2.strands[k].points.size(); ++i) {
      const glm::dvec2 a = glm::dvec2(l3.strands[k].points[i].p) - c3,
                       b = glm::dvec2(l2.strands[k].points[i].p) - c2;
      cross += a.x * b.y - a.y * b.x;
      dot += a.x * b.x + a.y * b.y;
    }
  CHECK(std::abs(std::atan2(cross, dot)) < 0.02);  // about 1 degree
  CHECK(dot > 0.0);
}

TEST_CASE("generated 2D layout of Snodin's plane from its configuration", "[layout_fit]") {
  // Its first frame is crumpled: the U shapes' rungs cross other strands (5 crossings), so the
  // pairless V shapes (none) are drawn.
  const Structure s = snodin();
  CHECK(count_crossings(auto_layout2d(auto_layout3d(s.strands, s.design, s.partner))) > 0);
  CHECK(count_crossings(generated_layout2d(s.strands, s.design, s.partner)) == 0);
}

TEST_CASE("generated 2D layouts draw the demo tile's staples as U shapes on lanes", "[layout_fit]") {
  // The front view of the paired 3D layout: each staple's two domains on neighbouring helices joined
  // by a rung at the crossover, as origami is drawn (the pairless layout zigzags: V shapes).
  for (std::size_t n : {std::size_t(768), std::size_t(20000)}) {
    const Structure s = demo_tile(n);
    const Layout l2 = generated_layout2d(s.strands, s.design, s.partner);
    int staples = 0, u_shapes = 0;
    for (std::size_t k = 0; k < s.strands.size(); ++k) {
      if (s.strands[k].size() != 32) continue;
      ++staples;
      std::vector<int> ks;
      for (const auto& p : l2.strands[k].points) ks.push_back(p.k);
      if (ks != std::vector<int>{0, 15, 16, 31}) continue;
      // A U: the two domains run (anti)parallel, the rung across them.
      const auto& p = l2.strands[k].points;
      const glm::vec2 d1 = glm::normalize(glm::vec2(p[1].p - p[0].p)),
                      d2 = glm::normalize(glm::vec2(p[3].p - p[2].p));
      const glm::vec2 rung = glm::normalize(glm::vec2(p[2].p - p[1].p));
      if (glm::dot(d1, d2) < -0.95f && std::abs(glm::dot(d1, rung)) < 0.2f) ++u_shapes;
    }
    INFO(n << " nucleotides: " << staples << " staples, " << u_shapes << " U shapes");
    CHECK(staples >= 10);
    CHECK(u_shapes == staples);
    CHECK(count_crossings(l2) == 0);
  }
}

TEST_CASE("generated 3D layouts keep both corners of every crossover", "[layout_fit]") {
  // Every staple of the demo tile and of Snodin's plane has two 16-nt domains on neighbouring helices:
  // with the designed pairs its 3D layout is a U (ends and both crossover corners), not a V.
  for (const Structure& s : {demo_tile(768), snodin()}) {
    const Layout with_pairs = auto_layout3d(s.strands, s.design, s.partner);
    const Layout without = auto_layout3d(s.strands, s.design);
    int u_shapes = 0, u_without = 0, staples = 0;
    for (std::size_t k = 0; k < s.strands.size(); ++k) {
      if (s.strands[k].size() != 32) continue;
      ++staples;
      auto is_u = [](const StrandLayout& l) {
        std::vector<int> ks;
        for (const auto& p : l.points) ks.push_back(p.k);
        return ks == std::vector<int>{0, 15, 16, 31};
      };
      u_shapes += is_u(with_pairs.strands[k]);
      u_without += is_u(without.strands[k]);
    }
    INFO(staples << " staples, " << u_shapes << " drawn as U with the pairs, " << u_without << " without");
    CHECK(staples >= 10);
    CHECK(u_shapes >= staples - 2);  // Snodin's two edge staples are not bridged in its first frame
    CHECK(u_without < u_shapes);
  }
}
