#pragma once
// Helpers shared by the level 1-4 representations (private).
#include <functional>
#include <vector>

#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer::detail {

/// View depth of the target plane (the front camera looks at the origin).
float plane_depth(const View& view);
/// Strand indices in heatbar order (Scene::strand_order when valid, else topology order).
std::vector<int> heatbar_order(const Scene& scene);
/// One point per nucleotide along straight segments between the layout points (nucleotides evenly
/// spaced between consecutive points; clamped before the first and after the last point), each
/// mapped by `map`. Empty when the layout has no point for the strand.
std::vector<glm::vec3> polyline_points(const StrandLayout& layout, int nucleotides,
                                       const std::function<glm::vec3(glm::vec3)>& map);
/// Appends one Ballchain layer with the heatbar colouring of every strand chain (contour band
/// kTubeHaloBand).
void add_heatbar_layer(const Scene& scene, const View& view, const std::vector<StrandChain>& chains,
                       float shade3d, DrawList& out);
/// The Progress Bar of the selected nucleotides alone (kSelectionBarOffset below the whole), as one
/// more layer of `opacity`; nothing without a selection.
void append_selection_bar(const Scene& scene, const View& view, float opacity, DrawList& out);
/// Pixel diameter of heatbars for a screen of this height.
float heatbar_diameter_px(int height);

}  // namespace synopset::renderer::detail
