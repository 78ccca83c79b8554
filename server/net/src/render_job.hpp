#pragma once
// Private: the one render path for stream frames, screenshots and REST images (and later videos).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "synopset/net/dataset.hpp"
#include "synopset/net/metrics.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/playback/view_state.hpp"
#include "synopset/protocol/frame_header.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/scene/scene_builder.hpp"

namespace synopset::net {

enum class ImageEncoding { jpeg, png };

/// One image: what to draw, at which quality, encoded how, handed back how.
struct RenderJob {
  /// A stream's builder (it keeps a smoothing window and the auto camera between frames; render
  /// thread only). Null: a fresh builder for `dataset`, for this image alone (a one-shot image: the
  /// pipeline's deterministic initial camera).
  std::shared_ptr<scene::SceneBuilder> builder;
  std::shared_ptr<Dataset> dataset;  ///< the dataset drawn (ready); its default palette is used
  playback::ViewState view;          ///< frame, step, level, camera, size (view.jpeg_quality is unused)
  renderer::Quality quality = renderer::Quality::full;
  analysis::PbcMode pbc = analysis::PbcMode::center;  ///< display wrapping (levels above 4)
  ImageEncoding encoding = ImageEncoding::jpeg;
  int jpeg_quality = 90;  ///< 1..100
  /// Set: the bytes are a binary frame message (a header of this kind with sequence 0, then the image;
  /// the sender numbers it with protocol::write_sequence). Unset: the encoded image alone.
  std::optional<protocol::FrameKind> frame_kind;
  bool keep_scene = false;  ///< hand the scene drawn back in RenderResult::scene (stream frames: `pick`)
};

/// Why a job gave no image. Every image path answers with these (REST as status codes, WebSocket as
/// `error.code`; a stream reports any failure of its frames as `render_failed`).
enum class RenderError { none, busy, image_too_large, renderer_unavailable, render_failed };
/// "busy", "image_too_large", "renderer_unavailable", "render_failed" ("" for none).
const char* to_code(RenderError error);

/// What a job gave: the bytes, or an error with a message for the client.
struct RenderResult {
  std::shared_ptr<std::vector<std::uint8_t>> bytes;  ///< null on error; owned by the receiver
  int width = 0;
  int height = 0;
  RenderError error = RenderError::none;
  std::string message;
  /// The status counts of the scene drawn (view.frame), so a legend matches the picture; unset on error.
  std::optional<protocol::Counts> counts;
  /// The scene drawn, when the job asked to keep it (immutable from here on; any thread may read it).
  std::shared_ptr<const renderer::Scene> scene;
};

/// The scene pipeline's view for a job: the view state's frame, time, level, camera, size and strand
/// order, the job's quality and wrapping, the palette of session_palette.
scene::View scene_view(const RenderJob& job);

/// How many nucleotides of `status` have each status (single_bonded counts as incorrect, as drawn).
protocol::Counts status_counts(std::int64_t frame, const std::vector<renderer::Status>& status);

/// Receives a job's result: on the render thread, or at once on the submitting thread for `busy`.
/// Post to your own strand from here; must not block.
using RenderDone = std::function<void(RenderResult)>;

/// Draws one job on the render thread: checks the size (protocol::image_size_allowed), builds the
/// scene, renders, encodes, frames, and counts frames_rendered_total, render/encode time and
/// render_errors_total. Never throws.
RenderResult run_render_job(const RenderJob& job, RenderContext& ctx, Metrics& metrics);

/// Queues a stream frame (never refused; a stream keeps at most one in flight).
void submit_frame(RenderService& service, Metrics& metrics, RenderJob job, RenderDone done);
/// Queues a one-off image (screenshot, REST image) for `owner`. When the queue refuses it (see
/// RenderService::try_post_image), counts images_refused_total and calls `done` at once with `busy`.
void submit_image(RenderService& service, Metrics& metrics, const std::string& owner, RenderJob job,
                  RenderDone done);

}  // namespace synopset::net
