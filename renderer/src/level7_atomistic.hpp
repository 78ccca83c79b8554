#pragma once
#include <cstddef>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/renderer/view.hpp"

namespace synopset::renderer {

/// How much of the strand colour is blended into the element colour of an atom.
inline constexpr float kAtomStrandBlend = 0.35f;

/// Appends one impostor sphere per template atom of every nucleotide (Bondi radii, placed from the
/// nucleotide's position and frame), one chain per strand whose colours are the atoms' blended
/// element/strand colours inside and the nucleotide's status colour as the halo. Culls spheres outside
/// the view. Returns the number of spheres appended.
std::size_t append_atoms(const Scene& scene, const View& view, DrawLayer& layer);

}  // namespace synopset::renderer
