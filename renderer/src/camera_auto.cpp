#include "synopset/renderer/camera_auto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/view.hpp"
#include "transition_math.hpp"

namespace synopset::renderer {

namespace {

constexpr float kPi = 3.14159265358979f;

float smoothing_weight(float dt_s, float time_constant_s) {
  if (time_constant_s <= 0.0f) return 1.0f;
  return 1.0f - std::exp(-std::max(dt_s, 0.0f) / time_constant_s);
}

glm::vec3 eye_direction(const Camera& camera) {
  return {std::cos(camera.pitch) * std::sin(camera.yaw), std::sin(camera.pitch),
          std::cos(camera.pitch) * std::cos(camera.yaw)};
}

/// The camera's right / up / back (towards the eye) unit vectors, as make_view builds them.
struct Basis {
  glm::vec3 right, up, back;
};
Basis basis_of(const Camera& camera) {
  Basis b;
  b.back = eye_direction(camera);
  b.right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), b.back));
  b.up = glm::cross(b.back, b.right);
  return b;
}

/// tan of the half field of view, horizontally and vertically.
glm::vec2 half_tangents(float fov_y_deg, float aspect) {
  const float ty = std::tan(0.5f * fov_y_deg * kPi / 180.0f);
  return {ty * std::max(aspect, 1e-3f), ty};
}

}  // namespace

glm::vec3 projected_box_centre(const std::vector<glm::vec3>& points, const Camera& orientation) {
  if (points.empty()) return glm::vec3(0.0f);
  glm::dvec3 sum(0.0);
  for (const glm::vec3& p : points) sum += glm::dvec3(p);
  const glm::vec3 mean(sum / double(points.size()));
  const Basis b = basis_of(orientation);
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : points) {
    const glm::vec3 d = p - mean;
    const glm::vec2 q(glm::dot(d, b.right), glm::dot(d, b.up));
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const glm::vec2 mid = 0.5f * (lo + hi);
  return mean + mid.x * b.right + mid.y * b.up;
}

float fit_distance_projected(const std::vector<glm::vec3>& points, const Camera& camera, float aspect,
                             float margin, float padding) {
  const Basis b = basis_of(camera);
  const glm::vec2 tan_half = half_tangents(camera.fov_y_deg, aspect) / std::max(margin, 1e-3f);
  float d = 0.0f;
  for (const glm::vec3& p : points) {
    const glm::vec3 v = p - camera.target;
    // The point's depth from an eye at distance D is D - z; it fits when |x| + pad <= (D - z - pad) tan.
    const float z = glm::dot(v, b.back) + padding;
    const float x = std::abs(glm::dot(v, b.right)) + padding, y = std::abs(glm::dot(v, b.up)) + padding;
    d = std::max({d, z + x / tan_half.x, z + y / tan_half.y});
  }
  return d;
}

float fit_distance(float radius, float fov_y_deg, float aspect) {
  const float half_y = 0.5f * fov_y_deg * kPi / 180.0f;
  const float half_x = std::atan(std::tan(half_y) * std::max(aspect, 1e-3f));
  return radius / std::sin(std::min(half_y, half_x));
}

Camera fit_camera(const Camera& base, const std::vector<glm::vec3>& points, float aspect,
                  const AutoCameraSettings& settings) {
  AutoCamera cam(settings);
  Camera c = base;
  cam.update(points, 0.0f, aspect, c);
  return c;
}

Camera fit_camera_sphere(const Camera& base, glm::vec3 centre, float radius, float aspect,
                         const AutoCameraSettings& settings) {
  AutoCamera cam(settings);
  Camera c = base;
  cam.update_sphere(centre, radius, 0.0f, aspect, c);
  return c;
}

