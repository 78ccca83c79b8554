#include "synopset/renderer/view.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace synopset::renderer {

float View::depth_of(glm::vec3 world) const {
  return glm::dot(world - eye, forward);
}

float View::world_per_pixel(float depth) const {
  return 2.0f * depth * std::tan(0.5f * fov_y) / float(height);
}

glm::vec2 View::project(glm::vec3 world) const {
  const glm::vec4 clip = view_proj * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return (ndc * 0.5f + 0.5f) * glm::vec2(width, height);
}

glm::vec3 View::unproject(glm::vec2 px, float depth) const {
  const glm::vec2 ndc = px / glm::vec2(width, height) * 2.0f - 1.0f;
  const float t = std::tan(0.5f * fov_y);
  const float aspect = float(width) / float(height);
  const glm::vec4 v(ndc.x * depth * t * aspect, ndc.y * depth * t, -depth, 1.0f);
  return glm::vec3(glm::inverse(view) * v);
}

bool View::sphere_visible(glm::vec3 centre, float radius) const {
  const glm::vec3 v = glm::vec3(view * glm::vec4(centre, 1.0f));
  const float depth = -v.z;
  if (depth + radius < near_plane || depth - radius > far_plane) return false;
  const float ty = std::tan(0.5f * fov_y), tx = ty * float(width) / float(height);
  // Distances to the four side planes through the eye (normals pointing inwards).
  const float cy = std::sqrt(1.0f + ty * ty), cx = std::sqrt(1.0f + tx * tx);
  if ((depth * tx - v.x) / cx < -radius || (depth * tx + v.x) / cx < -radius) return false;
  if ((depth * ty - v.y) / cy < -radius || (depth * ty + v.y) / cy < -radius) return false;
  return true;
}

View make_view(const Camera& camera, int width, int height, float scene_radius) {
  View v;
  v.width = std::max(width, 1);
  v.height = std::max(height, 1);
  v.fov_y = glm::radians(std::clamp(camera.fov_y_deg, 1.0f, 170.0f));
  const float pitch = std::clamp(camera.pitch, -1.55f, 1.55f);
  const float dist = std::max(camera.distance, 1e-3f);
  const glm::vec3 dir(std::cos(pitch) * std::sin(camera.yaw), std::sin(pitch),
                      std::cos(pitch) * std::cos(camera.yaw));
  v.eye = camera.target + dist * dir;
  v.target = camera.target;
  v.forward = -dir;
  v.view = glm::lookAt(v.eye, camera.target, glm::vec3(0.0f, 1.0f, 0.0f));
  const float r = std::max(scene_radius, 1.0f);
  v.near_plane = std::max(dist - 2.0f * r, dist * 0.01f);
  v.far_plane = dist + 2.0f * r + 10.0f;
  v.proj = glm::perspective(v.fov_y, float(v.width) / float(v.height), v.near_plane, v.far_plane);
  v.view_proj = v.proj * v.view;
  return v;
}

Camera front_camera(float structure_radius, int width, int height) {
  Camera c;
  const float r = structure_radius > 0.0f ? structure_radius : 1.0f;
  const float half_y = glm::radians(c.fov_y_deg) * 0.5f;
  const float half_x = std::atan(std::tan(half_y) * float(std::max(width, 1)) / float(std::max(height, 1)));
  c.distance = 1.05f * r / std::sin(std::min(half_x, half_y));
  c.auto_camera = false;
  return c;
}

}  // namespace synopset::renderer
