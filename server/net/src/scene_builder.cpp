#include "scene_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "synopset/net/palette_message.hpp"

namespace synopset::net {
namespace {

// renderer::Status mirrors analysis::Status value for value (the renderer may not see analysis types).
static_assert(int(analysis::Status::correct) == int(renderer::Status::correct) &&
              int(analysis::Status::incorrect) == int(renderer::Status::incorrect) &&
              int(analysis::Status::unbonded) == int(renderer::Status::unbonded) &&
              int(analysis::Status::single) == int(renderer::Status::single) &&
              int(analysis::Status::single_bonded) == int(renderer::Status::single_bonded));

/// Smoothing radius by level: full up to Precise Snakes, shrinking to 0 over the 5 -> 6 transition.
int smoothing_radius(double level) {
  if (level <= 5.0) return analysis::kDefaultSmoothingRadius;
  if (level >= 6.0) return 0;
  return static_cast<int>(std::lround(analysis::kDefaultSmoothingRadius * (6.0 - level)));
}

void to_float(const std::vector<glm::dvec3>& in, std::vector<glm::vec3>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) out[i] = glm::vec3(in[i]);
}

void backbone_sites(analysis::Model model, const trajectory::Frame& f, std::vector<glm::vec3>& out) {
  out.resize(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    out[i] = glm::vec3(analysis::backbone_site(model, f.r[i], f.a1[i], f.a3[i]));
}

}  // namespace

SceneBuilder::SceneBuilder(std::shared_ptr<Dataset> dataset)
    : dataset_(std::move(dataset)), finder_(dataset_->topology(), dataset_->settings()) {}

SceneBuilder::~SceneBuilder() = default;

void SceneBuilder::compute_status(std::size_t frame, renderer::Scene& scene) {
  dataset_->store()->read_frame(frame, raw_);
  finder_.find_into(raw_, pairs_);
  analysis::compute_status_into(dataset_->topology(), dataset_->design(), pairs_, status_, partner_scratch_);
  scene.status.resize(status_.size());
  for (std::size_t i = 0; i < status_.size(); ++i)
    scene.status[i] = static_cast<renderer::Status>(status_[i]);
}

void SceneBuilder::build(const playback::ViewState& view, renderer::Quality quality, renderer::Scene& scene) {
  const auto tmpl = dataset_->scene_template();
  const auto& top = dataset_->topology();
  if (store_ != dataset_->store()) {  // first use, or the file was re-indexed
    store_ = dataset_->store();
    smooth_ = std::make_unique<analysis::SmoothedTrajectory>(top, *store_);
  }
  scene.strands = tmpl->strands;
  scene.base = tmpl->base;
  scene.layout2d = tmpl->layout2d;
  scene.layout3d = tmpl->layout3d;
  scene.structure_radius = tmpl->structure_radius;
  const std::size_t frame = static_cast<std::size_t>(view.frame);
  compute_status(frame, scene);
  const double t = static_cast<double>(view.frame) + view.sub_frame;
  if (view.level < 4.0) {
    // Schematic levels only need positions for the camera; skip the smoothing window.
    frame_ = raw_;
    analysis::make_strands_whole(top, frame_);
    scene.smoothed_backbone.clear();
  } else {
    smooth_->set_radius(0);
    smooth_->at_time_into(t, frame_);
  }
  analysis::wrap_for_display(frame_.r, frame_.box, analysis::PbcMode::center);
  if (view.level >= 4.0) {
    // Smoothed sites follow the displayed raw positions' images (wrapped on their own they can land a
    // box length away from where the camera aims).
    smooth_->set_radius(smoothing_radius(view.level));
    smooth_->at_time_into(t, smoothed_);
    analysis::wrap_like(smoothed_.r, frame_.r, frame_.box);
    backbone_sites(dataset_->settings().model, smoothed_, scene.smoothed_backbone);
  }
  to_float(frame_.r, scene.positions);
  to_float(frame_.a1, scene.a1);
  to_float(frame_.a3, scene.a3);
  backbone_sites(dataset_->settings().model, frame_, scene.backbone);
  scene.strand_order.clear();
  for (int id : view.strand_order)
    for (std::size_t s = 0; s < scene.strands.size(); ++s)
      if (scene.strands[s].id == id) scene.strand_order.push_back(static_cast<int>(s));
  if (scene.strand_order.size() != scene.strands.size()) scene.strand_order.clear();
  scene.level = static_cast<float>(view.level);
  scene.quality = quality;
  scene.palette = session_palette(view, *dataset_);
  scene.width = view.width;
  scene.height = view.height;
  apply_camera(view, scene);
}

void SceneBuilder::apply_camera(const playback::ViewState& view, renderer::Scene& scene) {
  // SPEC §4 auto camera: below level 5 the schematic's fixed framing (camera_for_level: what the
  // renderer's 3 -> 4 and 4 -> 5 transitions start from); from level 5 on the AutoCamera aims at the
  // smoothed mean of the nucleotides, its radius growing at once and shrinking slowly. Orientation,
  // zoom and pan come from the session's camera control.
  const auto now = std::chrono::steady_clock::now();
  const float dt = have_camera_ ? std::chrono::duration<float>(now - last_update_).count() : 0.0f;
  last_update_ = now;
  const float aspect = static_cast<float>(view.width) / static_cast<float>(std::max(1, view.height));
  renderer::Camera cam;
  cam.yaw = static_cast<float>(view.camera.yaw);
  cam.pitch = static_cast<float>(view.camera.pitch);
  cam.target = base_.target;
  cam.distance = base_.distance;
  const bool automatic = view.auto_camera || !have_camera_;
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

}  // namespace synopset::net
