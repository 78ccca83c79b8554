#pragma once
#include <string_view>

namespace synopset::renderer {

/// Easing of a level animation (protocol `level` {easing}).
enum class Easing { linear, smooth };

/// Parses "linear" / "smooth"; returns false (and leaves `out`) for anything else.
bool parse_easing(std::string_view text, Easing& out);
/// Easing curve on [0, 1]: linear, or smoothstep 3u^2 - 2u^3. Clamps u.
float ease(Easing e, float u);

/// "Go to level X over D ms" (SPEC §5 `level` message): animates the continuous level from where it is
/// to the target, passing through every level in between (the transitions k -> k+1 are drawn on the
/// way). A pure function of time: level_at(now) depends only on the last go_to() call. Retargeting
/// mid-way starts from the level shown at that moment, so L never jumps.
class LevelAnimator {
 public:
  explicit LevelAnimator(float level = 1.0f);

  /// Starts an animation at `now_ms` towards `target` (clamped to [1, 7]); duration <= 0 jumps.
  void go_to(float target, double duration_ms, Easing easing, double now_ms);
  /// Level at `now_ms` (clamped to the animation's ends).
  float level_at(double now_ms) const;
  /// True while now_ms is before the end of the animation.
  bool animating(double now_ms) const;
  float target() const { return target_; }

 private:
  float start_level_;
  float target_;
  double start_ms_ = 0.0;
  double duration_ms_ = 0.0;
  Easing easing_ = Easing::linear;
};

}  // namespace synopset::renderer
