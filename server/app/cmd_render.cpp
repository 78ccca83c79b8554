// `synopset render`: one image of one frame at a level, no server (SPEC §5).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "commands.hpp"
#include "synopset/analysis/design.hpp"
#include "synopset/analysis/display.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/analysis/smoothed_trajectory.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "synopset/net/dataset.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/renderer.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::app {
namespace {

namespace an = synopset::analysis;
namespace rd = synopset::renderer;
namespace tr = synopset::trajectory;

struct RenderArgs {
  std::string topology, trajectory, design, layout2d, layout3d, output, size = "1280x720";
  std::string quality = "full", camera = "auto", pbc = "center", model, egl = "auto", palette = "default";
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

// renderer::Status mirrors analysis::Status value for value (the renderer may not see analysis types).
static_assert(int(an::Status::correct) == int(rd::Status::correct) &&
              int(an::Status::incorrect) == int(rd::Status::incorrect) &&
              int(an::Status::unbonded) == int(rd::Status::unbonded) &&
              int(an::Status::single) == int(rd::Status::single) &&
              int(an::Status::single_bonded) == int(rd::Status::single_bonded));
rd::Status to_renderer(an::Status s) {
  return rd::Status(static_cast<std::uint8_t>(s));
}

bool is_configuration(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto p = line.find_first_not_of(" \t\r");
    if (p == std::string::npos) continue;
    return line.compare(p, 1, "t") == 0 && line.find('=') != std::string::npos;
  }
  return false;
}

/// Positions of the design configuration (automatic layouts and the structure radius): the --design
/// configuration itself, the inferred design frame, or the rendered frame.
std::vector<glm::vec3> design_positions(const RenderArgs& args, const tr::Topology& top,
                                        const an::Design& design, const tr::TrajectoryStore& store,
                                        const tr::Frame& current) {
  tr::Frame f;
  if (!args.design.empty() && is_configuration(args.design)) {
    tr::StoreOptions o;
    o.use_cache = false;
    tr::TrajectoryStore::open(args.design, top.size(), o)->read_frame(0, f);
  } else if (design.source.rfind("inferred:frame ", 0) == 0) {
    store.read_frame(std::stoul(design.source.substr(15)), f);
  } else {
    f = current;
  }
  an::make_strands_whole(top, f);
  an::wrap_for_display(f.r, f.box, an::PbcMode::center);
  glm::dvec3 mean(0.0);
  for (const auto& r : f.r) mean += r;
  mean /= double(std::max<std::size_t>(f.size(), 1));
  std::vector<glm::vec3> out;
  for (const auto& r : f.r) out.push_back(glm::vec3(r - mean));
  return out;
}

/// Display coordinates of levels 5-7 (SPEC §3): unwrapped, smoothed for Snakes, wrapped by --pbc,
/// re-centred by one offset so they fit in float.
void fill_positions(const RenderArgs& args, const tr::Topology& top, an::Model model,
                    tr::TrajectoryStore& store, std::size_t frame, an::PbcMode pbc, rd::Scene& scene) {
  an::SmoothedTrajectory smooth(top, store);
  tr::Frame raw = smooth.unwrapped(frame);
  tr::Frame sm = smooth.smoothed(frame);
  (void)args;
  an::wrap_for_display(raw.r, raw.box, pbc);
  if (pbc != an::PbcMode::none) an::wrap_like(sm.r, raw.r, raw.box);
  glm::dvec3 mean(0.0);
  for (const auto& r : raw.r) mean += r;
  mean /= double(std::max<std::size_t>(raw.size(), 1));
  for (std::size_t i = 0; i < raw.size(); ++i) {
    scene.positions.push_back(glm::vec3(raw.r[i] - mean));
    scene.a1.push_back(glm::vec3(raw.a1[i]));
    scene.a3.push_back(glm::vec3(raw.a3[i]));
    scene.backbone.push_back(glm::vec3(an::backbone_site(model, raw.r[i], raw.a1[i], raw.a3[i]) - mean));
    scene.smoothed_backbone.push_back(
        glm::vec3(an::backbone_site(model, sm.r[i], sm.a1[i], sm.a3[i]) - mean));
  }
}

rd::Layout load_layout(const std::string& path, const std::vector<rd::StrandShape>& shapes) {
  return rd::resolve_layout(rd::read_layout(path), shapes);
}

void set_camera(const RenderArgs& args, rd::Scene& scene) {
  scene.camera = rd::front_camera(scene.structure_radius, scene.width, scene.height);
  scene.camera.auto_camera = args.camera == "auto";
  if (!scene.camera.auto_camera || scene.level < 4.0f) return;
  const float aspect = float(scene.width) / float(scene.height);
  if (scene.level < 5.0f) {
    scene.camera = rd::camera_for_level(scene, scene.level, scene.camera);  // the schematic's framing
  } else {
    // Precise Snakes draw the smoothed sites, which lag the raw positions of a fast-drifting structure.
    const bool snakes = scene.level < 6.0f && !scene.smoothed_backbone.empty();
    scene.camera = rd::fit_camera(scene.camera, snakes ? scene.smoothed_backbone : scene.positions, aspect);
  }
  scene.camera.auto_camera = true;
}

rd::Scene build_scene(const RenderArgs& args, Size size) {
  const tr::Topology top = tr::read_topology(args.topology);
  auto store = tr::TrajectoryStore::open(args.trajectory, top.size(), store_options(args.common));
  if (args.frame < 0 || std::size_t(args.frame) >= store->frame_count())
    throw std::invalid_argument("--frame " + std::to_string(args.frame) +
                                " is out of range: " + args.trajectory + " has " +
                                std::to_string(store->frame_count()) + " frames (0-based)");
  an::PairingSettings settings;
  settings.model = an::select_model(args.model, std::filesystem::path(args.trajectory).parent_path());
  const an::Design design = args.design.empty() ? an::infer_design(*store, top, settings)
                                                : an::load_design(args.design, top, settings);
  std::cerr << "design: " << design.source << "\n";
  tr::Frame frame;
  store->read_frame(std::size_t(args.frame), frame);
  const auto bonds = an::analyse_frame(top, design, frame, args.frame, settings);

  rd::Scene scene;
  scene.width = size.w;
  scene.height = size.h;
  scene.level = args.level;
  scene.quality = args.quality == "interactive" ? rd::Quality::interactive : rd::Quality::full;
  scene.palette = *rd::parse_palette(args.palette);  // CLI checks the choice
  std::vector<rd::StrandShape> shapes;
  std::vector<std::vector<std::int32_t>> strand_nts;
  std::vector<std::string> warnings;
  const auto colours = net::strand_colours(top, args.topology, warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  for (std::size_t s = 0; s < top.strands.size(); ++s) {
    rd::SceneStrand st;
    st.id = top.strands[s].id;
    st.nucleotides = top.strands[s].five_to_three;
    st.circular = top.strands[s].circular;
    st.colour = colours[s];
    strand_nts.push_back(st.nucleotides);
    shapes.push_back({st.id, int(st.nucleotides.size()), !top.new_format});
    scene.strands.push_back(std::move(st));
  }
  for (std::size_t i = 0; i < top.size(); ++i) {
    scene.status.push_back(to_renderer(bonds.status[i]));
    const int b = top.base_type[i];
    scene.base.push_back(b >= 0 && b < 4 ? rd::Base(b) : rd::Base::other);
  }
  const auto design_pos = design_positions(args, top, design, *store, frame);
  scene.structure_radius = std::max(rd::bounding_radius(design_pos), 1.0f);
  scene.layout3d = args.layout3d.empty()
                       ? rd::auto_layout3d(strand_nts, design_pos)
                       : rd::layout3d_to_world(load_layout(args.layout3d, shapes), scene.structure_radius);
  scene.layout2d =
      args.layout2d.empty() ? rd::auto_layout2d(scene.layout3d) : load_layout(args.layout2d, shapes);
  if (args.level > 4.0f) {
    auto pbc = an::parse_pbc_mode(args.pbc);
    if (!pbc) throw std::invalid_argument("--pbc must be center, box or none, got '" + args.pbc + "'");
    fill_positions(args, top, settings.model, *store, std::size_t(args.frame), *pbc, scene);
  } else {
    scene.positions = design_pos;
  }
  set_camera(args, scene);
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
  cmd->add_option("topology", args->topology, "oxDNA topology")->required();
  cmd->add_option("trajectory", args->trajectory, "oxDNA trajectory")->required();
  cmd->add_option("--frame", args->frame, "Frame index (0-based)")->required();
  cmd->add_option("--level", args->level, "Level in [1, 7]")->required()->check(CLI::Range(1.0f, 7.0f));
  cmd->add_option("--design", args->design, "Design: pairs file, .dance file or design configuration");
  cmd->add_option("--layout2d", args->layout2d, "Schematic-2D layout (.finalShape); default: automatic");
  cmd->add_option("--layout3d", args->layout3d, "Schematic-3D layout (.finalShape3D); default: automatic");
  cmd->add_option("--size", args->size, "Image size WxH (default 1280x720)");
  cmd->add_option("--quality", args->quality, "interactive or full")
      ->check(CLI::IsMember({"interactive", "full"}));
  cmd->add_option("--camera", args->camera, "auto or fixed")->check(CLI::IsMember({"auto", "fixed"}));
  cmd->add_option("--pbc", args->pbc, "center, box or none (levels 5-7)")
      ->check(CLI::IsMember({"center", "centre", "box", "none"}));
  cmd->add_option("--model", args->model,
                  "oxdna2 or oxdna1 (default: from the dataset's input file, else oxdna2)");
  cmd->add_option("--palette", args->palette, "Status colours: default or cvd (colour-blind safe)")
      ->check(CLI::IsMember({"default", "cvd"}));
  cmd->add_option("--jpeg-quality", args->jpeg_quality, "JPEG quality 1-100")->check(CLI::Range(1, 100));
  cmd->add_option("--egl", args->egl, "EGL platform: auto, device or surfaceless")
      ->check(CLI::IsMember({"auto", "device", "surfaceless"}));
  cmd->add_option("-o,--output", args->output, "Output image (.png, .jpg)")->required();
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace synopset::app
