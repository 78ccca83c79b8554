// GL test of Atomistic (issue 5): the GPU draws the template's atom count per nucleotide (counted with
// GL_PRIMITIVES_GENERATED), and a single nucleotide shows its elements' colours.
#include <catch2/catch.hpp>

#include <memory>

#include "synopset/renderer/atom_templates.hpp"
#include "level5_scene_fixture.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset;
using namespace synopset::renderer;

namespace {

Scene atomistic_scene(const synopset::test::Dataset& ds) {
  Scene scene = synopset::test::scene_of(ds, 0, analysis::PbcMode::center);
  scene.width = 320;
  scene.height = 240;
  scene.level = 7.0f;
  for (auto& s : scene.strands) s.colour = glm::vec3(0.5f);
  scene.camera = fit_camera(scene.camera, scene.positions, 4.0f / 3.0f);
  return scene;
}

struct Hues {
  int magenta = 0, blue = 0;
};
// Oxygen (magenta, colours.hpp: element_colour; no longer the incorrect status's red) and nitrogen
// (blue) atoms blended with a grey strand stay clearly magenta or blue; carbon, the grey halo and the
// background are neither.
Hues element_hues(const Image& img) {
  Hues h;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
    h.magenta += r > g + 60 && b > g + 40;
    h.blue += b > r + 50 && b > g + 40;
  }
  return h;
}

}  // namespace

TEST_CASE("Atomistic: the GPU draws the template's atom count per nucleotide", "[gl][atomistic]") {
  synopset::test::Dataset ds("oxdna-runs/duplex20-melt", "generated.top", "trajectory.dat");
  auto gl = Renderer::create();

  SECTION("the whole duplex, every nucleotide in view") {
    const Scene scene = atomistic_scene(ds);
    std::uint64_t expected = 0;
    for (Base b : scene.base) expected += atom_templates().of(b).size();
    REQUIRE(expected > 15 * scene.size());  // about 20 heavy atoms per nucleotide
    Image img;
    gl->render(scene, img);
    CHECK(gl->last_counts().sphere_instances == expected);
  }

  SECTION("one nucleotide of each base type") {
    const Scene full = atomistic_scene(ds);
    int found = 0;
    for (Base b : {Base::A, Base::G, Base::C, Base::T}) {
      std::int32_t nt = -1;
      for (std::size_t i = 0; i < full.size() && nt < 0; ++i)
        if (full.base[i] == b) nt = std::int32_t(i);
      if (nt < 0) continue;  // the duplex's sequence decides which bases exist
      ++found;
      Scene one = full;
      one.strands.resize(1);
      one.strands[0].nucleotides = {nt};
      one.camera = fit_camera(full.camera, {full.positions[std::size_t(nt)]}, 4.0f / 3.0f);
      Image img;
      gl->render(one, img);
      const std::size_t atoms = atom_templates().of(b).size();
      INFO("base " << int(b) << ", nucleotide " << nt);
      CHECK(gl->last_counts().sphere_instances == atoms);
      const Hues h = element_hues(img);
      INFO("magenta pixels " << h.magenta << ", blue pixels " << h.blue);
      CHECK(h.magenta > 100);
      CHECK(h.blue > 100);
      if (h.magenta <= 100 || h.blue <= 100)
        renderer::test::save_image(img, "atomistic_one_" + std::to_string(nt));
    }
    CHECK(found >= 2);
  }
  CHECK(gl->gl_error_count() == 0);
}
