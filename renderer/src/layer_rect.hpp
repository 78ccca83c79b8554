#pragma once
// The part of the image a draw layer can cover: post-processing runs only there (llvmpipe's passes cost
// per pixel they cover).
#include <glm/vec4.hpp>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// Output-pixel rectangle (x0, y0, x1, y1) that the layer's spheres and meshes can cover, expanded by
/// `margin` pixels; the whole image when one of them reaches the near plane; empty for an empty layer.
glm::ivec4 layer_rect(const DrawLayer& layer, const View& view, float margin);

}  // namespace synopset::renderer
