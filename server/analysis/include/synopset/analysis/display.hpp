#pragma once
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/analysis/model.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/topology.hpp"

namespace synopset::analysis {

/// How unwrapped positions are put back for display (`--pbc`, SPEC §3).
enum class PbcMode {
  center,  ///< per nucleotide into the box centred on the structure's periodic centre of mass (default)
  box,     ///< per nucleotide into [0, L) like the simulation box
  none,    ///< unchanged (raw / unwrapped coordinates)
};

/// "center", "box", "none".
std::string_view to_string(PbcMode mode);
/// Parses "center" (also "centre"), "box", "none"; nullopt otherwise.
std::optional<PbcMode> parse_pbc_mode(std::string_view text);

/// Periodic centre of mass of points in a box (per axis, the circular mean of x / L), in [0, L).
/// Returns the plain mean for axes where the points give no direction (e.g. spread evenly).
glm::dvec3 periodic_centre(const std::vector<glm::dvec3>& r, const glm::dvec3& box);

/// Shifts each position by whole box lengths for display, in place. center: into
/// [c - L/2, c + L/2) with c = periodic_centre(r, box); box: into [0, L); none: unchanged.
void wrap_for_display(std::vector<glm::dvec3>& r, const glm::dvec3& box, PbcMode mode);

/// The normal distance between consecutive backbone sites is about 0.76; links longer than this are
/// drawn broken (SPEC §3).
inline constexpr double kBreakDistance = 2.5;

/// Break flags: out[i] = 1 when nucleotide i has a 3' neighbour n3[i] and their backbone sites (of
/// `model`) are more than `max_distance` apart in `frame` as given (no minimum image), else 0.
/// Resized to N; allocation-free once sized.
void backbone_breaks_into(const trajectory::Topology& topology, const trajectory::Frame& frame, Model model,
                          std::vector<std::uint8_t>& out, double max_distance = kBreakDistance);

/// Makes a1 unit length and a3 a unit vector orthogonal to it (Gram-Schmidt); leaves degenerate input
/// (zero vectors, a3 parallel to a1) as close as possible to unit vectors.
void orthonormalise(glm::dvec3& a1, glm::dvec3& a3);

/// Sub-frame interpolation at weight t in [0, 1] between two frames in the same images (unwrapped):
/// r linear, a1 and a3 linear then normalised and re-orthonormalised; step and box from `a` when
/// t < 0.5, else from `b`. out is resized; it may not alias a or b.
void interpolate_frames_into(const trajectory::Frame& a, const trajectory::Frame& b, double t,
                             trajectory::Frame& out);

}  // namespace synopset::analysis
