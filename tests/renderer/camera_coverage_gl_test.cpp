// GL test (label `gl`) of the camera that finds the structure (issue 18): at level 5, 1280x720, the
// world frame and the automatic camera make Snodin's plane and a rod written at a random orientation
// span at least 80 % of the limiting image side, in drawn pixels.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

Renderer& gl() {
  static std::unique_ptr<Renderer> r = Renderer::create();
  return *r;
}

/// Fraction of the limiting side spanned by the drawn (non-background) pixels.
float drawn_coverage(const Image& img) {
  int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      if (p[0] > 245 && p[1] > 245 && p[2] > 245) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  if (x1 < 0) return 0.0f;
  return std::max(float(x1 - x0 + 1) / float(img.width), float(y1 - y0 + 1) / float(img.height));
}

/// A 600-bp duplex along a random direction: two strands of 600 nucleotides.
Scene rod_scene(int width, int height) {
  Scene scene;
  scene.width = width;
  scene.height = height;
  const glm::mat3 q =
      glm::mat3(glm::rotate(glm::mat4(1.0f), 1.9f, glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f))));
  for (int s = 0; s < 2; ++s) {
    SceneStrand strand;
    strand.id = s + 1;
    strand.colour = strand_colour(static_cast<std::size_t>(s));
    for (int i = 0; i < 600; ++i) {
      const int k = s == 0 ? i : 599 - i;
      const float a = float(k) * 6.2831853f / 10.5f + (s == 0 ? 0.0f : 2.4f);
      strand.nucleotides.push_back(int(scene.positions.size()));
      scene.positions.push_back(q * glm::vec3(0.39f * float(k), 0.6f * std::cos(a), 0.6f * std::sin(a)));
      scene.status.push_back(test::pattern_status(i));
      scene.base.push_back(Base(i % 4));
    }
    scene.strands.push_back(strand);
  }
  return scene;
}

/// What every builder does: the world frame of the design (here the scene itself), then the
/// automatic camera at level 5 from the front.
float coverage_at_level5(Scene scene, const std::string& name) {
  const WorldFrame frame = principal_world_frame(scene.positions);
  const glm::mat3& r = frame.rotation;
  INFO(name << ": R rows (" << r[0][0] << ", " << r[1][0] << ", " << r[2][0] << ") (" << r[0][1] << ", "
            << r[1][1] << ", " << r[2][1] << ") (" << r[0][2] << ", " << r[1][2] << ", " << r[2][2] << ")");
  CHECK(glm::determinant(r) == Approx(1.0f).margin(1e-5f));
  orient_scene(frame.rotation, frame.centre, scene);
  scene.structure_radius = bounding_radius(scene.positions);
  scene.level = 5.0f;
  scene.camera = camera_for_level(scene, 5.0f, Camera{});
  Image img;
  gl().render(scene, img);
  const float c = drawn_coverage(img);
  if (c < 0.8f) test::save_image(img, name);
  return c;
}

}  // namespace

TEST_CASE("level 5 frames Snodin's plane and a rod across 80 % of the image", "[gl][camera]") {
  const float plane = coverage_at_level5(test::snodin_scene(1280, 720), "coverage_plane");
  const float rod = coverage_at_level5(rod_scene(1280, 720), "coverage_rod");
  INFO("plane " << plane << ", rod " << rod);
  CHECK(plane >= 0.8f);
  CHECK(rod >= 0.8f);
}
