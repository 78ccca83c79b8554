#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// Packed colour, R in the lowest byte (GL_RGBA8 / GL_UNSIGNED_BYTE order).
using Rgba8 = std::uint32_t;
/// Packs a [0,1] colour (clamped) and alpha.
Rgba8 pack_rgba(glm::vec3 rgb, float alpha = 1.0f);
glm::vec4 unpack_rgba(Rgba8 c);

/// One impostor sphere. `c` is the sphere centre's nucleotide coordinate along its chain and
/// `dc_dworld` how fast it grows per world unit along the chain; the fragment shader evaluates
/// c + dot(hit - centre, dc_dworld) per pixel, so colour stripes and the sequential bar scheme have
/// pixel-exact boundaries whatever the sphere spacing. Layout matches the GPU buffer (std430).
struct SphereInstance {
  glm::vec4 centre_radius{0.0f};  ///< world xyz, radius
  glm::vec4 dc_dworld_c{0.0f};    ///< xyz: dc/dworld, w: c
  std::uint32_t chain = 0;        ///< index into DrawLayer::chains
  std::uint32_t pad_[3] = {0, 0, 0};
};

/// Largest DrawLayer::halo_band: the identity colour keeps at least 40 % of a tube's width.
inline constexpr float kMaxHaloBand = 0.6f;
/// The contour band of tubes and heatbars (levels 2-5).
inline constexpr float kTubeHaloBand = 0.45f;

/// Per-chain colouring and shading, read by the fragment shaders (std430, 48 bytes).
struct ChainParams {
  std::uint32_t colour_offset = 0;  ///< first entry of this chain in inside/contour_colours
  std::uint32_t colour_count = 1;   ///< entries; the colour index is clamp(round(c), 0, count-1)
  float c_min = 0.0f;               ///< centre-line c range, for the sequential coordinate
  float c_max = 0.0f;
  float cap = 0.0f;             ///< sphere radius in c units (the caps count in the sequential extent)
  float sequential_mix = 0.0f;  ///< 0: per-nucleotide colours, 1: sequential progress-bar scheme (> 0.5)
  float u0 = 0.0f;              ///< this chain's part [u0, u1] of the sequential bar
  float u1 = 1.0f;
  float shade3d = 1.0f;  ///< 0: flat colour, 1: full screen-space 3D shading and AO
  float halo = 1.0f;     ///< weight of the contour band (DrawLayer::halo_band): 0 none, 1 full
  /// Depth extent of the spheres relative to their radius: 1 round; small values flatten them into
  /// discs facing the camera, whose outline is exact in pixels (the flat Progress Bar).
  float depth_scale = 1.0f;
  /// 1: the chain ends exactly at its end points (no round caps; cap = 0), as the Progress Bar.
  float square_ends = 0.0f;
};

/// Unit meshes for instanced triangle geometry: sphere of radius 1 at the origin (an ellipsoid
/// under a non-uniform transform), cylinder of radius 1 from z = 0 to z = 1.
enum class MeshKind : std::uint8_t { sphere, cylinder };

/// One mesh instance: unit mesh -> world transform and colours.
struct MeshInstance {
  glm::mat4 model{1.0f};
  Rgba8 colour = 0xffffffffu;
  Rgba8 contour = 0xffffffffu;  ///< drawn as the halo band (same as colour for none)
  float halo = 0.0f;            ///< weight of the contour colour over the whole mesh (0: none)
  float pad_ = 0.0f;
};

struct MeshBatch {
  MeshKind kind = MeshKind::sphere;
  std::vector<MeshInstance> instances;
  /// Small on screen: drawn with the coarse unit mesh (a fraction of the triangles), except the
  /// instances `fine` marks.
  bool coarse = false;
  /// Level of detail per instance, parallel to `instances` when not empty: 1 draws the instance with the
  /// fine unit mesh although the batch is coarse (the few near the camera). Empty: `coarse` for all.
  std::vector<std::uint8_t> fine;
  /// Every instance tiny on screen (a coarse batch without `fine` marks): the tiny unit mesh, half the
  /// coarse one's triangles, for all.
  bool tiny = false;
  /// For picking (not uploaded): the global nucleotide index each instance belongs to, parallel to
  /// `instances`; missing entries or -1: none.
  std::vector<std::int32_t> nucleotides;
};

/// One opaque layer: drawn into its own G-buffer, post-processed (normal smoothing, shading, AO,
/// halo) and composited over the layers before it with `opacity` (cross-fades of transitions).
struct DrawLayer {
  float opacity = 1.0f;
  std::vector<SphereInstance> spheres;
  std::vector<ChainParams> chains;
  std::vector<Rgba8> inside_colours;   ///< per chain entry (identity colour)
  std::vector<Rgba8> contour_colours;  ///< per chain entry (status colour)
  /// For picking (not uploaded): the global nucleotide index each colour entry stands for, parallel to
  /// `inside_colours` (the entry a sphere's pixel shows, chosen by c, names the nucleotide drawn there);
  /// missing entries or -1: none (the Progress Bar).
  std::vector<std::int32_t> colour_nucleotides;
  std::vector<MeshBatch> meshes;
  /// Sequential scheme (Progress Bar): u in [0, e.x) correct, [e.x, e.y) single, [e.y, e.z)
  /// unbonded, [e.z, 1] incorrect.
  glm::vec4 sequential_edges{1.0f};
  /// Colours of the four parts of the sequential scheme (colours.hpp: sequential_colours).
  std::array<glm::vec3, 4> sequential_colours{};
  /// Contour (status) band on each side of a tube or sphere, as a fraction of its radius: the band
  /// follows the tube's on-screen width at any zoom and the inside (identity) colour keeps 1 - band of
  /// it (at most kMaxHaloBand, so at least 40 %). 0: no band.
  float halo_band = 0.0f;
  /// Depth scale (world units) of the normal filter: neighbours this much farther away weigh little.
  float halo_depth_threshold = 1.0f;
  /// World radius of the screen-space ambient occlusion.
  float ao_radius = 2.0f;
};

/// Everything drawn for one image: plain data built by the pure representation code.
struct DrawList {
  View view;
  glm::vec3 background{1.0f};
  std::vector<DrawLayer> layers;
};

}  // namespace synopset::renderer
