#pragma once
// What one scene is asked for: frame and time, level, camera, size, colours, quality, periodic wrapping.
#include <cstdint>
#include <string>
#include <vector>

#include "synopset/analysis/display.hpp"
#include "synopset/playback/view_state.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::scene {

/// Everything a scene depends on besides the dataset. The defaults are what a one-shot image
/// (`synopset render`, REST) starts from.
struct View {
  std::int64_t frame = 0;  ///< whole frame (0-based, < frame count)
  double sub_frame = 0.0;  ///< interpolation weight towards frame + 1, in [0, 1)
  double level = 1.0;      ///< continuous level in [1, 7]
  /// The user's camera adjustments, relative to the dataset's world frame R (issue 18): with the auto
  /// camera on they orbit and scale the automatic framing; with it off they move the last framing.
  playback::CameraControl camera;
  bool auto_camera = true;
  int width = 1280;
  int height = 720;
  std::vector<int> strand_order;  ///< 1-based strand ids; empty (or not a permutation) = topology order
  renderer::Palette palette = renderer::Palette::standard;
  /// The selection (issue 22): runs [from, to) of global nucleotide indices drawn as usual, the rest
  /// faded; empty: nothing selected. Indices beyond the dataset are ignored.
  std::vector<protocol::NucleotideRange> selection;
  /// The status filter: statuses drawn unfaded (protocol::kStatusNames); empty: no filter.
  std::vector<std::string> filter;
  renderer::Quality quality = renderer::Quality::full;
  analysis::PbcMode pbc = analysis::PbcMode::center;  ///< display wrapping of simulated positions
  /// The sequence's own clock in seconds (a video's frame time), or negative: the automatic camera's
  /// smoothing then advances by the wall clock between scenes, else by the difference of these times,
  /// so a video's camera moves the same however fast it renders.
  double time_s = -1.0;
};

}  // namespace synopset::scene
