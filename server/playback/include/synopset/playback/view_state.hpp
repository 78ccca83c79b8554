#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "synopset/protocol/messages.hpp"

namespace synopset::playback {

/// The user's camera adjustments. With auto camera the renderer's camera follows the structure and
/// these rotate and scale it; without, they define it around the structure's first framing.
struct CameraControl {
  double yaw = 0.0;    ///< radians
  double pitch = 0.0;  ///< radians, |pitch| < pi/2
  double zoom = 1.0;   ///< > 1: closer
  double pan_x = 0.0;  ///< in view widths (fraction of the distance)
  double pan_y = 0.0;
  bool operator==(const CameraControl&) const = default;
};

/// Everything a streamed image depends on, as of one moment. Two equal states give the same image,
/// so the server renders only when the state differs from the last one rendered.
struct ViewState {
  std::int64_t frame = 0;  ///< whole frame
  float sub_frame = 0.0f;  ///< interpolation weight towards frame + 1, quantised (0 when fast)
  std::int64_t step = 0;   ///< filled by the caller from the trajectory
  double level = 1.0;      ///< continuous level, quantised to 1/1000
  CameraControl camera;
  bool auto_camera = true;
  int width = 1280;
  int height = 720;
  int jpeg_quality = 80;
  std::vector<int> strand_order;  ///< 1-based strand ids; empty = topology order
  /// Status colours from the controller's hello; empty: the server's default (`serve --palette`).
  std::optional<protocol::ColourPalette> palette;
  /// The selection (issue 22): canonical runs of global nucleotide indices (selection.hpp); everything
  /// else is drawn faded. Empty: nothing selected, nothing faded.
  std::vector<protocol::NucleotideRange> selection;
  /// The status filter: statuses drawn unfaded (protocol::Filter names); empty: no filter.
  std::vector<std::string> filter;
  std::uint64_t data_version = 0;  ///< bumped by the caller when the data behind a frame changes
  bool operator==(const ViewState&) const = default;
};

}  // namespace synopset::playback
