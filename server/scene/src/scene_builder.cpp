#include "synopset/scene/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include <glm/geometric.hpp>

#include "frame_window.hpp"
#include "synopset/analysis/display.hpp"
#include "synopset/parallel/thread_budget.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/renderer/view.hpp"
#include "synopset/scene/levels.hpp"

namespace synopset::scene {
namespace {

// renderer::Status mirrors analysis::Status value for value (the renderer may not see analysis types).
static_assert(int(analysis::Status::correct) == int(renderer::Status::correct) &&
              int(analysis::Status::incorrect) == int(renderer::Status::incorrect) &&
              int(analysis::Status::unbonded) == int(renderer::Status::unbonded) &&
              int(analysis::Status::single) == int(renderer::Status::single) &&
              int(analysis::Status::single_bonded) == int(renderer::Status::single_bonded));

glm::dvec3 mean_of(const std::vector<glm::dvec3>& r) {
  glm::dvec3 sum(0.0);
  for (const auto& p : r) sum += p;
  return r.empty() ? sum : sum / static_cast<double>(r.size());
}

/// Backbone sites of `f` about `origin`, in float (the offset is taken in double: raw coordinates
/// can be far from the origin).
void backbone_sites(analysis::Model model, const trajectory::Frame& f, glm::dvec3 origin,
                    std::vector<glm::vec3>& out) {
  out.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    out[i] = glm::vec3(analysis::backbone_site(model, f.r[i], f.a1[i], f.a3[i]) - origin);
}

// The protocol names the statuses in the renderer's order (View::filter -> Scene::status_filter).
static_assert(std::string_view(protocol::kStatusNames[int(renderer::Status::correct)]) == "correct" &&
              std::string_view(protocol::kStatusNames[int(renderer::Status::incorrect)]) == "incorrect" &&
              std::string_view(protocol::kStatusNames[int(renderer::Status::unbonded)]) == "unbonded" &&
              std::string_view(protocol::kStatusNames[int(renderer::Status::single)]) == "single" &&
              std::string_view(protocol::kStatusNames[int(renderer::Status::single_bonded)]) ==
                  "single_bonded");

/// The selection's per-nucleotide flags (empty: nothing selected) and the status filter's bits.
void apply_emphasis(const View& view, renderer::Scene& scene) {
  scene.selected.clear();
  const auto n = static_cast<std::int64_t>(scene.status.size());
  if (!view.selection.empty()) scene.selected.assign(scene.status.size(), 0);
  for (const auto& run : view.selection)
    for (std::int64_t i = std::max<std::int64_t>(run.from, 0); i < std::min(run.to, n); ++i)
      scene.selected[static_cast<std::size_t>(i)] = 1;
  scene.status_filter = 0;
  for (const std::string& name : view.filter)
    for (std::size_t k = 0; k < protocol::kStatusNames.size(); ++k)
      if (name == protocol::kStatusNames[k]) scene.status_filter |= renderer::status_bit(renderer::Status(k));
}

}  // namespace

SceneBuilder::SceneBuilder(std::shared_ptr<const Source> source)
    : source_(std::move(source)),
      window_(std::make_unique<FrameWindow>(
          source_->topology(), analysis::provider_for(*source_->store(), parallel::default_budget()))),
      generation_(source_->store()->generation()),
      finder_(source_->topology(), source_->settings()) {}

SceneBuilder::~SceneBuilder() = default;

void SceneBuilder::compute_status(std::size_t frame, renderer::Scene& scene) {
  source_->store()->read_frame(frame, status_frame_);
  finder_.find_into(status_frame_, pairs_);
  analysis::compute_status_into(source_->topology(), source_->design(), pairs_, status_, partner_scratch_);
  scene.status.resize(status_.size());
  for (std::size_t i = 0; i < status_.size(); ++i)
    scene.status[i] = static_cast<renderer::Status>(status_[i]);
}

void SceneBuilder::fill_simulated(const View& view, renderer::Scene& scene) {
  // One frame feeds every simulated layer: smoothed over the level's window on (4, 6), so during
  // Snakes -> All-NT the nucleotides grow out of the snakes at the same positions while the window
  // shrinks to zero (paper, "Precise Snakes > All-NT"); raw from level 6 on.
  const double t = static_cast<double>(view.frame) + view.sub_frame;
  window_->at(t, smoothing_radius(view.level), frame_);
  analysis::wrap_for_display(frame_.r, frame_.box, view.pbc);
  // Centred on this frame's mean in double before going to float (SPEC §3: raw coordinates reach 10^3).
  const glm::dvec3 mean = mean_of(frame_.r);
  const std::size_t n = frame_.size();
  scene.positions.resize(n);
  scene.a1.resize(n);
  scene.a3.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    scene.positions[i] = glm::vec3(frame_.r[i] - mean);
    scene.a1[i] = glm::vec3(frame_.a1[i]);
    scene.a3[i] = glm::vec3(frame_.a3[i]);
  }
  backbone_sites(source_->settings().model, frame_, mean, scene.backbone);
  renderer::orient_scene(source_->scene_template().world.rotation, glm::vec3(0.0f), scene);
}

