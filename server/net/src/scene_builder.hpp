#pragma once
// Private: turns a dataset frame and a session's view state into the renderer's plain Scene.
#include <chrono>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/smoothed_trajectory.hpp"
#include "synopset/net/dataset.hpp"
#include "synopset/playback/view_state.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::net {

/// One per stream, used only on the render thread (it keeps a smoothing window and the auto camera's
/// state between frames). Not thread-safe.
class SceneBuilder {
 public:
  explicit SceneBuilder(std::shared_ptr<Dataset> dataset);
  ~SceneBuilder();
  /// Fills `scene` for `view` (frame, sub-frame, level, camera, size, strand order). Throws ParseError.
  void build(const playback::ViewState& view, renderer::Quality quality, renderer::Scene& scene);

 private:
  void compute_status(std::size_t frame, renderer::Scene& scene);
  void apply_camera(const playback::ViewState& view, renderer::Scene& scene);
  std::shared_ptr<Dataset> dataset_;
  std::shared_ptr<trajectory::TrajectoryStore> store_;
  std::unique_ptr<analysis::SmoothedTrajectory> smooth_;
  analysis::PairFinder finder_;
  trajectory::Frame raw_, next_, frame_, smoothed_;
  std::vector<analysis::Pair> pairs_;
  std::vector<analysis::Status> status_;
  std::vector<std::int32_t> partner_scratch_;
  renderer::AutoCamera auto_camera_;
  renderer::Camera base_;  ///< the auto camera's last framing (kept while auto camera is off)
  bool have_camera_ = false;
  std::chrono::steady_clock::time_point last_update_;
};

}  // namespace synopset::net
