// Which data each level needs: the gate for simulated positions and the smoothing radius.
#include <catch2/catch.hpp>

#include "synopset/analysis/smoothed_trajectory.hpp"
#include "synopset/scene/levels.hpp"

using namespace synopset::scene;

TEST_CASE("simulated positions are drawn above level 4 only, as the 4 -> 5 transition starts", "[scene]") {
  // The CLI gated on > 4 and the server on >= 4: level 4 itself draws the 3D schematic only.
  for (double level : {1.0, 2.0, 3.0, 3.5, 4.0}) CHECK_FALSE(draws_simulation(level));
  for (double level : {4.001, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0}) CHECK(draws_simulation(level));
}

TEST_CASE("the smoothing radius is full on (4, 5] and shrinks to 0 over 5 -> 6", "[scene]") {
  const int full = synopset::analysis::kDefaultSmoothingRadius;
  for (double level : {1.0, 3.0, 4.0}) CHECK(smoothing_radius(level) == 0);  // nothing simulated
  for (double level : {4.001, 4.5, 5.0}) CHECK(smoothing_radius(level) == full);
  CHECK(smoothing_radius(5.2) == 10);  // lround(12 * 0.8)
  CHECK(smoothing_radius(5.5) == full / 2);
  CHECK(smoothing_radius(5.75) == full / 4);
  CHECK(smoothing_radius(5.999) == 0);
  for (double level : {6.0, 6.5, 7.0}) CHECK(smoothing_radius(level) == 0);
  for (double level = 5.0; level < 6.0; level += 0.01)
    CHECK(smoothing_radius(level + 0.01) <= smoothing_radius(level));
}
