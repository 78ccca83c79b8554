// Pure tests of layout parsing and mapping (SPEC §2).
#include <catch2/catch.hpp>

#include <glm/glm.hpp>

#include <filesystem>

#include "synopset/renderer/layout.hpp"
#include "test_data.hpp"

using namespace synopset::renderer;

namespace {
std::filesystem::path plane() {
  return synopset::test::shared_data("snodin-plane-37C");
}
}  // namespace

TEST_CASE("the authors' 2D layout parses: CRLF, trailing tabs, no final newline") {
  const LayoutFile f = read_layout(plane() / "plane.finalShape");
  REQUIRE(f.entries.size() == 13);  // the scaffold and its 12 staples
  const auto& scaffold = f.entries[0];
  CHECK(scaffold.strand_id == 1);
  REQUIRE(scaffold.points.size() == 16);
  CHECK(scaffold.points[0].k == 0);
  CHECK(scaffold.points[0].p.x == Approx(-0.6f));
  CHECK(scaffold.points[0].p.y == Approx(0.8f));
  CHECK(scaffold.points[1].k == 47);
  CHECK(scaffold.points.back().k == 383);
  CHECK(f.entries[1].strand_id == 2);
  CHECK(f.entries[1].points.size() == 2);  // line with dozens of trailing tabs
}

TEST_CASE("the authors' 3D layout parses and scales to the structure radius") {
  const LayoutFile f = read_layout(plane() / "plane.finalShape3D");
  REQUIRE(f.entries.size() >= 12);
  std::vector<StrandShape> shapes{{1, 384, true}};
  for (int s = 2; s <= 13; ++s) shapes.push_back({s, 32, true});
  const Layout world = layout3d_to_world(resolve_layout(f, shapes), 20.0f);
  float r = 0.0f;
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const auto& s : world.strands)
    for (const auto& p : s.points) {
      lo = glm::min(lo, p.p);
      hi = glm::max(hi, p.p);
    }
  for (const auto& s : world.strands)
    for (const auto& p : s.points) r = std::max(r, glm::length(p.p));
  CHECK(r == Approx(20.0f).epsilon(1e-4));
  CHECK(glm::length((lo + hi) * 0.5f) == Approx(0.0f).margin(1e-4));
}

TEST_CASE("resolve_layout converts k from file order (classic 3'->5') to 5'->3' and sorts") {
  const LayoutFile f = parse_layout("1\t0\t0 0 0\t9\t1 0 0\r\n2\t0\t0 1 0\t4\t1 1 0", "t.finalShape");
  const Layout l = resolve_layout(f, {{1, 10, true}, {2, 5, false}});
  REQUIRE(l.strands.size() == 2);
  REQUIRE(l.strands[0].points.size() == 2);
  CHECK(l.strands[0].points[0].k == 0);
  CHECK(l.strands[0].points[0].p.x == 1.0f);  // file k = 9 is the 5' end
  CHECK(l.strands[0].points[1].k == 9);
  CHECK(l.strands[1].points[1].k == 4);
  CHECK(l.strands[1].points[1].p.x == 1.0f);
}

TEST_CASE("malformed layouts give file:line errors") {
  auto message = [](const std::string& text) {
    try {
      parse_layout(text, "bad.finalShape");
    } catch (const LayoutError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message("1\t0\t0\t0\t0\n2\t0\t1\t2\n") ==
        "bad.finalShape:2: expected the strand id followed by groups of 4 "
        "numbers 'k x y z', got 3 numbers after the id");
  CHECK(message("\n\nx\t0 0 0 0").rfind("bad.finalShape:3: strand id", 0) == 0);
  CHECK(message("1\t0\t0\tnan\t0").rfind("bad.finalShape:1: coordinate", 0) == 0);
  CHECK(message("1\t-1\t0\t0\t0").rfind("bad.finalShape:1: nucleotide index", 0) == 0);
  CHECK(message("\r\n\t\r\n").rfind("bad.finalShape:2: layout file has no strand lines", 0) == 0);
  const LayoutFile f = parse_layout("1\t0\t0\t0\t0\n7\t0\t0\t0\t0\n", "x.finalShape");
  CHECK_THROWS_WITH(resolve_layout(f, {{1, 3, false}}), "x.finalShape:2: strand 7 is not in the topology");
  const LayoutFile g = parse_layout("1\t5\t0\t0\t0\n", "y.finalShape");
  CHECK_THROWS_WITH(resolve_layout(g, {{1, 3, false}}),
                    "y.finalShape:1: nucleotide 5 is beyond strand 1 (3 nucleotides)");
  CHECK_THROWS_AS(read_layout("/nonexistent/z.finalShape"), LayoutError);
}

TEST_CASE("blank lines in a layout: blanks and tabs only, CRLF and lone-CR lines, true line numbers") {
  // Line 4 is the empty line between two lone CRs; the last line has no newline.
  const LayoutFile f =
      parse_layout("\n \t\r\n1\t0\t0 0 0\t\r\r2\t0\t0 1 0\t\n\t \n3\t0\t1 1 0", "b.finalShape");
  REQUIRE(f.entries.size() == 3);
  CHECK(f.entries[0].line == 3);
  CHECK(f.entries[1].line == 5);
  CHECK(f.entries[2].line == 7);
  CHECK(f.entries[1].strand_id == 2);
  CHECK_THROWS_WITH(parse_layout("\r\n\t\n1\t0\t0 0\r\n", "c.finalShape"),
                    Catch::Contains("c.finalShape:3:"));
}

TEST_CASE("fit_layout2d fits the bounding box into the viewport with a margin, aspect kept") {
  Layout l;
  l.strands.push_back({{{0, {-1.0f, -0.5f, 0.0f}}, {9, {1.0f, 0.5f, 0.0f}}}});
  const Fit2d fit = fit_layout2d(l, 1000, 500, 0.1f);
  // margin 50 px; available 900 x 400; extent 2 x 1 -> scale 400 (height-bound)
  CHECK(fit.scale == Approx(400.0f));
  CHECK(fit.to_pixels({-1.0f, -0.5f}).x == Approx(100.0f));
  CHECK(fit.to_pixels({-1.0f, -0.5f}).y == Approx(50.0f));
  CHECK(fit.to_pixels({1.0f, 0.5f}).y == Approx(450.0f));
  CHECK(fit.to_pixels({0.0f, 0.0f}).x == Approx(500.0f));
}
