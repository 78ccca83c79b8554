#pragma once
// The selection and the status filter (issue 22 item 2): which nucleotides are drawn faded, and the
// fading of a draw list (private; dispatch.cpp fades every level and transition, the Progress Bar
// draws the selection's own bar).
#include <array>
#include <cstdint>
#include <vector>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer::detail {

/// True when `status` passes the scene's status filter (always without one); single_bonded passes
/// with incorrect.
bool status_shown(const Scene& scene, Status status);
/// True when some nucleotide is selected.
bool has_selection(const Scene& scene);
/// Per nucleotide 1 = drawn faded: outside the selection (when there is one) or of a status outside
/// the filter (when there is one). Empty when nothing is faded.
std::vector<std::uint8_t> faded_nucleotides(const Scene& scene);
/// Fades every colour entry and mesh instance of `list` that stands for a faded nucleotide
/// (faded_colour toward list.background, alpha kept); whatever names no nucleotide stays as it is.
void fade_draw_list(const std::vector<std::uint8_t>& faded, DrawList& list);
/// Status counts (status_counts' order) of the selected nucleotides only.
std::array<int, 5> selected_status_counts(const Scene& scene);

}  // namespace synopset::renderer::detail
