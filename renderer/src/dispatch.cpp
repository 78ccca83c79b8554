// Maps the continuous level L (SPEC §4) to representations and transitions: levels 1-7, the six
// transitions and the transition views are registered in the tables below.
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "emphasis.hpp"
#include "levels.hpp"
#include "representation.hpp"
#include "synopset/renderer/layout.hpp"
#include "transition_levels.hpp"

namespace synopset::renderer {
namespace {

/// Representations of levels 1..7 (index = level); nullptr = not in this build.
const Representation* level_table(int k) {
  switch (k) {
    case 1:
      return &detail::progress_bar_representation();
    case 2:
      return &detail::heatbar_array_representation();
    case 3:
      return &detail::schematic2d_representation();
    case 4:
      return &detail::schematic3d_representation();
    // levels 5-7
    case 5:
      return &detail::precise_snakes_representation();
    case 6:
      return &detail::all_nt_representation();
    case 7:
      return &detail::atomistic_representation();
    default:
      return nullptr;
  }
}

/// Transition k -> k+1 (index k = 1..6); nullptr: the nearer level is drawn instead.
TransitionBuilder transition_table(int k) {
  switch (k) {
    // transitions
    case 1:
    case 2:
    case 3:
    case 4:
    case 5:
    case 6:
      return &detail::build_transition;
    default:
      (void)k;
      return nullptr;
  }
}

/// View during transition k -> k+1 (camera interpolation); nullptr: the nearer level's view.
ViewBuilder transition_view_table(int k) {
  switch (k) {
    // transition views
    case 3:
      return &detail::transition_view_3to4;
    case 4:
      return &detail::transition_view_4to5;
    default:
      (void)k;
      return nullptr;
  }
}

float scene_radius(const Scene& scene) {
  float r = scene.structure_radius > 0.0f ? scene.structure_radius : bounding_radius(scene.positions);
  return r > 0.0f ? r : 1.0f;
}

void check_level(float level) {
  if (!(level >= 1.0f && level <= 7.0f))
    throw std::invalid_argument("level must be a number in [1, 7], got " + std::to_string(level));
}

}  // namespace

const Representation* representation_for_level(int k) {
  return level_table(k);
}

View scene_view(const Scene& scene) {
  check_level(scene.level);
  const int k = int(std::floor(scene.level));
  const float t = scene.level - float(k);
  if (t > 1e-4f && k < 7)
    if (ViewBuilder vb = transition_view_table(k)) return vb(scene, scene.level);
  const int shown = int(std::lround(scene.level));
  if (shown <= 3) {
    const float r = scene_radius(scene);
    return make_view(front_camera(r, scene.width, scene.height), scene.width, scene.height, r);
  }
  return make_view(scene.camera, scene.width, scene.height, scene_radius(scene));
}

namespace {

/// The level's or the transition's draw list, before any fading.
void build_representation(const Scene& scene, DrawList& out) {
  const int k = int(std::floor(scene.level));
  const float t = scene.level - float(k);
  if (t > 1e-4f && k < 7) {
    if (TransitionBuilder tb = transition_table(k)) return tb(k, t, scene, out.view, out);
  }
  const int shown = int(std::lround(scene.level));
  const Representation* rep = level_table(shown);
  if (rep == nullptr)
    throw std::invalid_argument("level " + std::to_string(shown) + " is not available in this build");
  rep->build(scene, out.view, out);
}

}  // namespace

DrawList build_draw_list(const Scene& scene) {
  DrawList out;
  out.view = scene_view(scene);
  out.background = scene.background;
  build_representation(scene, out);
  // Outside the selection or the status filter: faded, whatever the level (issue 22).
  detail::fade_draw_list(detail::faded_nucleotides(scene), out);
  return out;
}

}  // namespace synopset::renderer
