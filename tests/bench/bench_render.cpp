// Benchmark of levels 1-4 (SPEC §6): frames/s end to end (render + read-back + JPEG q80) at 1280x720
// and 1920x1080, presets interactive and full, for Snodin's plane (768 nt, ../shared/data, the authors'
// layouts) and a 10^5-nucleotide structure (`--data-dir DIR` with DIR/demo-100k from `synopset demo`,
// else a generated grid of ideal duplexes with automatic layouts). Render, read-back and encode are timed
// apart. BENCH lines on stdout (tests/bench/README.md); `--quick` renders fewer repetitions.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "synopset/analysis/design.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/renderer.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_scenes.hpp"

using namespace synopset;
using namespace synopset::renderer;

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// A `synopset demo` dataset: frame 0 with statuses from the design pairs and the demo's layouts.
Scene demo_scene(const std::filesystem::path& dir) {
  const auto top = trajectory::read_topology(dir / "demo.top");
  trajectory::StoreOptions o;
  o.use_cache = false;
  auto store = trajectory::TrajectoryStore::open(dir / "trajectory.dat", top.size(), o);
  trajectory::Frame f;
  store->read_frame(0, f);
  const auto design = analysis::load_design(dir / "design_pairs.txt", top);
  const auto bonds = analysis::analyse_frame(top, design, f, 0);
  Scene s;
  std::vector<StrandShape> shapes;
  for (std::size_t i = 0; i < top.strands.size(); ++i) {
    SceneStrand st;
    st.id = top.strands[i].id;
    st.nucleotides = top.strands[i].five_to_three;
    st.colour = strand_colour(i);
    shapes.push_back({st.id, int(st.nucleotides.size()), !top.new_format});
    s.strands.push_back(std::move(st));
  }
  glm::dvec3 mean(0.0);
  for (const auto& r : f.r) mean += r;
  mean /= double(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    s.positions.push_back(glm::vec3(f.r[i] - mean));
    s.status.push_back(Status(static_cast<std::uint8_t>(bonds.status[i])));
    s.base.push_back(Base::other);
  }
  s.structure_radius = bounding_radius(s.positions);
  s.layout2d = resolve_layout(read_layout(dir / "demo.finalShape"), shapes);
  s.layout3d =
      layout3d_to_world(resolve_layout(read_layout(dir / "demo.finalShape3D"), shapes), s.structure_radius);
  return s;
}

/// 10^5 nucleotides without a demo: duplexes of 50 bp on a grid, automatic layouts.
Scene generated_scene(std::size_t nucleotides) {
  Scene s;
  const int bp = 50;
  const std::size_t duplexes = nucleotides / (2 * bp);
  const int side = int(std::ceil(std::sqrt(double(duplexes))));
  std::vector<std::vector<std::int32_t>> strands;
  for (std::size_t d = 0; d < duplexes; ++d) {
    const glm::vec3 base(float(int(d) % side) * 2.6f, float(int(d) / side) * 2.6f, 0.0f);
    for (int strand = 0; strand < 2; ++strand) {
      SceneStrand st;
      st.id = int(s.strands.size()) + 1;
      st.colour = strand_colour(s.strands.size());
      for (int k = 0; k < bp; ++k) {
        const int j = strand == 0 ? k : bp - 1 - k;
        const float th = 0.6f * float(j) + (strand == 0 ? 0.0f : 3.14159f);
        st.nucleotides.push_back(int(s.positions.size()));
        s.positions.push_back(base + glm::vec3(0.6f * std::cos(th), 0.39f * float(j), 0.6f * std::sin(th)));
        s.status.push_back(test::pattern_status(int(s.positions.size())));
        s.base.push_back(Base(j % 4));
      }
      strands.push_back(st.nucleotides);
      s.strands.push_back(std::move(st));
    }
  }
  s.structure_radius = bounding_radius(s.positions);
  s.layout3d = auto_layout3d(strands, s.positions);
  s.layout2d = auto_layout2d(s.layout3d);
  return s;
}

struct Case {
  std::string name;
  Scene scene;
};

