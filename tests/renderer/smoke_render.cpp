// Developer tool: renders the fixture scenes at every level into the working directory.
#include <cstdio>
#include <string>

#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

int main(int argc, char** argv) {
  const int w = argc > 1 ? std::stoi(argv[1]) : 1280, h = argc > 2 ? std::stoi(argv[2]) : 720;
  auto r = Renderer::create();
  std::printf("%s\n", r->description().c_str());
  Scene scene = test::snodin_scene(w, h);
  for (float level : {1.0f, 2.0f, 3.0f, 4.0f}) {
    scene.level = level;
    scene.camera = front_camera(scene.structure_radius, w, h);
    if (level == 4.0f) scene.camera.yaw = 0.5f, scene.camera.pitch = 0.4f;
    for (Quality q : {Quality::full, Quality::interactive}) {
      scene.quality = q;
      Image img;
      for (int rep = 0; rep < 4; ++rep) r->render(scene, img);
      const auto& t = r->last_timings();
      std::printf("level %.0f %s: build %.1f ms gpu %.1f ms readback %.1f ms\n", level,
                  q == Quality::full ? "full" : "interactive", t.build_ms, t.gpu_ms, t.readback_ms);
      test::save_image(
          img, "smoke_level" + std::to_string(int(level)) + (q == Quality::full ? "_full" : "_interactive"));
    }
  }
  return 0;
}
