// Benchmark of the detailed levels (SPEC §6): frames/s of levels 5, 6, 7 and the transition L = 4.5
// (and 5.5, 6.5) at 1280x720 and 1920x1080, for Snodin's plane (768 nt, ../shared/data) and a
// generated structure of 10^5 nucleotides (ideal B-DNA duplexes in a grid). Render, read-back and JPEG
// encode are timed apart. Prints `BENCH {json}` lines (tests/bench/README.md); `--images DIR` also
// writes one PNG per case, `--quick` renders fewer repetitions and skips 1920x1080 for 10^5 nt.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/image.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/renderer.hpp"
#include "test_scenes.hpp"

using namespace synopset::renderer;

namespace {

// Ideal B-DNA duplexes of 50 bp on a square grid, 10^5 nucleotides in all.
Scene generated_scene(std::size_t nucleotides) {
  Scene s;
  const int bp = 50;
  const std::size_t duplexes = nucleotides / (2 * bp);
  const int side = int(std::ceil(std::sqrt(double(duplexes))));
  for (std::size_t d = 0; d < duplexes; ++d) {
    const glm::vec3 base(float(int(d) % side) * 3.0f, float(int(d) / side) * 3.0f, 0.0f);
    for (int strand = 0; strand < 2; ++strand) {
      SceneStrand st;
      st.id = int(s.strands.size()) + 1;
      st.colour = strand_colour(s.strands.size());
      for (int k = 0; k < bp; ++k) {
        const int j = strand == 0 ? k : bp - 1 - k;  // 5'->3' runs opposite on the partner
        const float th = 0.6f * float(j) + (strand == 0 ? 0.0f : 3.14159f);
        const glm::vec3 radial(std::cos(th), std::sin(th), 0.0f);
        st.nucleotides.push_back(int(s.positions.size()));
        s.positions.push_back(base + glm::vec3(0, 0, 0.39f * float(j) - 10.0f) +
                              0.55f * glm::vec3(radial.y, radial.z, radial.x));
        s.a1.push_back(-glm::vec3(radial.y, radial.z, radial.x));
        s.a3.push_back(glm::vec3(0, 0, strand == 0 ? 1.0f : -1.0f));
        s.status.push_back(test::pattern_status(int(s.positions.size())));
        s.base.push_back(Base(j % 4));
      }
      s.strands.push_back(std::move(st));
    }
  }
  s.structure_radius = bounding_radius(s.positions);
  return s;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string images, only_case;
  std::vector<float> only_levels;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a == "--images" && i + 1 < argc) images = argv[++i];
    if (a == "--level" && i + 1 < argc) only_levels.push_back(std::stof(argv[++i]));
    if (a == "--case" && i + 1 < argc) only_case = argv[++i];
  }
  auto renderer = Renderer::create();
  std::fprintf(stderr, "%s\n", renderer->description().c_str());
  JpegEncoder jpeg;
  std::vector<std::uint8_t> bytes;
  struct Case {
    std::string name;
    Scene scene;
  };
  std::vector<Case> cases;
  cases.push_back({"768nt", test::snodin_scene(1280, 720)});
  cases.push_back({"100knt", generated_scene(100000)});
  const int reps = quick ? 3 : 7;
  for (auto& c : cases) {
    if (!only_case.empty() && c.name != only_case) continue;
    for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
      if (quick && w == 1920) continue;
      Scene scene = c.scene;
      scene.width = w;
      scene.height = h;
      scene.camera.yaw = 0.5f;
      scene.camera.pitch = 0.35f;
      const Camera base = scene.camera;
      for (float level : {4.5f, 5.0f, 5.5f, 6.0f, 6.5f, 7.0f}) {
        if (!only_levels.empty() &&
            std::find(only_levels.begin(), only_levels.end(), level) == only_levels.end())
          continue;
        scene.level = level;
        scene.camera = camera_for_level(scene, level, base);  // what `--camera auto` shows
        for (Quality q : {Quality::interactive, Quality::full}) {
          scene.quality = q;
          Image img;
          std::vector<double> total, build, gpu, readback, encode;
          for (int r = 0; r < reps; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            renderer->render(scene, img);
            const auto t1 = std::chrono::steady_clock::now();
            jpeg.encode_into(img, 80, bytes);
            encode.push_back(ms_since(t1));
            total.push_back(ms_since(t0));
            build.push_back(renderer->last_timings().build_ms);
            gpu.push_back(renderer->last_timings().gpu_ms);
            readback.push_back(renderer->last_timings().readback_ms);
          }
          const char* qn = q == Quality::full ? "full" : "interactive";
          const double fps = 1000.0 / median(total);
          std::printf(
              "BENCH {\"figure\": \"render_levels_%s_L%.1f_%dx%d_%s_fps\", \"value\": %.2f, \"unit\": "
              "\"frames/s\", "
              "\"goal\": \">= 20 (768 nt, 1280x720)\", \"n\": %d, \"min\": %.2f, \"max\": %.2f, \"note\": "
              "\"build %.1f ms, "
              "gpu %.1f ms, readback %.1f ms, jpeg %.1f ms, %llu spheres, %llu mesh triangles\"}\n",
              c.name.c_str(), level, w, h, qn, fps, reps,
              1000.0 / *std::max_element(total.begin(), total.end()),
              1000.0 / *std::min_element(total.begin(), total.end()), median(build), median(gpu),
              median(readback), median(encode),
              static_cast<unsigned long long>(renderer->last_counts().sphere_instances),
              static_cast<unsigned long long>(renderer->last_counts().mesh_triangles));
          std::fflush(stdout);
          if (!images.empty()) {
            char name[128];
            std::snprintf(name, sizeof name, "%s/%s_L%.1f_%dx%d_%s.png", images.c_str(), c.name.c_str(),
                          level, w, h, qn);
            write_image(name, img);
          }
        }
      }
    }
  }
  return 0;
}
