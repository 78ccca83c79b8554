#pragma once
// A tour rendered into a video file through the one scene pipeline (issue 23).
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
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

/// How far a video is: frames done of all, and the rate and the time left by the frames so far.
struct VideoProgress {
  std::size_t done = 0;
  std::size_t total = 0;
  double per_second = 0.0;  ///< frames per second of wall time since the first frame began (0: none yet)
  double eta_s = 0.0;       ///< seconds left at that rate (0 when done or not yet known)
};

/// Renders a tour frame by frame into an MP4 (H.264) or WebM (VP9) file: each frame is a
/// scene::SceneBuilder scene of the tour's Schedule (one builder for the whole video, its automatic
/// camera driven by video time), rendered, captioned and encoded. One frame per step(), so a caller can
/// report progress, interleave other work or stop between frames: `while (video.step(r)) report();`
/// is the whole loop (`synopset video` and server video jobs run it). Not thread-safe; step() runs on
/// the renderer's thread. Destroyed before complete(), it removes the unfinished file.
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
  /// Renders, captions and encodes the next frame and, after the last, completes the file. Returns
  /// true while frames remain; false (doing nothing) once complete(). Throws renderer::RendererError,
  /// trajectory::ParseError or VideoError (the video cannot go on: destroy it).
  bool step(renderer::Renderer& renderer);
  /// Every frame is encoded and the file is complete.
  bool complete() const { return finished_; }
  /// Frames done and to do, with the rate and time left measured from the first step().
  VideoProgress progress() const;

  const Tour& tour() const { return tour_; }
  const VideoTimings& timings() const { return timings_; }

 private:
  struct Parts;
  void render_next(renderer::Renderer& renderer);
  void finish();
  Tour tour_;
  std::filesystem::path output_;
  VideoOptions options_;
  std::unique_ptr<Parts> parts_;
  std::size_t done_ = 0;
  bool finished_ = false;
  std::optional<std::chrono::steady_clock::time_point> started_;  ///< when the first step began
  VideoTimings timings_;
};

}  // namespace synopset::video
