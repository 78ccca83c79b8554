#pragma once
// What each video frame of a tour shows (issue 23). Pure: no GL, no FFmpeg.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "synopset/playback/view_state.hpp"
#include "synopset/video/tour.hpp"

namespace synopset::video {

/// One video frame's view of the simulation.
struct VideoFrame {
  std::int64_t frame = 0;          ///< whole simulation frame
  float sub_frame = 0.0f;          ///< weight towards frame + 1, as playback draws it (playing_position)
  double level = 1.0;              ///< continuous level
  playback::CameraControl camera;  ///< relative to the automatic camera (radians, zoom factor)
  std::size_t segment = 0;         ///< index into Tour::segments
  double time_s = 0.0;             ///< video time of the frame, k / fps
  const std::string* caption = nullptr;  ///< the segment's caption (owned by the tour), never null
};

/// The frame-by-frame plan of a tour. Segment i has round(seconds_i * fps) video frames (at least
/// one); its local video frame k shows simulation time from + k * speed / fps (from for a held frame),
/// level + (to_level - level) * (k / fps) / seconds_i, and the camera keyframes interpolated linearly
/// at k / fps (held before the first and after the last). Keeps a reference to the tour.
class Schedule {
 public:
  /// Checks the tour against a trajectory of `trajectory_frames` frames (every `from` below it, every
  /// `to` at most it). Throws TourError (`segments[2].to: ...`).
  Schedule(const Tour& tour, std::size_t trajectory_frames);

  /// Video frames in all.
  std::size_t frame_count() const { return total_; }
  /// Video seconds in all: frame_count() / fps.
  double duration_s() const;
  /// What video frame k (< frame_count()) shows.
  VideoFrame at(std::size_t k) const;

 private:
  const Tour& tour_;
  std::vector<std::size_t> first_;  ///< first video frame of each segment, then the total
  std::size_t total_ = 0;
};

/// Video frames of a segment: round(seconds() * fps), at least 1.
std::size_t segment_frames(const Segment& segment, double fps);

/// The camera of `keys` at `t_s` seconds into their segment (CameraControl{} when keys is empty).
playback::CameraControl camera_at(const std::vector<CameraKey>& keys, double t_s);

}  // namespace synopset::video
