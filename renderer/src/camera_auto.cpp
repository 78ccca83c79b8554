#include "synopset/renderer/camera_auto.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace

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
  const glm::vec3 centre = chains_centroid(chains);
  float radius = 0.0f;
  for (const auto& ch : chains)
    for (const glm::vec3& p : ch.points) radius = std::max(radius, glm::distance(p, centre) + ch.radius);
  return fit_camera_sphere(c, centre, radius, aspect);
}

void AutoCamera::reset() {
  have_state_ = false;
}

void AutoCamera::update(const std::vector<glm::vec3>& points, float dt_s, float aspect, Camera& camera) {
  if (points.empty()) return;
  glm::dvec3 sum(0.0);
  for (const glm::vec3& p : points) sum += glm::dvec3(p);
  const glm::vec3 mean(sum / static_cast<double>(points.size()));
  const glm::vec3 centre =
      have_state_ ? centre_ + (mean - centre_) * smoothing_weight(dt_s, settings_.centre_time_constant_s)
                  : mean;
  // The radius is measured from the point the camera really aims at, so nothing leaves the view even
  // while the aim point lags behind the mean.
  float far2 = 0.0f;
  for (const glm::vec3& p : points) {
    const glm::vec3 d = p - centre;
    far2 = std::max(far2, glm::dot(d, d));
  }
  const float needed =
      std::max(settings_.margin * (std::sqrt(far2) + settings_.padding), settings_.min_radius);
  const bool had_state = have_state_;
  centre_ = centre;
  have_state_ = true;
  if (!had_state || needed >= radius_) {
    radius_ = needed;
  } else {
    radius_ = needed + (radius_ - needed) * (1.0f - smoothing_weight(dt_s, settings_.shrink_time_constant_s));
  }
  if (!enabled_) return;
  camera.target = centre_ + pan_;
  // A panned view still has to hold the whole sphere: frame the sphere grown by the offset.
  camera.distance = fit_distance(radius_ + glm::length(pan_), camera.fov_y_deg, aspect) / zoom_;
  camera.auto_camera = true;
}

void AutoCamera::update_sphere(glm::vec3 centre, float radius, float dt_s, float aspect, Camera& camera) {
  centre_ = have_state_
                ? centre_ + (centre - centre_) * smoothing_weight(dt_s, settings_.centre_time_constant_s)
                : centre;
  const float needed = std::max(radius + glm::length(centre - centre_), settings_.min_radius);
  if (!have_state_ || needed >= radius_) {
    radius_ = needed;
  } else {
    radius_ = needed + (radius_ - needed) * (1.0f - smoothing_weight(dt_s, settings_.shrink_time_constant_s));
  }
  have_state_ = true;
  if (!enabled_) return;
  camera.target = centre_ + pan_;
  camera.distance = fit_distance(radius_ + glm::length(pan_), camera.fov_y_deg, aspect) / zoom_;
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
