#pragma once
#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// A SynoPoint (after Mol*'s representations): a pure build step from the scene and the view to
/// primitive arrays. Stateless; safe to call from any thread.
class Representation {
 public:
  virtual ~Representation() = default;
  virtual const char* name() const = 0;
  /// Appends this representation's layers to `out` (out.view is already set).
  virtual void build(const Scene& scene, const View& view, DrawList& out) const = 0;
};

/// The representation of integer level k (1..7), or nullptr when this build has none.
const Representation* representation_for_level(int k);

/// A transition k -> k+1 at progress t in (0, 1). dispatch.cpp registers them.
using TransitionBuilder = void (*)(int k, float t, const Scene& scene, const View& view, DrawList& out);
/// The view used at a level (fixed front camera at levels <= 3, scene.camera from 4 on).
using ViewBuilder = View (*)(const Scene& scene, float level);

/// The view for scene.level.
View scene_view(const Scene& scene);
/// Pure: the complete draw list for scene.level (an integer level or a transition; without a
/// registered transition the nearer level is drawn). Throws std::invalid_argument for a level outside
/// [1, 7] or one this build cannot draw.
DrawList build_draw_list(const Scene& scene);

}  // namespace synopset::renderer
