#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/layout.hpp"

namespace synopset::renderer {

/// A nucleotide's bonding status (mirrors the analysis statuses, SPEC §3).
enum class Status : std::uint8_t { correct = 0, incorrect = 1, unbonded = 2, single = 3, single_bonded = 4 };
/// The bit of a status in Scene::status_filter.
constexpr std::uint8_t status_bit(Status s) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(s));
}

/// Which status colours are drawn (colours.hpp): `standard` ("default": green, light green, grey,
/// red) or the colour-blind-safe `cvd` palette.
enum class Palette : std::uint8_t { standard, cvd };

/// Base type codes as oxDNA numbers them (A = 0, G = 1, C = 2, T/U = 3); anything else is `other`.
enum class Base : std::uint8_t { A = 0, G = 1, C = 2, T = 3, other = 4 };

/// One strand to draw. `nucleotides` holds global nucleotide indices from the 5' end to the 3' end
/// (the drawing order: heatbars run 5'->3' left to right, the head is the 5' end).
struct SceneStrand {
  int id = 0;                             ///< 1-based strand id, as in the topology file
  std::vector<std::int32_t> nucleotides;  ///< global indices, 5' -> 3'
  bool circular = false;
  glm::vec3 colour{0.5f};  ///< identity colour, sRGB in [0, 1] (colours.hpp: strand_colour)
};

/// Quality presets (SPEC §6): `interactive` lowers the internal resolution and the AO sample count.
enum class Quality : std::uint8_t { interactive, full };

/// What a preset means in numbers.
struct QualitySettings {
  int ao_samples = 16;            ///< screen-space AO samples per pixel (0 disables AO)
  float resolution_scale = 1.0f;  ///< internal render size / output size, in (0, 1]
  int smoothing_radius_px = 2;    ///< trilateral normal filter half-width at internal resolution (0: off)
};

/// The numbers behind a preset.
QualitySettings quality_settings(Quality q);

/// Orbit camera state in world (oxDNA) units. The view looks from
/// target + distance * (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw)) towards target, +y up.
/// Levels 1-3 ignore it and use the fixed front camera (see view.hpp). Auto-camera logic (SPEC §4)
/// lives outside the renderer's core (camera_auto.hpp) and writes into this struct.
struct Camera {
  glm::vec3 target{0.0f};
  float distance = 60.0f;   ///< eye-to-target distance, > 0
  float yaw = 0.0f;         ///< radians, about +y
  float pitch = 0.0f;       ///< radians, clamped to (-pi/2, pi/2)
  float fov_y_deg = 30.0f;  ///< vertical field of view
  bool auto_camera = true;  ///< informational for the renderer: the caller already applied it
};

/// Everything one image depends on. Plain data, filled by the caller (server or CLI); the renderer
/// never keeps references to it beyond a render() call. Per-nucleotide arrays are indexed by global
/// nucleotide index and must all have the same size N (a1, a3, base, backbone may be empty when the
/// level does not use them).
struct Scene {
  std::vector<SceneStrand> strands;
  /// Display positions (centre of mass) per nucleotide, float, already re-centred/wrapped by the caller.
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> a1;  ///< backbone -> base unit vector per nucleotide
  std::vector<glm::vec3> a3;  ///< base normal per nucleotide
  /// Backbone sites per nucleotide in display coordinates (levels 5-7); empty: derived from positions.
  /// Every layer of a level is drawn from these positions: the caller time-smooths them where the level
  /// asks for it (Precise Snakes and its transitions, SPEC §3), so the snakes and the nucleotides growing
  /// out of them (5 -> 6) stay co-located.
  std::vector<glm::vec3> backbone;
  std::vector<Status> status;  ///< per nucleotide
  std::vector<Base> base;      ///< per nucleotide
  /// Schematic layouts per strand (index = position in `strands`). layout2d is normalised (SPEC §2,
  /// mapped to the viewport by the renderer); layout3d is already in world units (see layout.hpp:
  /// layout3d_to_world / auto_layout3d). Either may be empty: levels 3/4 then fall back to the other or
  /// to a straight bar.
  Layout layout2d;
  Layout layout3d;
  /// Heatbar grid order: indices into `strands`; empty means topology order.
  std::vector<int> strand_order;
  /// Bounding radius of the design structure in world units (frames the fixed front camera of levels
  /// 1-3 and scales the 3D layout); <= 0: computed from `positions`.
  float structure_radius = 0.0f;
  Camera camera;
  float level = 1.0f;  ///< continuous level in [1, 7] (SPEC §4)
  Quality quality = Quality::full;
  int width = 1280;  ///< output image size in pixels
  int height = 720;
  glm::vec3 background{1.0f};           ///< clear colour (colours.hpp: kRendererBackground)
  Palette palette = Palette::standard;  ///< status colours at every level
  /// The selection (issue 22): per nucleotide 1 = selected, drawn as usual; every other nucleotide is
  /// drawn faded (colours.hpp: faded_colour), at every level and transition. The Progress Bar adds the
  /// selection's own bar beside the whole. Empty (or nothing set): no selection, nothing faded by it.
  std::vector<std::uint8_t> selected;
  /// The status filter: status_bit(s) set = nucleotides of status s are drawn as usual, the others
  /// faded; 0: no filter. `incorrect` passes single_bonded too (drawn as incorrect).
  std::uint8_t status_filter = 0;

  std::size_t size() const { return positions.size(); }
};

}  // namespace synopset::renderer
