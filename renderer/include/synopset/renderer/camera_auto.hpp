#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// Tuning of the automatic camera (SPEC §4, paper "Automated Camera Management").
struct AutoCameraSettings {
  float centre_time_constant_s = 0.5f;  ///< exponential smoothing of the aim point
  float shrink_time_constant_s = 2.0f;  ///< how slowly the framed radius shrinks (it grows at once)
  float margin = 1.08f;                 ///< the projected extent fills 1 / margin of the image
  float padding = 1.0f;                 ///< world units added for the drawn size of nucleotides/atoms
  float min_radius = 2.0f;              ///< never frame less than this (world units)
};

/// Smallest distance at which a sphere of `radius` around the target fits the view of a perspective
/// camera with vertical field of view `fov_y_deg` and the given aspect (width / height).
float fit_distance(float radius, float fov_y_deg, float aspect);

/// The point the automatic camera aims at: the centre of the points' bounding box on the image plane
/// of `orientation` (its yaw and pitch; target and distance unused), at the depth of their mean.
glm::vec3 projected_box_centre(const std::vector<glm::vec3>& points, const Camera& orientation);

/// Smallest eye-to-target distance at which every point of `points`, grown by `padding` world units,
/// projects inside the image shrunk by `margin` (>= 1; 1.08 leaves 4 % on each border) for the camera's
/// target, orientation and field of view: the projected extent, exact for the perspective camera.
float fit_distance_projected(const std::vector<glm::vec3>& points, const Camera& camera, float aspect,
                             float margin, float padding);

/// One-shot automatic framing (no smoothing), the framing AutoCamera converges to: `base` with its
/// target at projected_box_centre and the distance that fits the projected extent (orientation kept).
Camera fit_camera(const Camera& base, const std::vector<glm::vec3>& points, float aspect,
                  const AutoCameraSettings& settings = {});
/// One-shot framing of a sphere.
Camera fit_camera_sphere(const Camera& base, glm::vec3 centre, float radius, float aspect,
                         const AutoCameraSettings& settings = {});

/// The camera a caller with the automatic camera on uses at level L, without smoothing (`synopset
/// render --camera auto`, REST images): the fixed front camera up to level 3 (the renderer ignores the
/// camera there), the schematic's projected extent on (3, 5) (the 3 -> 4 view moves from the front
/// camera to it), every nucleotide (scene.positions) from level 5 on; orientation and field of view from
/// `base`. The renderer interpolates the view over the transitions 3 -> 4 and 4 -> 5 from these, so the image
/// never jumps.
Camera camera_for_level(const Scene& scene, float level, const Camera& base);

/// Automatic camera: aims at the (smoothed) centre of the nucleotides' projected extent, keeps the
/// orientation (yaw, pitch) the user chose, and sets the distance so that every nucleotide projects
/// inside the image (issue 18: the projected extent, not a bounding sphere, so a flat or long structure
/// fills the frame). The extent is measured about the smoothed aim point itself, so the framing holds
/// every point in every frame; the distance grows at once and shrinks slowly. Manual orbit and zoom
/// keep working while it is on (zoom scales the fitted distance); pan moves the aim point by an offset.
/// Not thread-safe; one per playback session.
class AutoCamera {
 public:
  explicit AutoCamera(AutoCameraSettings settings = {}) : settings_(settings) {}

  /// Turns the automatic framing on or off. Off: update() leaves target and distance alone.
  void set_enabled(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }
  /// Forgets the smoothing history: the next update() frames the points at once.
  void reset();

  /// Feeds the display positions of this frame, `dt_s` seconds after the previous update; writes the
  /// aim point and distance into `camera` (orientation and field of view are kept). Points may be empty
  /// (nothing changes).
  void update(const std::vector<glm::vec3>& points, float dt_s, float aspect, Camera& camera);
  /// Frames a fixed sphere (used for the schematic levels and for transitions into them).
  void update_sphere(glm::vec3 centre, float radius, float dt_s, float aspect, Camera& camera);

  /// Manual controls (SPEC §5 `camera` op), in CSS pixels of a view `height_px` high.
  void orbit(Camera& camera, float dx_px, float dy_px, float height_px) const;
  /// factor > 1 zooms in. With the automatic camera on this scales the fitted distance.
  void zoom(Camera& camera, float factor);
  void pan(Camera& camera, float dx_px, float dy_px, float height_px);
  /// Back to the automatic framing with no zoom or pan offset.
  void reset_manual();

  glm::vec3 smoothed_centre() const { return centre_; }
  /// The fitted eye-to-target distance before zoom.
  float framed_distance() const { return distance_; }

 private:
  /// Takes `centre` as the aim point; the distance grows to `needed_distance` at once, shrinks slowly.
  void follow(glm::vec3 centre, float needed_distance, float dt_s);
  AutoCameraSettings settings_;
  bool enabled_ = true;
  bool have_state_ = false;
  glm::vec3 centre_{0.0f};
  float distance_ = 0.0f;
  float zoom_ = 1.0f;
  glm::vec3 pan_{0.0f};
};

}  // namespace synopset::renderer
