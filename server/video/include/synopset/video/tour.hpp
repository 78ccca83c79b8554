#pragma once
// A tour (issue 23): the script of a story video, as JSON. Pure: no GL, no FFmpeg.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace synopset::video {

/// Which of the video limits (limits.json `video`) a tour is over, if any.
enum class TourLimit { none, frame_size, duration };

/// A tour that cannot be used. what() starts with the JSON path of the offending value
/// (`segments[1].speed: must be > 0`), or with the file name and then the path for read_tour.
/// limit() says when the tour is well formed but over a limit (the server answers those apart).
class TourError : public std::runtime_error {
 public:
  explicit TourError(const std::string& what, TourLimit limit = TourLimit::none)
      : std::runtime_error(what), limit_(limit) {}
  TourLimit limit() const { return limit_; }

 private:
  TourLimit limit_;
};

/// A camera keyframe, relative to the automatic camera.
struct CameraKey {
  double t_s = 0.0;        ///< seconds from the start of its segment
  double yaw_deg = 0.0;    ///< orbit about the vertical axis
  double pitch_deg = 0.0;  ///< orbit up or down, |pitch| < 90
  double zoom = 1.0;       ///< > 1: closer
  bool operator==(const CameraKey&) const = default;
};

/// One part of a tour: simulation frames [from, to) played at `speed` frames per second of video, or,
/// when from == to, frame `from` held for `duration_s`. The level moves linearly from `level` to
/// `to_level` across the segment; the camera follows its keyframes (none: the automatic camera).
struct Segment {
  std::int64_t from = 0;
  std::int64_t to = 0;
  double speed = 0.0;             ///< simulation frames per second of video (> 0 when from != to)
  double duration_s = 0.0;        ///< video seconds of a held frame (from == to)
  double level = 1.0;             ///< in [1, 7]
  double to_level = 1.0;          ///< in [1, 7]; the JSON's default is `level`
  std::vector<CameraKey> camera;  ///< increasing t_s; empty: the automatic camera
  std::string caption;            ///< UTF-8, drawn into the segment's frames; empty: none
  bool operator==(const Segment&) const = default;

  /// Video seconds the segment lasts: (to - from) / speed, or duration_s for a held frame.
  double seconds() const;
};

/// A whole tour: frame size, frame rate, encoder quality and the segments in order.
struct Tour {
  int width = 1280;   ///< even, 16..kMaxVideoWidth (1920)
  int height = 720;   ///< even, 16..kMaxVideoHeight (1080)
  double fps = 30.0;  ///< video frames per second, (0, 120]
  int quality = 23;   ///< the encoder's constant rate factor, 0 (best) .. 51
  /// True: segments' camera keyframes are relative to the automatic camera. False: to the fixed front
  /// camera of the structure (`synopset render --camera fixed`).
  bool auto_camera = true;
  std::vector<Segment> segments;  ///< at least one; kMaxVideoDurationS (10 minutes) in all
  bool operator==(const Tour&) const = default;
};

/// Parses and checks a tour's JSON text (keys: width, height, fps, quality, auto_camera, segments[{from, to,
/// speed, duration_s, level, to_level, camera[{t, yaw, pitch, zoom}], caption}]; unknown keys are refused).
/// Throws TourError naming the JSON path.
Tour parse_tour(std::string_view json_text);

/// parse_tour of a file; errors start with the file name. Throws TourError.
Tour read_tour(const std::filesystem::path& file);

/// The tour as JSON text (every key written; parse_tour gives it back).
std::string to_json(const Tour& tour);

}  // namespace synopset::video
