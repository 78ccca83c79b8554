#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// A perspective view of world space, sized in output pixels. Pixel coordinates have their origin at
/// the bottom-left corner of the image, +y up (GL's convention; images read back bottom-up).
struct View {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::mat4 view_proj{1.0f};
  glm::vec3 eye{0.0f};
  glm::vec3 target{0.0f};                 ///< the point the camera looks at
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  ///< unit view direction
  int width = 1;                         ///< output pixels
  int height = 1;
  float fov_y = 0.5f;  ///< radians
  float near_plane = 0.1f;
  float far_plane = 1000.0f;

  /// Distance along the view direction from the eye (positive in front).
  float depth_of(glm::vec3 world) const;
  /// World units covered by one output pixel at view depth `depth`.
  float world_per_pixel(float depth) const;
  /// Output-pixel position of a world point (x right, y up; the centre of pixel (i, j) is i+0.5, j+0.5).
  glm::vec2 project(glm::vec3 world) const;
  /// Inverse projection: the world point that projects to pixel `px` at view depth `depth`.
  glm::vec3 unproject(glm::vec2 px, float depth) const;
  /// Conservative frustum test for a sphere.
  bool sphere_visible(glm::vec3 centre, float radius) const;
};

/// The view of an orbit camera (see Camera); near/far planes enclose a sphere of `scene_radius`
/// around the target.
View make_view(const Camera& camera, int width, int height, float scene_radius);

/// The fixed front camera of levels 1-3 (and the starting camera of level 4): looks down -z at the
/// origin from the distance at which a sphere of `structure_radius` fills the view with a margin.
Camera front_camera(float structure_radius, int width, int height);

}  // namespace synopset::renderer
