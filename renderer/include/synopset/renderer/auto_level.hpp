#pragma once
#include <array>

namespace synopset::renderer {

/// Auto level thresholds (beyond the paper, SPEC §4): playback speeds in frames per second at which the
/// automatic level changes. `upper[k-2]` is the lowest speed at which level k-1 (more abstract) is
/// preferred over level k: level 7 below upper[5], level 6 in [upper[5], upper[4]), ... level 1 at and
/// above upper[0]. Defaults follow the paper's comfort ordering (Progress Bar at thousands of frames
/// per second, Atomistic at a few): 1000, 300, 100, 30, 8, 2 frames/s.
struct AutoLevelSettings {
  /// Speed boundaries between levels (1|2, 2|3, 3|4, 4|5, 5|6, 6|7), decreasing, frames/s.
  std::array<float, 6> boundaries{1000.0f, 300.0f, 100.0f, 30.0f, 8.0f, 2.0f};
  /// Hysteresis as a speed ratio: the level only changes once the speed is this factor beyond the
  /// boundary, so a speed hovering at a boundary does not flicker between two levels.
  float hysteresis = 1.3f;
  /// Duration of the animated move per level crossed, ms.
  double ms_per_level = 400.0;
};

/// The level the speed alone would pick (no hysteresis).
int level_for_speed(float frames_per_second, const AutoLevelSettings& settings = {});

/// Picks the integer level from the playback speed with hysteresis. Not thread-safe.
class AutoLevel {
 public:
  explicit AutoLevel(AutoLevelSettings settings = {}) : settings_(settings) {}
  /// Sets the current level (e.g. when auto level is switched on at a level the user chose).
  void reset(int level) { level_ = level; }
  /// The level for this playback speed, given the level chosen before: it moves to a more abstract
  /// level once speed >= boundary * hysteresis, to a more detailed one once speed < boundary / hysteresis.
  int update(float frames_per_second);
  int level() const { return level_; }
  const AutoLevelSettings& settings() const { return settings_; }

 private:
  AutoLevelSettings settings_;
  int level_ = 0;  // 0: none yet
};

}  // namespace synopset::renderer