void SceneBuilder::build(const View& view, renderer::Scene& scene) {
  const auto& tmpl = source_->scene_template();
  if (const auto g = source_->store()->generation(); g != generation_) {  // re-indexed: other frames
    window_->reset();
    generation_ = g;
  }
  scene.strands = tmpl.strands;
  scene.base = tmpl.base;
  scene.layout2d = tmpl.layout2d;
  scene.layout3d = tmpl.layout3d;
  scene.structure_radius = tmpl.structure_radius;
  if (draws_simulation(view.level)) {
    // The pairing of this frame and the smoothed positions are independent (other members, other
    // fields of the scene): on two workers they overlap (about 40 ms of each at 10^5 nt).
    parallel::parallel_for(*parallel::default_budget(), 2, 1, [&](std::size_t k, std::size_t) {
      if (k == 0)
        compute_status(static_cast<std::size_t>(view.frame), scene);
      else
        fill_simulated(view, scene);
    });
  } else {
    compute_status(static_cast<std::size_t>(view.frame), scene);
    // The schematics draw layouts; the design structure stands for the positions (camera, radius).
    scene.positions = tmpl.design_positions;
    scene.a1.clear();
    scene.a3.clear();
    scene.backbone.clear();
  }
  scene.strand_order.clear();
  for (int id : view.strand_order)
    for (std::size_t s = 0; s < scene.strands.size(); ++s)
      if (scene.strands[s].id == id) scene.strand_order.push_back(static_cast<int>(s));
  if (scene.strand_order.size() != scene.strands.size()) scene.strand_order.clear();
  scene.level = static_cast<float>(view.level);
  scene.quality = view.quality;
  scene.palette = view.palette;
  scene.width = view.width;
  scene.height = view.height;
  apply_emphasis(view, scene);
  apply_camera(view, scene);
}

void SceneBuilder::apply_camera(const View& view, renderer::Scene& scene) {
  // SPEC §4 auto camera: below level 5 the schematic's fixed framing (camera_for_level: what the
  // renderer's 3 -> 4 and 4 -> 5 transitions start from); from level 5 on the AutoCamera aims at the
  // centre of the nucleotides' projected extent, the distance growing at once and shrinking slowly.
  // Orientation, zoom and pan come from the view's camera control, relative to the world frame R.
  const auto now = std::chrono::steady_clock::now();
  float dt = have_camera_ ? std::chrono::duration<float>(now - last_update_).count() : 0.0f;
  last_update_ = now;
  if (view.time_s >= 0.0) {
    dt = have_camera_ && last_time_s_ >= 0.0 ? static_cast<float>(std::max(0.0, view.time_s - last_time_s_))
                                             : 0.0f;
    last_time_s_ = view.time_s;
  }
  if (!have_camera_ && !view.auto_camera) {
    base_ = renderer::front_camera(scene.structure_radius, scene.width, scene.height);
    have_camera_ = true;
  }
  const float aspect = static_cast<float>(view.width) / static_cast<float>(std::max(1, view.height));
  renderer::Camera cam;
  cam.yaw = static_cast<float>(view.camera.yaw);
  cam.pitch = static_cast<float>(view.camera.pitch);
  cam.target = base_.target;
  cam.distance = base_.distance;
  const bool automatic = view.auto_camera;  // a fixed camera without history starts at the front camera
  if (view.level < 5.0) {
    if (automatic) {
      const renderer::Camera fixed = renderer::camera_for_level(scene, static_cast<float>(view.level), cam);
      cam.target = fixed.target;
      cam.distance = fixed.distance;
    }
    auto_camera_.reset();  // entering level 5 frames the nucleotides at once, as the transition ends
  } else {
    auto_camera_.set_enabled(automatic);
    auto_camera_.update(scene.positions, dt, aspect, cam);
  }
  have_camera_ = true;
  base_ = cam;
  const float distance = cam.distance / static_cast<float>(view.camera.zoom);
  const glm::vec3 fwd(std::cos(cam.pitch) * std::sin(cam.yaw), std::sin(cam.pitch),
                      std::cos(cam.pitch) * std::cos(cam.yaw));
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), fwd));
  const glm::vec3 up = glm::cross(fwd, right);
  cam.target +=
      (right * static_cast<float>(view.camera.pan_x) + up * static_cast<float>(view.camera.pan_y)) * distance;
  cam.distance = distance;
  cam.auto_camera = view.auto_camera;
  scene.camera = cam;
}

}  // namespace synopset::scene
