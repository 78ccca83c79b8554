#pragma once
// The representations of levels 1-4 (private; dispatch.cpp maps levels to them).
#include "representation.hpp"

namespace synopset::renderer::detail {

const Representation& progress_bar_representation();
const Representation& heatbar_array_representation();
const Representation& schematic2d_representation();
const Representation& schematic3d_representation();

}  // namespace synopset::renderer::detail
