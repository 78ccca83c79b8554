#include "transition_math.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace synopset::renderer {

namespace {

float clamp01(float t) {
  return std::clamp(t, 0.0f, 1.0f);
}

std::vector<int> heatbar_order(const Scene& scene) {
  std::vector<int> order = scene.strand_order;
  if (order.empty()) {
    for (int s = 0; s < static_cast<int>(scene.strands.size()); ++s) order.push_back(s);
  }
  return order;
}

// Point at arc length `s` along the polyline (clamped to its ends).
glm::vec3 along(const std::vector<glm::vec3>& path, const std::vector<float>& arc, float s) {
  if (s <= 0.0f) return path.front();
  const auto it = std::upper_bound(arc.begin(), arc.end(), s);
  if (it == arc.end()) return path.back();
  const std::size_t i = static_cast<std::size_t>(it - arc.begin());
  const float len = arc[i] - arc[i - 1];
  return len > 0.0f ? lerp_exact(path[i - 1], path[i], (s - arc[i - 1]) / len) : path[i];
}

}  // namespace

LevelSplit split_level(float level) {
  const float l = std::clamp(level, 1.0f, 7.0f);
  int k = static_cast<int>(std::floor(l));
  if (k >= 7) return {7, 0.0f};
  return {k, l - static_cast<float>(k)};
}

glm::vec3 lerp_exact(glm::vec3 a, glm::vec3 b, float t) {
  if (t <= 0.0f) return a;
  if (t >= 1.0f) return b;
  return a * (1.0f - t) + b * t;
}

float lerp_exact(float a, float b, float t) {
  if (t <= 0.0f) return a;
  if (t >= 1.0f) return b;
  return a * (1.0f - t) + b * t;
}

std::vector<StrandChain> split_progress_bar(const StrandChain& bar, const Scene& scene) {
  std::vector<StrandChain> out(scene.strands.size());
  std::size_t next = 0;
  for (int s : heatbar_order(scene)) {
    StrandChain& piece = out[static_cast<std::size_t>(s)];
    piece.radius = bar.radius;
    piece.smooth = bar.smooth;
    const std::size_t n = scene.strands[static_cast<std::size_t>(s)].nucleotides.size();
    for (std::size_t j = 0; j < n && next < bar.points.size(); ++j)
      piece.points.push_back(bar.points[next++]);
  }
  return out;
}

std::vector<glm::vec2> progress_bar_parts(const Scene& scene) {
  std::size_t total = 0;
  for (const SceneStrand& s : scene.strands) total += s.nucleotides.size();
  std::vector<glm::vec2> parts(scene.strands.size(), glm::vec2(0.0f));
  std::size_t before = 0;
  for (int s : heatbar_order(scene)) {
    const std::size_t n = scene.strands[static_cast<std::size_t>(s)].nucleotides.size();
    const float denom = static_cast<float>(std::max<std::size_t>(total, 1));
    parts[static_cast<std::size_t>(s)] = {before / denom, (before + n) / denom};
    before += n;
  }
  return parts;
}

void crawl_into(const StrandChain& from, const StrandChain& to, float t, StrandChain& out) {
  assert(from.points.size() == to.points.size() && "crawl_into: chains differ in size");
  const std::size_t n = from.points.size();
  out.points.resize(n);
  out.radius = lerp_exact(from.radius, to.radius, t);
  out.smooth = t < 0.5f ? from.smooth : to.smooth;
  if (n == 0) return;
  // The path runs from the tail (last point) to the head (point 0) of the source, then straight to
  // the head's target. Point j starts at arc position arc_j and slides forward by the same distance.
  std::vector<glm::vec3> path(from.points.rbegin(), from.points.rend());
  path.push_back(to.points.front());
  std::vector<float> arc(path.size(), 0.0f);
  for (std::size_t i = 1; i < path.size(); ++i) arc[i] = arc[i - 1] + glm::distance(path[i - 1], path[i]);
  const float connector = arc.back() - arc[n - 1];
  const float slide = connector * clamp01(t / kCrawlHeadPhase);
  const float settle = clamp01((t - kCrawlHeadPhase) / (1.0f - kCrawlHeadPhase));
  for (std::size_t j = 0; j < n; ++j) {
    const float start = arc[n - 1 - j];
    const glm::vec3 trail = slide > 0.0f ? along(path, arc, start + slide) : from.points[j];
    out.points[j] = lerp_exact(trail, to.points[j], settle);
  }
}

