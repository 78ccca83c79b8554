#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// A continuous level split into the representation k (1..7) and the progress t in [0, 1) of the
/// transition k -> k+1 (t = 0 at integer levels; L = 7 gives k = 7, t = 0). Levels outside [1, 7] clamp.
struct LevelSplit {
  int k = 1;
  float t = 0.0f;
};
LevelSplit split_level(float level);

/// 1 -> 2: progress at which every strand's head has reached its place in the Heatbar Array; after it
/// the rest of the body is interpolated into place (paper, "Smooth Transitions").
inline constexpr float kCrawlHeadPhase = 0.6f;
/// 4 -> 5: progress at which the translation of the schematic to the mean nucleotide position ends
/// and the morph into the smoothed backbone sites begins (SPEC §4).
inline constexpr float kTranslatePhase = 0.3f;

/// Linear interpolation a + (b - a) t that returns exactly a at t = 0 and exactly b at t = 1.
glm::vec3 lerp_exact(glm::vec3 a, glm::vec3 b, float t);
float lerp_exact(float a, float b, float t);

/// 1 -> 2 source geometry: the Progress Bar's chain cut into one piece per strand (index =
/// Scene::strands). The bar holds all nucleotides strand after strand in heatbar order
/// (Scene::strand_order, else topology order), each strand 5' -> 3'.
std::vector<StrandChain> split_progress_bar(const StrandChain& bar, const Scene& scene);
/// Each strand's part [u0, u1] of the sequential bar, same order as split_progress_bar.
std::vector<glm::vec2> progress_bar_parts(const Scene& scene);

/// 1 -> 2 crawl of one strand, head (point 0, the 5' end) first: for t in [0, kCrawlHeadPhase] the
/// whole body slides along the path "source body, then straight to the target head" (a snake
/// following its head); then each point moves linearly from its place on that trail to its target.
/// t = 0 gives `from`, t = 1 gives `to`; radius is interpolated linearly. Sizes must match.
void crawl_into(const StrandChain& from, const StrandChain& to, float t, StrandChain& out);

/// 2 -> 3 and 3 -> 4: every control point moves linearly (radius too). Sizes must match.
void lerp_chain_into(const StrandChain& from, const StrandChain& to, float t, StrandChain& out);

/// Mean of all chain points (the schematic's centroid).
glm::vec3 chains_centroid(const std::vector<StrandChain>& chains);
/// 4 -> 5 translation of the schematic at progress t: 0 at t = 0, the full offset from the schematic's
/// centroid to `mean_position` for t >= kTranslatePhase.
glm::vec3 schematic_offset(glm::vec3 schematic_centroid, glm::vec3 mean_position, float t);
/// 4 -> 5 morph weight: 0 until kTranslatePhase, then eased (smoothstep) to 1 at t = 1.
float morph_weight(float t);
/// 4 -> 5 geometry of one strand: schematic translated by `offset`, then morphed towards the (moving)
/// snake target with morph_weight(t). Radius interpolated over the morph. Sizes must match.
void schematic_to_snake_into(const StrandChain& schematic, glm::vec3 offset, const StrandChain& snake,
                             float t, StrandChain& out);
/// 4 -> 5 camera: the aim point follows the schematic's translation during the first phase and then
/// the automatic camera's aim; the distance is interpolated over the whole progress.
Camera camera_4to5(const Camera& schematic_camera, const Camera& snake_camera, glm::vec3 schematic_centroid,
                   glm::vec3 mean_position, float t);

/// 5 -> 6 blend at progress t: nucleotide meshes fade in over the snakes during the first half, the
/// snakes fade out under them during the second (one layer is always opaque: the cross-fade mixes the
/// two layers' colours, never both towards the background), and the meshes grow from the backbone
/// outward (growth 0: every part sits on the backbone site, 1: full size and distance).
struct SnakesToMeshes {
  float snake_opacity = 1.0f;
  float mesh_opacity = 0.0f;
  float mesh_growth = 0.0f;
};
SnakesToMeshes snakes_to_meshes(float t);

/// 6 -> 7 cross-fade at progress t: opacities of the All-NT meshes and of the atoms (drawn under the
/// meshes), as 5 -> 6: the atoms fade in during the first half, the meshes fade out in the second.
struct MeshesToAtoms {
  float mesh_opacity = 1.0f;
  float atom_opacity = 0.0f;
};
MeshesToAtoms meshes_to_atoms(float t);

/// 1 -> 2 colour and shading blend: the sequential scheme fades out, 3D shading fades in.
struct BarToHeatbars {
  float sequential_mix = 1.0f;
  float shade3d = 0.0f;
};
BarToHeatbars bar_to_heatbars(float t);

/// 2 -> 3 weight of the straight-line move from the heatbars to the 2D layout at progress t: eased out,
/// 1 - (1 - t)^2, because the picture changes fastest at the end, as the strands converge onto the
/// layout's closely packed lines (a layout fitted a quarter turn from the rows moved more per step in its
/// last 5 % than the whole first third); 0 at t = 0, 1 at t = 1.
float heatbars_to_schematic(float t);

}  // namespace synopset::renderer
