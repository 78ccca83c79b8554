#include "synopset/scene/source.hpp"

#include <stdexcept>
#include <utility>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/unwrap.hpp"

namespace synopset::scene {
namespace fs = std::filesystem;
namespace {

/// A layout file resolved against the strands, or empty (and a warning) when it cannot be used.
renderer::Layout try_layout(const fs::path& path, const std::vector<renderer::StrandShape>& shapes,
                            const char* kind, std::vector<std::string>& warnings) {
  if (path.empty()) return {};
  try {
    return renderer::resolve_layout(renderer::read_layout(path), shapes);
  } catch (const std::exception& e) {
    warnings.push_back(std::string(e.what()) + " (generating a " + kind + " layout instead)");
    return {};
  }
}

}  // namespace

std::vector<glm::vec3> design_structure(const SourceFiles& files, const trajectory::Topology& topology,
                                        const analysis::Design& design,
                                        const trajectory::TrajectoryStore& store,
                                        const analysis::PairingSettings& settings,
                                        const trajectory::StoreOptions& store_options) {
  trajectory::Frame frame;
  if (design.source == "configuration") {
    trajectory::StoreOptions one;
    one.cache_dir = store_options.cache_dir;
    one.use_cache = false;
    one.budget = store_options.budget;
    trajectory::TrajectoryStore::open(files.design, topology.size(), one)->read_frame(0, frame);
  } else {
    store.read_frame(analysis::structure_frame(design, store, topology, settings), frame);
  }
  analysis::make_strands_whole(topology, frame);
  analysis::wrap_for_display(frame.r, frame.box, analysis::PbcMode::center);
  return std::vector<glm::vec3>(frame.r.begin(), frame.r.end());
}

SceneTemplate make_scene_template(const SourceFiles& files, const trajectory::Topology& top,
                                  const analysis::Design& design, std::vector<glm::vec3> design_positions,
                                  std::vector<std::string>& warnings) {
  SceneTemplate t;
  std::vector<renderer::StrandShape> shapes;
  std::vector<std::vector<std::int32_t>> strand_nts;
  const auto colours = strand_colours(top, files.topology.string(), warnings);
  for (std::size_t s = 0; s < top.strand_count(); ++s) {
    const auto& st = top.strands[s];
    renderer::SceneStrand ss;
    ss.id = st.id;
    ss.nucleotides = st.five_to_three;
    ss.circular = st.circular;
    ss.colour = colours[s];
    t.strands.push_back(std::move(ss));
    shapes.push_back({st.id, static_cast<int>(st.nucleotides.size()), !top.new_format});
    strand_nts.push_back(st.five_to_three);
  }
  t.base.resize(top.size());
  for (std::size_t i = 0; i < top.size(); ++i)
    t.base[i] = top.base_type[i] >= 0 && top.base_type[i] <= 3 ? static_cast<renderer::Base>(top.base_type[i])
                                                               : renderer::Base::other;
  // One world frame per dataset (issue 18): the design's principal axes; layouts are fitted to it.
  t.world = renderer::principal_world_frame(design_positions);
  renderer::rotate_points(t.world.rotation, t.world.centre, design_positions);
  t.structure_radius = std::max(renderer::bounding_radius(design_positions), 1.0f);
  const auto given3d = try_layout(files.layout3d, shapes, "3D", warnings);
  t.layout3d = given3d.empty()
                   ? renderer::auto_layout3d(strand_nts, design_positions, design.partner)
                   : renderer::align_layout3d(renderer::layout3d_to_world(given3d, t.structure_radius),
                                              strand_nts, design_positions);
  const auto given2d = try_layout(files.layout2d, shapes, "2D", warnings);
  t.layout2d = !given2d.empty() ? renderer::align_layout2d(given2d, strand_nts, design_positions)
               : !given3d.empty()
                   ? renderer::auto_layout2d(t.layout3d)
                   : renderer::generated_layout2d(strand_nts, design_positions, design.partner);
  t.design_positions = std::move(design_positions);
  return t;
}

std::shared_ptr<const Source> Source::load(const SourceFiles& files,
                                           const trajectory::StoreOptions& store_options,
                                           std::vector<std::string>& warnings) {
  std::shared_ptr<Source> s(new Source());
  s->files_ = files;
  s->topology_ = trajectory::read_topology(files.topology);
  s->store_ = trajectory::TrajectoryStore::open(files.trajectory, s->topology_.size(), store_options);
  if (s->store_->frame_count() == 0)
    throw std::runtime_error(files.trajectory.string() + ": no complete frame");
  if (auto w = s->store_->tail_warning(); !w.empty())
    warnings.push_back(files.trajectory.string() + ": " + w);
  s->settings_.model = analysis::select_model(files.model, files.model_dir);
  s->design_ = files.design.empty() ? analysis::infer_design(*s->store_, s->topology_, s->settings_)
                                    : analysis::load_design(files.design, s->topology_, s->settings_);
  auto positions = design_structure(files, s->topology_, s->design_, *s->store_, s->settings_, store_options);
  s->template_ = make_scene_template(files, s->topology_, s->design_, std::move(positions), warnings);
  return s;
}

std::shared_ptr<const Source> Source::with_design(const Source& base, analysis::Design design,
                                                  const trajectory::StoreOptions& store_options,
                                                  std::vector<std::string>& warnings) {
  std::shared_ptr<Source> s(new Source());
  s->files_ = base.files_;
  s->topology_ = base.topology_;
  s->store_ = base.store_;
  s->settings_ = base.settings_;
  s->design_ = std::move(design);
  auto positions =
      design_structure(s->files_, s->topology_, s->design_, *s->store_, s->settings_, store_options);
  s->template_ = make_scene_template(s->files_, s->topology_, s->design_, std::move(positions), warnings);
  return s;
}

}  // namespace synopset::scene
