// Precise Snakes geometry (pure): tubes through the backbone sites, cut at periodic crossings.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "level5_precise_snakes.hpp"
#include "level5_scene_fixture.hpp"
#include "representation.hpp"

using namespace synopset;
using namespace synopset::renderer;

TEST_CASE("snakes break where a strand crosses the box with --pbc box, not with --pbc center", "[snakes]") {
  test::Dataset ds("oxdna-runs/duplex20-pbc", "new_generated.top", "trajectory.dat");
  std::size_t frames_with_breaks_box = 0, pieces_center = 0, strands_center = 0;
  for (std::size_t frame : {0u, 50u, 100u, 150u, 200u, 250u, 299u}) {
    const Scene box = test::scene_of(ds, frame, analysis::PbcMode::box);
    const auto box_pieces = snake_pieces(box, snake_chains(box));
    if (box_pieces.size() > box.strands.size()) ++frames_with_breaks_box;
    const Scene centre = test::scene_of(ds, frame, analysis::PbcMode::center);
    pieces_center += snake_pieces(centre, snake_chains(centre)).size();
    strands_center += centre.strands.size();
    // No piece has a link longer than the break distance.
    for (const auto& p : box_pieces)
      for (std::size_t j = 0; j + 1 < p.chain.points.size(); ++j)
        CHECK(glm::distance(p.chain.points[j], p.chain.points[j + 1]) <= kSnakeBreakDistance);
  }
  CHECK(frames_with_breaks_box >= 3);
  CHECK(pieces_center == strands_center);
}

TEST_CASE("snake chains follow the backbone sites 5' to 3'", "[snakes]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  const Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  const auto sites = backbone_sites(scene);
  const auto chains = snake_chains(scene);
  REQUIRE(chains.size() == 2);
  for (std::size_t s = 0; s < 2; ++s) {
    REQUIRE(chains[s].points.size() == 20);
    for (std::size_t j = 0; j < 20; ++j) CHECK(chains[s].points[j] == sites[scene.strands[s].nucleotides[j]]);
    for (std::size_t j = 0; j + 1 < 20; ++j) {
      const float d = glm::distance(chains[s].points[j], chains[s].points[j + 1]);
      CHECK(d > 0.4f);
      CHECK(d < 1.2f);  // normal backbone link ~0.76
    }
  }
}
