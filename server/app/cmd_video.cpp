// `synopset video`: a tour (issue 23) rendered to an MP4 or WebM file, no server; a thin client of the
// scene pipeline and server/video, as server video jobs are.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "dataset_inputs.hpp"
#include "synopset/analysis/display.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/renderer.hpp"
#include "synopset/video/tour_video.hpp"

namespace synopset::app {
namespace {

namespace fs = std::filesystem;
namespace rd = synopset::renderer;

struct VideoArgs {
  std::vector<std::string> inputs;
  FileOverrides overrides;
  std::string tour, output;
  std::string quality = "full", pbc = "center", palette = "default", egl = "auto";
  CommonOptions common;
};

/// A progress bar with the rate and ETA on stderr: redrawn in place (5 times a second) on a terminal,
/// a line every 5 s otherwise.
class ProgressBar {
 public:
  void update(const video::VideoProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = p.done == p.total;
    if (!last && now - last_ < (tty_ ? std::chrono::milliseconds(200) : std::chrono::seconds(5))) return;
    last_ = now;
    constexpr int kWidth = 30;
    const double fraction = p.total == 0 ? 1.0 : static_cast<double>(p.done) / static_cast<double>(p.total);
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "%svideo [%s%s] %5.1f %% (%zu/%zu frames), %.1f frames/s, ETA %.0f s%s",
                 tty_ ? "\r" : "", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), 100.0 * fraction, p.done, p.total, p.per_second,
                 p.eta_s, tty_ && !last ? "" : "\n");
  }

 private:
  std::chrono::steady_clock::time_point last_{};
  bool tty_ = ::isatty(STDERR_FILENO) != 0;
};

void print_timings(const video::TourVideo& v, const rd::Renderer& renderer) {
  const double n = static_cast<double>(std::max<std::size_t>(1, v.frames_done()));
  const auto& t = v.timings();
  std::fprintf(stderr, "%s; per frame: scene %.1f ms, render %.1f ms, captions %.1f ms, encode %.1f ms\n",
               renderer.description().c_str(), t.scene_ms / n, t.render_ms / n, t.caption_ms / n,
               t.encode_ms / n);
}

int run_video(const VideoArgs& args) {
  try {
    video::Tour tour = video::read_tour(args.tour);
    video::VideoOptions options;
    DatasetInputs inputs = resolve_dataset_inputs(args.inputs);
    apply_overrides(args.overrides, inputs.files);
    options.strand_order = inputs.strand_order;
    std::vector<std::string> warnings;
    auto source = scene::Source::load(inputs.files, store_options(args.common), warnings);
    for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
    options.quality = args.quality == "interactive" ? rd::Quality::interactive : rd::Quality::full;
    options.palette = *rd::parse_palette(args.palette);  // CLI checks the choices
    options.pbc = *analysis::parse_pbc_mode(args.pbc);
    video::TourVideo video(std::move(source), std::move(tour), args.output, options);
    rd::RendererOptions ro;
    ro.platform = args.egl == "device"        ? rd::EglPlatform::device
                  : args.egl == "surfaceless" ? rd::EglPlatform::surfaceless
                                              : rd::EglPlatform::automatic;
    auto renderer = rd::Renderer::create(ro);
    ProgressBar bar;
    while (video.step(*renderer)) bar.update(video.progress());
    bar.update(video.progress());
    print_timings(video, *renderer);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "synopset video: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_video_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<VideoArgs>();
  auto* cmd = app.add_subcommand(
      "video",
      "Render a tour (JSON: segments of frames, levels, camera, captions) to MP4 (H.264) or WebM (VP9)");
  add_dataset_inputs(*cmd, args->inputs);
  add_file_overrides(*cmd, args->overrides);
  cmd->add_option("--tour", args->tour, "Tour file (JSON; README \"Story videos\")")->required();
  cmd->add_option("-o,--output", args->output, "Output video (.mp4: H.264, .webm: VP9)")->required();
  cmd->add_option("--render-quality", args->quality, "interactive or full (default full)")
      ->check(CLI::IsMember({"interactive", "full"}));
  cmd->add_option("--pbc", args->pbc, "center, box or none (simulated positions: levels above 4)")
      ->check(CLI::IsMember({"center", "centre", "box", "none"}));
  cmd->add_option("--palette", args->palette, "Status colours: default or cvd (colour-blind safe)")
      ->check(CLI::IsMember({"default", "cvd"}));
  cmd->add_option("--egl", args->egl, "EGL platform: auto, device or surfaceless")
      ->check(CLI::IsMember({"auto", "device", "surfaceless"}));
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_video(*args); });
}

}  // namespace synopset::app
