#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// Links between consecutive backbone sites longer than this are drawn broken (SPEC §3; normal ~0.76).
inline constexpr float kSnakeBreakDistance = 2.5f;
/// Precise Snakes tube radius, world (oxDNA) units.
inline constexpr float kSnakeRadius = 0.3f;

/// Backbone sites per nucleotide in display coordinates: Scene::backbone when given, else derived
/// from positions and a1/a3 with oxDNA2's offsets (r - 0.34 a1 + 0.3408 a2, a2 = a3 x a1), else the
/// positions themselves.
std::vector<glm::vec3> backbone_sites(const Scene& scene);

/// Level 5 geometry per strand (index = Scene::strands): one point per nucleotide, 5' -> 3', through
/// backbone_sites() (time-smoothed by the caller); circular strands not closed here (see snake_pieces).
std::vector<StrandChain> snake_chains(const Scene& scene);

/// A run of a strand between breaks: nucleotides [first, first + points.size()) of the strand.
struct SnakePiece {
  int strand = 0;
  int first = 0;  ///< index within the strand of points[0]
  StrandChain chain;
};
/// Cuts strand chains wherever consecutive points are more than `max_link` apart (periodic crossings);
/// a circular strand whose ends are close is closed by repeating its first point.
std::vector<SnakePiece> snake_pieces(const Scene& scene, const std::vector<StrandChain>& chains,
                                     float max_link = kSnakeBreakDistance);

}  // namespace synopset::renderer
