#include "synopset/scene/levels.hpp"

#include <cmath>

#include "synopset/analysis/smoothed_trajectory.hpp"

namespace synopset::scene {

bool draws_simulation(double level) {
  return level > 4.0;
}

int smoothing_radius(double level) {
  if (level <= 4.0 || level >= 6.0) return 0;
  if (level <= 5.0) return analysis::kDefaultSmoothingRadius;
  return static_cast<int>(std::lround(analysis::kDefaultSmoothingRadius * (6.0 - level)));
}

}  // namespace synopset::scene
