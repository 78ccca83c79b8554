#pragma once
// The one scene pipeline (issue 18): a dataset's Source and a View in, a renderer::Scene out.
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/scene/source.hpp"
#include "synopset/scene/view.hpp"

namespace synopset::scene {

class FrameWindow;

/// Builds the scenes of one image sequence: a stream keeps one for its life (its smoothing window and
/// auto camera carry over between frames); a one-shot image (`synopset render`, REST) uses a fresh one,
/// whose first scene has the deterministic initial camera: the automatic framing with no history (or,
/// with the auto camera off, the front camera of the structure). Per scene: statuses from the frame's
/// pairs, simulated positions above level 4 (unwrapped, smoothed on (4, 6) over
/// smoothing_radius(level) for every layer drawn, wrapped by view.pbc, centred on their mean, rotated
/// into the world frame R), the design structure at levels 1-4, the
/// dataset's strands, colours and layouts. Not thread-safe (a stream uses it on the render thread).
class SceneBuilder {
 public:
  explicit SceneBuilder(std::shared_ptr<const Source> source);
  ~SceneBuilder();
  SceneBuilder(const SceneBuilder&) = delete;
  SceneBuilder& operator=(const SceneBuilder&) = delete;

  /// Fills `scene` for `view`. Throws trajectory::ParseError (a frame that cannot be read) and
  /// std::out_of_range (a frame beyond the trajectory).
  void build(const View& view, renderer::Scene& scene);

  const Source& source() const { return *source_; }

 private:
  void compute_status(std::size_t frame, renderer::Scene& scene);
  void fill_simulated(const View& view, renderer::Scene& scene);
  void apply_camera(const View& view, renderer::Scene& scene);
  std::shared_ptr<const Source> source_;
  std::unique_ptr<FrameWindow> window_;
  std::uint64_t generation_ = 0;
  analysis::PairFinder finder_;
  trajectory::Frame status_frame_, frame_;
  std::vector<analysis::Pair> pairs_;
  std::vector<analysis::Status> status_;
  std::vector<std::int32_t> partner_scratch_;
  renderer::AutoCamera auto_camera_;
  renderer::Camera base_;  ///< the last framing (held while the auto camera is off)
  bool have_camera_ = false;
  std::chrono::steady_clock::time_point last_update_;
  double last_time_s_ = -1.0;  ///< the previous scene's View::time_s (negative: none)
};

}  // namespace synopset::scene