void lerp_chain_into(const StrandChain& from, const StrandChain& to, float t, StrandChain& out) {
  assert(from.points.size() == to.points.size() && "lerp_chain_into: chains differ in size");
  out.points.resize(from.points.size());
  for (std::size_t j = 0; j < from.points.size(); ++j)
    out.points[j] = lerp_exact(from.points[j], to.points[j], t);
  out.radius = lerp_exact(from.radius, to.radius, t);
  out.smooth = t < 0.5f ? from.smooth : to.smooth;
}

glm::vec3 chains_centroid(const std::vector<StrandChain>& chains) {
  glm::dvec3 sum(0.0);
  std::size_t n = 0;
  for (const StrandChain& c : chains) {
    for (const glm::vec3& p : c.points) sum += glm::dvec3(p);
    n += c.points.size();
  }
  return n ? glm::vec3(sum / static_cast<double>(n)) : glm::vec3(0.0f);
}

glm::vec3 schematic_offset(glm::vec3 schematic_centroid, glm::vec3 mean_position, float t) {
  return (mean_position - schematic_centroid) * clamp01(t / kTranslatePhase);
}

float morph_weight(float t) {
  // Eased: paired strands that share one schematic tube separate gently instead of at once.
  const float u = clamp01((t - kTranslatePhase) / (1.0f - kTranslatePhase));
  return u * u * (3.0f - 2.0f * u);
}

void schematic_to_snake_into(const StrandChain& schematic, glm::vec3 offset, const StrandChain& snake,
                             float t, StrandChain& out) {
  assert(schematic.points.size() == snake.points.size() && "schematic_to_snake_into: sizes differ");
  const float w = morph_weight(t);
  out.points.resize(schematic.points.size());
  for (std::size_t j = 0; j < out.points.size(); ++j) {
    out.points[j] = lerp_exact(schematic.points[j] + offset, snake.points[j], w);
  }
  out.radius = lerp_exact(schematic.radius, snake.radius, w);
  out.smooth = w < 0.5f ? schematic.smooth : snake.smooth;
}

Camera camera_4to5(const Camera& schematic_camera, const Camera& snake_camera, glm::vec3 schematic_centroid,
                   glm::vec3 mean_position, float t) {
  Camera c = t >= 1.0f ? snake_camera : schematic_camera;
  const glm::vec3 moved = schematic_camera.target + schematic_offset(schematic_centroid, mean_position, t);
  c.target = lerp_exact(moved, snake_camera.target, morph_weight(t));
  c.distance = lerp_exact(schematic_camera.distance, snake_camera.distance, clamp01(t));
  return c;
}

SnakesToMeshes snakes_to_meshes(float t) {
  const float u = clamp01(t);
  return {std::min(1.0f, 2.0f * (1.0f - u)), std::min(1.0f, 2.0f * u), u};
}

MeshesToAtoms meshes_to_atoms(float t) {
  const float u = clamp01(t);
  return {std::min(1.0f, 2.0f * (1.0f - u)), std::min(1.0f, 2.0f * u)};
}

BarToHeatbars bar_to_heatbars(float t) {
  const float u = clamp01(t);
  return {1.0f - u, u};
}

float heatbars_to_schematic(float t) {
  const float rest = 1.0f - clamp01(t);
  return 1.0f - rest * rest;
}

}  // namespace synopset::renderer
