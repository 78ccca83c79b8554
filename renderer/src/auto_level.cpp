#include "synopset/renderer/auto_level.hpp"

#include <algorithm>

namespace synopset::renderer {

int level_for_speed(float frames_per_second, const AutoLevelSettings& settings) {
  for (int i = 0; i < 6; ++i) {
    if (frames_per_second >= settings.boundaries[static_cast<std::size_t>(i)]) return i + 1;
  }
  return 7;
}

int AutoLevel::update(float frames_per_second) {
  if (level_ < 1 || level_ > 7) {
    level_ = level_for_speed(frames_per_second, settings_);
    return level_;
  }
  const float h = std::max(settings_.hysteresis, 1.0f);
  // More abstract while the speed is clearly above the boundary above the current level.
  while (level_ > 1 && frames_per_second >= settings_.boundaries[static_cast<std::size_t>(level_ - 2)] * h) {
    --level_;
  }
  // More detailed while the speed is clearly below the boundary below it.
  while (level_ < 7 && frames_per_second < settings_.boundaries[static_cast<std::size_t>(level_ - 1)] / h) {
    ++level_;
  }
  return level_;
}

}  // namespace synopset::renderer
