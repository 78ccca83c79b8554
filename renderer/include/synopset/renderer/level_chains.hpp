#pragma once
#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/ballchain.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// A strand's centre line with one point per nucleotide (5'->3', c = index), in world units. Every
/// level 1-5 can produce one per strand, so transitions interpolate point by point (SPEC §4).
struct StrandChain {
  std::vector<glm::vec3> points;  ///< one per nucleotide of the strand
  float radius = 1.0f;            ///< world units
  bool smooth = false;
};

/// Progress Bar (level 1): the whole bar as one chain over all nucleotides (strands end to end in
/// heatbar order), centred on screen at the view's target plane; drawn with square ends, its centre
/// line spans progress_bar_length_px(view) whole pixels. `view` must be the front view. With
/// `offset_diameters`, the bar lies that many bar diameters above (> 0) or below the centre.
StrandChain progress_bar_chain(const Scene& scene, const View& view, float offset_diameters = 0.0f);
/// Where the selection's own bar lies at level 1 (issue 22): this many bar diameters from the whole
/// bar's centre line (below it).
inline constexpr float kSelectionBarOffset = -1.6f;
/// The Progress Bar's diameter in pixels for a view `height` pixels high.
float progress_bar_diameter_px(int height);
/// Length of the Progress Bar in whole pixels (84 % of the width).
int progress_bar_length_px(const View& view);
/// Pixel columns of the Progress Bar's parts, in bar order (correct, single, unbonded, incorrect),
/// for status counts in that order and a bar `width` pixels long: every non-zero count gets
/// max(2, round(k / N * width)) columns, the parts above that minimum pay for the minimums (largest
/// remainder), and the columns add up to `width`. With fewer than 2 columns per non-zero part, or no
/// nucleotides (all columns grey), plain largest-remainder rounding.
std::array<int, 4> bar_columns(const std::array<int, 4>& counts, int width);
/// Heatbar Array (level 2): one straight bar per strand (index = Scene::strands), placed in a 2D grid
/// in Scene::strand_order, by inverse projection onto the target plane.
std::vector<StrandChain> heatbar_chains(const Scene& scene, const View& view);
/// Schematic-2D (level 3): the 2D layout fitted into the viewport and inverse-projected onto the
/// target plane, so each layout point lands exactly on its pixel.
std::vector<StrandChain> schematic2d_chains(const Scene& scene, const View& view);
/// Schematic-3D (level 4): the 3D layout in world units.
std::vector<StrandChain> schematic3d_chains(const Scene& scene, const View& view);

/// Heatbar colouring of strand s: inside = identity colour, contour = status per nucleotide in the
/// scene's palette.
void heatbar_colours(const Scene& scene, int s, std::vector<Rgba8>& inside, std::vector<Rgba8>& contour);
/// Status counts in SPEC order (correct, incorrect, unbonded, single, single_bonded).
std::array<int, 5> status_counts(const Scene& scene);
/// Sequential progress-bar edges (fractions of the bar) from the counts (single_bonded counts as
/// incorrect), on whole pixel columns of a bar `length_px` long (bar_columns).
glm::vec4 sequential_edges(const Scene& scene, int length_px);
/// The same for any status counts (status_counts' order).
glm::vec4 sequential_edges(const std::array<int, 5>& counts, int length_px);

/// Makes a Ballchain input from a strand chain and colours.
ChainSpec chain_spec(const StrandChain& chain, std::vector<Rgba8> inside, std::vector<Rgba8> contour,
                     float shade3d, float sequential_mix);

}  // namespace synopset::renderer
