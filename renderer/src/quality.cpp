#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

QualitySettings quality_settings(Quality q) {
  QualitySettings s;
  if (q == Quality::interactive) {
    s.ao_samples = 6;
    s.resolution_scale = 0.5f;
    s.smoothing_radius_px = 0;  // tube normals are already smooth; the filter is the full preset's
  } else {
    s.ao_samples = 16;
    s.resolution_scale = 1.0f;
    s.smoothing_radius_px = 2;
  }
  return s;
}

}  // namespace synopset::renderer
