// The six transitions (SPEC §4, paper "Smooth Transitions Between SynoPoints") as draw-list builders.
// Geometry and colour interpolation come from the pure functions in transition_math.hpp.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "level6_all_nt.hpp"
#include "level7_atomistic.hpp"
#include "level_common.hpp"
#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "transition_levels.hpp"
#include "transition_math.hpp"

namespace synopset::renderer::detail {
namespace {

float structure_radius_of(const Scene& scene) {
  const float r = scene.structure_radius > 0.0f ? scene.structure_radius : bounding_radius(scene.positions);
  return r > 0.0f ? r : 1.0f;
}

void progress_to_heatbars(float t, const Scene& scene, const View& view, DrawList& out) {
  const StrandChain bar = progress_bar_chain(scene, view);
  const auto pieces = split_progress_bar(bar, scene);
  const auto targets = heatbar_chains(scene, view);
  const auto parts = progress_bar_parts(scene);
  // Each nucleotide keeps the bar's colour at its place on the bar (u, caps included) and blends it
  // with its heatbar colours in OKLab (mix_oklab), per nucleotide here rather than per pixel in the
  // shader (llvmpipe runs the OKLab code slowly).
  float bar_length = 0.0f;
  for (std::size_t i = 0; i + 1 < bar.points.size(); ++i)
    bar_length += glm::distance(bar.points[i], bar.points[i + 1]);
  const float n_total = float(std::max<std::size_t>(bar.points.size(), 1));
  const float cap = bar_length > 0.0f ? bar.radius * (n_total - 1.0f) / bar_length : 0.0f;
  const float span = std::max(n_total - 1.0f + 2.0f * cap, 1e-6f);
  const BarToHeatbars blend = bar_to_heatbars(t);
  const glm::vec4 edges = sequential_edges(scene, progress_bar_length_px(view));
  const auto bar_colours = sequential_colours(scene.palette);
  auto bar_colour = [&](float u) {
    return bar_colours[u < edges.x ? 0 : u < edges.y ? 1 : u < edges.z ? 2 : 3];
  };
  DrawLayer layer;
  layer.halo_band = kTubeHaloBand;
  StrandChain chain;
  for (std::size_t s = 0; s < targets.size(); ++s) {
    if (pieces[s].points.size() != targets[s].points.size() || targets[s].points.empty()) continue;
    crawl_into(pieces[s], targets[s], t, chain);
    std::vector<Rgba8> inside, contour;
    heatbar_colours(scene, int(s), inside, contour);
    const float first = parts[s].x * n_total;
    for (std::size_t j = 0; j < inside.size(); ++j) {
      const glm::vec3 bar_c = bar_colour((first + float(j) + cap) / span);
      inside[j] = pack_rgba(mix_oklab(glm::vec3(unpack_rgba(inside[j])), bar_c, blend.sequential_mix));
      contour[j] = pack_rgba(mix_oklab(glm::vec3(unpack_rgba(contour[j])), bar_c, blend.sequential_mix));
    }
    ChainSpec spec = chain_spec(chain, std::move(inside), std::move(contour), blend.shade3d, 0.0f);
    spec.nucleotides = scene.strands[s].nucleotides;
    spec.halo = blend.shade3d;
    append_ballchain(spec, view, layer);
  }
  layer.halo_depth_threshold = 0.5f * chain.radius;
  layer.ao_radius = lerp_exact(bar.radius, 2.0f * chain.radius, t);
  out.layers.push_back(std::move(layer));
  // The selection's own bar (issue 22) fades out in the first half.
  append_selection_bar(scene, view, std::clamp(1.0f - 2.0f * t, 0.0f, 1.0f), out);
}

void lerp_levels(const std::vector<StrandChain>& a, const std::vector<StrandChain>& b, float t,
                 const Scene& scene, const View& view, DrawList& out) {
  std::vector<StrandChain> chains(a.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    if (s < b.size() && a[s].points.size() == b[s].points.size()) {
      lerp_chain_into(a[s], b[s], t, chains[s]);
    } else {
      chains[s] = t < 0.5f || s >= b.size() ? a[s] : b[s];
    }
  }
  add_heatbar_layer(scene, view, chains, 1.0f, out);
}

glm::vec3 mean_position(const Scene& scene) {
  glm::dvec3 sum(0.0);
  for (const glm::vec3& p : scene.positions) sum += glm::dvec3(p);
  return scene.positions.empty() ? glm::vec3(0.0f) : glm::vec3(sum / double(scene.positions.size()));
}

void schematic_to_snakes(float t, const Scene& scene, const View& view, DrawList& out) {
  const auto schematic = schematic3d_chains(scene, view);
  const auto snakes = snake_chains(scene);
  const glm::vec3 offset = schematic_offset(chains_centroid(schematic), mean_position(scene), t);
  std::vector<StrandChain> chains(schematic.size());
  for (std::size_t s = 0; s < schematic.size(); ++s) {
    if (snakes[s].points.size() == schematic[s].points.size()) {
      schematic_to_snake_into(schematic[s], offset, snakes[s], t, chains[s]);
    } else {
      chains[s] = schematic[s];
    }
  }
  // The snakes' periodic crossings stay cut while the morph runs, so no tube spans the box.
  // Before the morph nothing is cut, like the schematic (its crossovers can be long links).
  const auto breaks =
      morph_weight(t) > 0.0f ? snake_breaks(snakes) : std::vector<std::vector<std::uint8_t>>{};
  // Sphere spacing as Ballchain's default at level 4, as the snakes' at level 5.
  const float spacing_px = lerp_exact(BallchainOptions{}.min_spacing_px, kSnakeMinSpacingPx, morph_weight(t));
  add_snake_layer(scene, view, chains, &breaks, 1.0f, out, spacing_px);
}

void snakes_to_all_nt(float t, const Scene& scene, const View& view, DrawList& out) {
  const SnakesToMeshes blend = snakes_to_meshes(t);
  add_snake_layer(scene, view, snake_chains(scene), nullptr, blend.snake_opacity, out);
  DrawLayer meshes;
  meshes.opacity = blend.mesh_opacity;
  meshes.ao_radius = 0.8f;
  meshes.halo_depth_threshold = 0.3f;
  append_all_nt(scene, view, blend.mesh_growth, meshes);
  out.layers.push_back(std::move(meshes));
}

void all_nt_to_atoms(float t, const Scene& scene, const View& view, DrawList& out) {
  const MeshesToAtoms blend = meshes_to_atoms(t);
  atomistic_representation().build(scene, view, out);
  all_nt_representation().build(scene, view, out);
  // Atoms first, meshes over them: at t = 0 only the meshes show, at t = 1 only the atoms.
  out.layers[out.layers.size() - 2].opacity = blend.atom_opacity;
  out.layers.back().opacity = blend.mesh_opacity;
}

Camera lerp_camera(const Camera& a, const Camera& b, float t) {
  Camera c = t < 0.5f ? a : b;
  c.target = lerp_exact(a.target, b.target, t);
  // Interpolate the distance in log space: zooming looks uniform.
  c.distance = t <= 0.0f   ? a.distance
               : t >= 1.0f ? b.distance
                           : std::exp(lerp_exact(std::log(a.distance), std::log(b.distance), t));
  const float two_pi = 6.28318530718f;
  float dyaw = std::fmod(b.yaw - a.yaw, two_pi);
  if (dyaw > 0.5f * two_pi) dyaw -= two_pi;
  if (dyaw < -0.5f * two_pi) dyaw += two_pi;
  c.yaw = t >= 1.0f ? b.yaw : a.yaw + dyaw * std::max(t, 0.0f);
  c.pitch = lerp_exact(a.pitch, b.pitch, t);
  c.fov_y_deg = lerp_exact(a.fov_y_deg, b.fov_y_deg, t);
  return c;
}

}  // namespace

void build_transition(int k, float t, const Scene& scene, const View& view, DrawList& out) {
  switch (k) {
    case 1:
      progress_to_heatbars(t, scene, view, out);
      return;
    case 2: {
      const auto a = heatbar_chains(scene, view);
      const auto b = schematic2d_chains(scene, view);
      lerp_levels(a, b, heatbars_to_schematic(t), scene, view, out);
      return;
    }
    case 3: {
      // Level 3 lives in the front view; its world points stay put while the camera moves to level 4's.
      const float r = structure_radius_of(scene);
      const View front = make_view(front_camera(r, scene.width, scene.height), scene.width, scene.height, r);
      const auto a = schematic2d_chains(scene, front);
      const auto b = schematic3d_chains(scene, view);
      lerp_levels(a, b, t, scene, view, out);
      return;
    }
    case 4:
      schematic_to_snakes(t, scene, view, out);
      return;
    case 5:
      snakes_to_all_nt(t, scene, view, out);
      return;
    case 6:
      all_nt_to_atoms(t, scene, view, out);
      return;
    default:
      return;
  }
}

View transition_view_3to4(const Scene& scene, float level) {
  const float r = structure_radius_of(scene);
  const Camera front = front_camera(r, scene.width, scene.height);
  const Camera c = lerp_camera(front, scene.camera, level - 3.0f);
  return make_view(c, scene.width, scene.height, std::max(r, glm::length(c.target) + r));
}

View transition_view_4to5(const Scene& scene, float level) {
  const float t = std::clamp(level - 4.0f, 0.0f, 1.0f);
  const float r = structure_radius_of(scene);
  if (!scene.camera.auto_camera) return make_view(scene.camera, scene.width, scene.height, r);
  // Automatic camera: from the caller's level-4 camera to the framing of every nucleotide, the aim
  // moving with the schematic's translation (camera_4to5).
  const float aspect = float(std::max(scene.width, 1)) / float(std::max(scene.height, 1));
  const View plain = make_view(scene.camera, scene.width, scene.height, r);
  const glm::vec3 centroid = chains_centroid(schematic3d_chains(scene, plain));
  const Camera c5 = fit_camera(scene.camera, scene.positions, aspect);
  const Camera c = camera_4to5(scene.camera, c5, centroid, mean_position(scene), t);
  const float scene_r = std::max(r, glm::distance(c.target, mean_position(scene)) + r);
  return make_view(c, scene.width, scene.height, scene_r);
}

}  // namespace synopset::renderer::detail