/// Frames/s of the case through `r`, interleaved rep by rep with the same frame through `bare` (no AO,
/// normal filter or halo): the in-run baseline for what post-processing costs.
void run_case(Renderer& r, Renderer& bare, JpegEncoder& jpeg, Case& c, float level, int w, int h, Quality q,
              int reps) {
  Scene& s = c.scene;
  s.level = level;
  s.width = w;
  s.height = h;
  s.quality = q;
  s.camera = front_camera(s.structure_radius, w, h);
  if (level >= 4.0f) s.camera.yaw = 0.5f, s.camera.pitch = 0.35f;
  Image img;
  std::vector<std::uint8_t> bytes;
  std::vector<double> total, build, gpu, readback, encode, bare_total;
  for (int i = 0; i < reps + 2; ++i) {
    const auto b0 = std::chrono::steady_clock::now();
    bare.render(s, img);
    jpeg.encode_into(img, 80, bytes);
    if (i >= 2) bare_total.push_back(ms_since(b0));
    const auto t0 = std::chrono::steady_clock::now();
    r.render(s, img);
    const auto t1 = std::chrono::steady_clock::now();
    jpeg.encode_into(img, 80, bytes);
    const double enc = ms_since(t1), all = ms_since(t0);
    if (i < 2) continue;  // warm-up: shader variants compile on first use
    const auto& t = r.last_timings();
    total.push_back(all), build.push_back(t.build_ms), gpu.push_back(t.gpu_ms),
        readback.push_back(t.readback_ms);
    encode.push_back(enc);
  }
  const auto st = bench::stats_of(total);
  bench::Figure f;
  const std::string qn = q == Quality::full ? "full" : "interactive";
  f.figure = "render_fps_l" + std::to_string(int(level)) + "_" + c.name + "_" + std::to_string(w) + "x" +
             std::to_string(h) + "_" + qn;
  f.value = 1000.0 / st.median;
  f.unit = "frames/s";
  f.goal = c.name == "768nt" ? (w == 1280 ? ">= 20 (llvmpipe)" : "") : ">= 5 (llvmpipe, 1280x720)";
  f.baseline = "the same render without AO, normal filter and halo";
  f.baseline_ratio = bench::stats_of(bare_total).median / st.median;
  f.stats.n = st.n;
  f.stats.min = 1000.0 / st.max;
  f.stats.max = 1000.0 / st.min;
  char note[256];
  std::snprintf(note, sizeof note, "median ms: build %.1f, render %.1f, read-back %.2f, jpeg %.1f (%zu KB)",
                bench::stats_of(build).median, bench::stats_of(gpu).median, bench::stats_of(readback).median,
                bench::stats_of(encode).median, bytes.size() / 1024);
  f.note = note;
  bench::print_figure(f);
  std::fprintf(stderr, "%-48s %6.1f fps  %s\n", f.figure.c_str(), f.value, note);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string data_dir;
  float only_level = 0.0f;  // --level K: only that level
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a == "--data-dir" && i + 1 < argc) data_dir = argv[++i];
    if (a == "--level" && i + 1 < argc) only_level = std::stof(argv[++i]);
  }
  try {
    auto renderer = Renderer::create();
    RendererOptions bare_options;
    bare_options.post_processing = false;
    auto bare = Renderer::create(bare_options);
    std::fprintf(stderr, "%s\ncalibration loop: %.0f ms\n", renderer->description().c_str(),
                 bench::calibration_ms());
    JpegEncoder jpeg;
    std::vector<Case> cases;
    cases.push_back({"768nt", test::snodin_scene(1280, 720)});
    const std::filesystem::path demo = data_dir.empty() ? "" : std::filesystem::path(data_dir) / "demo-100k";
    if (!data_dir.empty() && std::filesystem::exists(demo / "dataset.json"))
      cases.push_back({"100knt", demo_scene(demo)});
    else
      cases.push_back({"100knt", generated_scene(100000)});
    std::fprintf(stderr, "100knt case: %zu nucleotides, %zu strands (%s)\n", cases[1].scene.size(),
                 cases[1].scene.strands.size(), data_dir.empty() ? "generated grid" : demo.c_str());
    const int reps = quick ? 3 : 8;
    for (auto& c : cases)
      for (float level : {1.0f, 2.0f, 3.0f, 4.0f}) {
        if (only_level > 0.0f && level != only_level) continue;
        for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}})
          for (Quality q : {Quality::interactive, Quality::full}) {
            if (quick && (w == 1920 || c.name != "768nt") && q == Quality::full) continue;
            run_case(*renderer, *bare, jpeg, c, level, w, h, q,
                     c.name == "768nt" ? reps : std::max(2, reps / 2));
          }
      }
    std::fprintf(stderr, "calibration loop after: %.0f ms\n", bench::calibration_ms());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
