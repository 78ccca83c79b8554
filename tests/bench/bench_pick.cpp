// Cost of `pick` (issue 22) on the server's path: picked_message on a scene the stream drew (1280x720),
// for Snodin's plane (../shared/data) and the 768-nt demo, at every level and three transitions. Split:
// renderer::pick (draw list rebuilt from the scene + ray cast) and the rest (frame read, pair search).
// Nothing here runs per stream frame: a frame only keeps its scene. Prints `BENCH {json}` lines
// (tests/bench/README.md); `--quick` picks fewer pixels.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "pick_job.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/renderer/pick.hpp"
#include "synopset/scene/scene_builder.hpp"
#include "test_data.hpp"

using namespace synopset;
namespace fs = std::filesystem;

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::shared_ptr<net::Dataset> open_dataset(const fs::path& dir, const fs::path& cache) {
  net::DatasetOptions opt;
  opt.cache_dir = cache;
  auto d = std::make_shared<net::Dataset>(net::discover_dataset(dir), opt);
  d->start();
  if (!d->wait_ready(std::chrono::seconds(300)))
    throw std::runtime_error("dataset not ready: " + dir.string());
  return d;
}

void bench(const std::string& name, const std::shared_ptr<net::Dataset>& d, int grid) {
  scene::SceneBuilder builder(d->source());
  for (const double level : {1.0, 2.0, 3.0, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0}) {
    scene::View view;
    view.level = level;
    auto scene = std::make_shared<renderer::Scene>();
    builder.build(view, *scene);
    std::vector<double> on_nucleotide, elsewhere, renderer_part;
    for (int gy = 0; gy < grid; ++gy)
      for (int gx = 0; gx < grid; ++gx) {
        const double x = (gx + 0.5) * view.width / grid, y = (gy + 0.5) * view.height / grid;
        auto t0 = std::chrono::steady_clock::now();
        renderer::pick(*scene, x, y);
        renderer_part.push_back(ms_since(t0));
        net::PickJob job{d, scene, protocol::Pick{x, y, std::nullopt}, 1, 0, 0};
        t0 = std::chrono::steady_clock::now();
        const auto m = net::picked_message(job);
        (m.nucleotide ? on_nucleotide : elsewhere).push_back(ms_since(t0));
      }
    std::printf(
        "BENCH {\"figure\": \"pick_%s_L%.1f_1280x720_ms\", \"value\": %.3f, \"unit\": \"ms\", \"n\": %zu, "
        "\"note\": \"picked_message on a nucleotide (median; with the frame read and pair search); elsewhere "
        "%.3f ms (n %zu); renderer::pick alone (draw list + ray cast) %.3f ms\"}\n",
        name.c_str(), level, median(on_nucleotide), on_nucleotide.size(), median(elsewhere), elsewhere.size(),
        median(renderer_part));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  fs::path data_dir, tmp = fs::temp_directory_path();
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    if (!std::strcmp(argv[i], "--data-dir") && i + 1 < argc) data_dir = argv[++i];
    if (!std::strcmp(argv[i], "--tmp-dir") && i + 1 < argc) tmp = argv[++i];
  }
  const fs::path scratch = tmp / ("synopset-bench-pick-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const int grid = quick ? 6 : 16;
  try {
    fs::path demo = data_dir.empty() ? fs::path() : data_dir / "demo-768";
    if (demo.empty() || !fs::exists(demo)) {
      demo::DemoOptions o;
      o.nucleotides = 768;
      o.frames = 20;
      demo = scratch / "demo";
      demo::write_demo(demo, o);
    }
    bench("demo768", open_dataset(demo, scratch / "cache"), grid);
    try {
      bench("snodin", open_dataset(test::shared_data("snodin-plane-37C"), scratch / "cache"), grid);
    } catch (const test::DataMissing& e) {
      std::fprintf(stderr, "bench_pick: Snodin's plane skipped: %s\n", e.what());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pick: %s\n", e.what());
    fs::remove_all(scratch);
    return 1;
  }
  fs::remove_all(scratch);
  return 0;
}
