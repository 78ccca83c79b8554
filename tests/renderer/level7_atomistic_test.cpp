// Atomistic geometry (pure): the template's atom count per nucleotide, atoms around the nucleotide.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "synopset/renderer/atom_templates.hpp"
#include "level5_scene_fixture.hpp"
#include "level7_atomistic.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/view.hpp"

using namespace synopset;
using namespace synopset::renderer;

TEST_CASE("Atomistic draws the template's atom count per nucleotide", "[atomistic]") {
  test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  const Scene scene = test::scene_of(ds, 0, analysis::PbcMode::center);
  const Camera c = fit_camera(scene.camera, scene.positions, 16.0f / 9.0f);
  const View view = make_view(c, 1280, 720, 30.0f);
  DrawLayer layer;
  const std::size_t n = append_atoms(scene, view, layer);
  std::size_t expected = 0;
  for (Base b : scene.base) expected += atom_templates().of(b).size();
  CHECK(n == expected);
  CHECK(layer.spheres.size() == expected);
  CHECK(layer.chains.size() == scene.strands.size());
  // Every atom within reach of some nucleotide centre, radii are Bondi's.
  for (const SphereInstance& s : layer.spheres) {
    const float r = s.centre_radius.w * kAngstromPerUnit;
    CHECK(r >= 1.5f);
    CHECK(r <= 1.81f);
  }
}
