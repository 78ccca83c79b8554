// `synopset render`: one image of one frame at a level, no server (SPEC §5); a thin client of the scene
// pipeline (server/scene), as REST images are.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "dataset_inputs.hpp"
#include "synopset/analysis/display.hpp"
#include "synopset/playback/selection.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/image.hpp"
#include "synopset/renderer/renderer.hpp"
#include "synopset/scene/scene_builder.hpp"

namespace synopset::app {
namespace {

namespace an = synopset::analysis;
namespace rd = synopset::renderer;

struct RenderArgs {
  std::vector<std::string> inputs;
  FileOverrides overrides;
  std::string output, size = "1280x720";
  std::string quality = "full", camera = "auto", pbc = "center", egl = "auto", palette = "default";
  std::string select;               ///< index file of the selection (issue 22); empty: none
  std::vector<std::string> filter;  ///< statuses drawn unfaded; empty: no filter
  long long frame = 0;
  float level = 1.0f;
  int jpeg_quality = 90;
  CommonOptions common;
};

struct Size {
  int w = 0, h = 0;
};

Size parse_size(const std::string& s) {
  Size out;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &out.w, &x, &out.h, &extra) != 3 || (x != 'x' && x != 'X') ||
      out.w < 16 || out.h < 16 || out.w > 8192 || out.h > 8192)
    throw std::invalid_argument("--size must be WxH with 16 <= W, H <= 8192, got '" + s + "'");
  return out;
}

/// The nucleotides of an index file in the analysis tools' `-i` format (blank-separated 0-based
/// indices) as runs. Throws naming the file and its first entry that is no index below `nucleotides`.
std::vector<protocol::NucleotideRange> read_index_file(const std::string& path, std::size_t nucleotides) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("--select " + path + ": cannot be read");
  std::vector<std::int64_t> indices;
  for (std::string token; in >> token;) {
    const bool digits = token.find_first_not_of("0123456789") == std::string::npos && token.size() < 12;
    if (!digits || std::stoll(token) >= static_cast<long long>(nucleotides))
      throw std::runtime_error("--select " + path + ": '" + token.substr(0, 32) +
                               "' is not a nucleotide index (0 to " + std::to_string(nucleotides - 1) + ")");
    indices.push_back(std::stoll(token));
  }
  return playback::runs_of(std::move(indices));
}

/// The pipeline's scene for the arguments: a fresh builder, so the camera is the deterministic initial
/// one that REST images also start from.
rd::Scene build_scene(const RenderArgs& args, Size size) {
  DatasetInputs inputs = resolve_dataset_inputs(args.inputs);
  apply_overrides(args.overrides, inputs.files);
  std::vector<std::string> warnings;
  const auto source = scene::Source::load(inputs.files, store_options(args.common), warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  std::cerr << "design: " << source->design().source << "\n";
  scene::View view;
  view.frame = static_cast<std::int64_t>(checked_frame(args.frame, *source));
  view.level = args.level;
  view.width = size.w;
  view.height = size.h;
  view.auto_camera = args.camera == "auto";
  view.quality = args.quality == "interactive" ? rd::Quality::interactive : rd::Quality::full;
  view.palette = *rd::parse_palette(args.palette);  // CLI checks the choices
  view.pbc = *an::parse_pbc_mode(args.pbc);
  if (!args.select.empty()) view.selection = read_index_file(args.select, source->topology().size());
  view.filter = args.filter;  // CLI checks the names
  rd::Scene scene;
  scene::SceneBuilder(source).build(view, scene);
  return scene;
}

int run_render(const RenderArgs& args) {
  try {
    const Size size = parse_size(args.size);
    rd::Scene scene = build_scene(args, size);
    rd::RendererOptions ro;
    ro.platform = args.egl == "device"        ? rd::EglPlatform::device
                  : args.egl == "surfaceless" ? rd::EglPlatform::surfaceless
                                              : rd::EglPlatform::automatic;
    auto renderer = rd::Renderer::create(ro);
    rd::Image image;
    renderer->render(scene, image);
    rd::write_image(args.output, image, args.jpeg_quality);
    const auto& t = renderer->last_timings();
    std::cerr << renderer->description() << "; build " << t.build_ms << " ms, draw " << t.gpu_ms
              << " ms, read-back " << t.readback_ms << " ms\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "synopset render: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render",
                                 "Render one frame at a level (1-7, fractions are transitions) to PNG/JPEG");
  add_dataset_inputs(*cmd, args->inputs);
  cmd->add_option("--frame", args->frame, "Frame index (0-based)")->required();
  cmd->add_option("--level", args->level, "Level in [1, 7]")->required()->check(CLI::Range(1.0f, 7.0f));
  add_file_overrides(*cmd, args->overrides);
  cmd->add_option("--size", args->size, "Image size WxH (default 1280x720)");
  cmd->add_option("--quality", args->quality, "interactive or full")
      ->check(CLI::IsMember({"interactive", "full"}));
  cmd->add_option("--camera", args->camera, "auto or fixed")->check(CLI::IsMember({"auto", "fixed"}));
  cmd->add_option("--pbc", args->pbc, "center, box or none (simulated positions: levels above 4)")
      ->check(CLI::IsMember({"center", "centre", "box", "none"}));
  cmd->add_option("--palette", args->palette, "Status colours: default or cvd (colour-blind safe)")
      ->check(CLI::IsMember({"default", "cvd"}));
  cmd->add_option(
      "--select", args->select,
      "Index file of nucleotides to emphasise (oxDNA analysis tools' -i format); the rest is faded");
  cmd->add_option("--filter", args->filter, "Statuses drawn unfaded, comma-separated (the rest is faded)")
      ->delimiter(',')
      ->check(CLI::IsMember({"correct", "incorrect", "unbonded", "single", "single_bonded"}));
  cmd->add_option("--jpeg-quality", args->jpeg_quality, "JPEG quality 1-100")->check(CLI::Range(1, 100));
  cmd->add_option("--egl", args->egl, "EGL platform: auto, device or surfaceless")
      ->check(CLI::IsMember({"auto", "device", "surfaceless"}));
  cmd->add_option("-o,--output", args->output, "Output image (.png, .jpg)")->required();
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace synopset::app
