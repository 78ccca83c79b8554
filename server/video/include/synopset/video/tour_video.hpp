#pragma once
// A tour rendered into a video file through the one scene pipeline (issue 23).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

#include "synopset/analysis/display.hpp"
#include "synopset/renderer/renderer.hpp"
#include "synopset/scene/source.hpp"
#include "synopset/video/schedule.hpp"
#include "synopset/video/tour.hpp"

namespace synopset::video {

/// How the frames are drawn besides what the tour says.
struct VideoOptions {
  renderer::Quality quality = renderer::Quality::full;
  analysis::PbcMode pbc = analysis::PbcMode::center;
  renderer::Palette palette = renderer::Palette::standard;
  std::vector<int> strand_order;  ///< 1-based strand ids; empty: topology order
};

/// Where the time went, summed over the frames done (milliseconds).
struct VideoTimings {
  double scene_ms = 0.0;    ///< scene building (frame reading, pairing, smoothing, camera)
  double render_ms = 0.0;   ///< the renderer: draw and read-back
  double caption_ms = 0.0;  ///< captions drawn into the image
  double encode_ms = 0.0;   ///< RGBA -> YUV, encoding and writing
};

/// Renders a tour frame by frame into an MP4 (H.264) or WebM (VP9) file: each frame is a
/// scene::SceneBuilder scene of the tour's Schedule (one builder for the whole video, its automatic
/// camera driven by video time), rendered, captioned and encoded. One frame per call, so a caller can
/// report progress, interleave other work or stop between frames. Not thread-safe; render_next runs
/// on the renderer's thread. Destroyed before finish(), it removes the unfinished file.
class TourVideo {
 public:
  /// Checks the tour against the source's trajectory (TourError naming the segment), finds the caption
  /// font when a segment has a caption, and opens `output` (.mp4 or .webm). Throws TourError,
  /// VideoError or std::runtime_error.
  TourVideo(std::shared_ptr<const scene::Source> source, Tour tour, std::filesystem::path output,
            VideoOptions options = {});
  ~TourVideo();
  TourVideo(const TourVideo&) = delete;
  TourVideo& operator=(const TourVideo&) = delete;

  /// Video frames in all, and done so far.
  std::size_t frame_count() const;
  std::size_t frames_done() const { return done_; }
  /// Renders, captions and encodes the next frame (frames_done() < frame_count()). Throws
  /// renderer::RendererError, trajectory::ParseError or VideoError.
  void render_next(renderer::Renderer& renderer);
  /// Completes the file once every frame is done. Throws VideoError.
  void finish();

  const Tour& tour() const { return tour_; }
  const VideoTimings& timings() const { return timings_; }

 private:
  struct Parts;
  Tour tour_;
  std::filesystem::path output_;
  VideoOptions options_;
  std::unique_ptr<Parts> parts_;
  std::size_t done_ = 0;
  bool finished_ = false;
  VideoTimings timings_;
};

}  // namespace synopset::video