Camera camera_for_level(const Scene& scene, float level, const Camera& base) {
  const float aspect = float(std::max(scene.width, 1)) / float(std::max(scene.height, 1));
  Camera c = base;
  c.auto_camera = true;
  if (level >= 5.0f) return fit_camera(c, scene.positions, aspect);
  const float r = scene.structure_radius > 0.0f ? scene.structure_radius
                                                : std::max(bounding_radius(scene.positions), 1.0f);
  if (level <= 3.0f) {
    Camera front = front_camera(r, scene.width, scene.height);
    front.auto_camera = true;
    return front;
  }
  const auto chains = schematic3d_chains(scene, make_view(c, scene.width, scene.height, r));
  std::vector<glm::vec3> points;
  AutoCameraSettings settings;
  float tube = 0.0f;
  for (const auto& ch : chains) {
    points.insert(points.end(), ch.points.begin(), ch.points.end());
    tube = std::max(tube, ch.radius);
  }
  settings.padding = tube;
  return fit_camera(c, points, aspect, settings);
}

void AutoCamera::reset() {
  have_state_ = false;
}

void AutoCamera::update(const std::vector<glm::vec3>& points, float dt_s, float aspect, Camera& camera) {
  if (points.empty()) return;
  const glm::vec3 aim = projected_box_centre(points, camera);
  const glm::vec3 centre =
      have_state_ ? centre_ + (aim - centre_) * smoothing_weight(dt_s, settings_.centre_time_constant_s)
                  : aim;
  // The extent is measured about the point the camera really aims at (smoothed, panned), so nothing
  // leaves the view even while the aim point lags behind.
  Camera probe = camera;
  probe.target = centre + pan_;
  const float needed =
      std::max(fit_distance_projected(points, probe, aspect, settings_.margin, settings_.padding),
               fit_distance(settings_.min_radius, camera.fov_y_deg, aspect));
  follow(centre, needed, dt_s);
  if (!enabled_) return;
  camera.target = centre_ + pan_;
  camera.distance = distance_ / zoom_;
  camera.auto_camera = true;
}

void AutoCamera::follow(glm::vec3 centre, float needed_distance, float dt_s) {
  const bool had_state = have_state_;
  centre_ = centre;
  have_state_ = true;
  if (!had_state || needed_distance >= distance_) {
    distance_ = needed_distance;
  } else {
    distance_ = needed_distance + (distance_ - needed_distance) *
                                      (1.0f - smoothing_weight(dt_s, settings_.shrink_time_constant_s));
  }
}

void AutoCamera::update_sphere(glm::vec3 centre, float radius, float dt_s, float aspect, Camera& camera) {
  const glm::vec3 smoothed =
      have_state_ ? centre_ + (centre - centre_) * smoothing_weight(dt_s, settings_.centre_time_constant_s)
                  : centre;
  // A panned view still has to hold the whole sphere: frame the sphere grown by the offset.
  const float r = std::max(radius + glm::length(centre - smoothed), settings_.min_radius) + glm::length(pan_);
  follow(smoothed, fit_distance(r, camera.fov_y_deg, aspect), dt_s);
  if (!enabled_) return;
  camera.target = centre_ + pan_;
  camera.distance = distance_ / zoom_;
  camera.auto_camera = true;
}

void AutoCamera::orbit(Camera& camera, float dx_px, float dy_px, float height_px) const {
  const float radians_per_px = kPi / std::max(height_px, 1.0f);
  camera.yaw -= dx_px * radians_per_px;
  camera.pitch = std::clamp(camera.pitch + dy_px * radians_per_px, -1.55f, 1.55f);
}

void AutoCamera::zoom(Camera& camera, float factor) {
  if (!(factor > 0.0f)) return;
  zoom_ = std::clamp(zoom_ * factor, 0.05f, 50.0f);
  camera.distance = std::max(camera.distance / factor, 1e-3f);
}

void AutoCamera::pan(Camera& camera, float dx_px, float dy_px, float height_px) {
  const glm::vec3 back = eye_direction(camera);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back));
  const glm::vec3 up = glm::cross(back, right);
  const float half_y = 0.5f * camera.fov_y_deg * kPi / 180.0f;
  const float world_per_px = 2.0f * camera.distance * std::tan(half_y) / std::max(height_px, 1.0f);
  const glm::vec3 shift = (-dx_px * right + dy_px * up) * world_per_px;
  camera.target += shift;
  if (enabled_) pan_ += shift;
}

void AutoCamera::reset_manual() {
  zoom_ = 1.0f;
  pan_ = glm::vec3(0.0f);
  have_state_ = false;
}

}  // namespace synopset::renderer
