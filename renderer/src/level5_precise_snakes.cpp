// Level 5, Precise Snakes (SPEC §4): Ballchain tubes through the time-smoothed backbone sites of each
// strand, broken at periodic crossings; identity colour inside, status contour.
#include "level5_precise_snakes.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "level_common.hpp"
#include "transition_levels.hpp"

namespace synopset::renderer {

std::vector<glm::vec3> backbone_sites(const Scene& scene) {
  if (scene.backbone.size() == scene.positions.size()) return scene.backbone;
  std::vector<glm::vec3> out = scene.positions;
  if (scene.a1.size() != out.size() || scene.a3.size() != out.size()) return out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const glm::vec3 a2 = glm::cross(scene.a3[i], scene.a1[i]);
    out[i] += -0.34f * scene.a1[i] + 0.3408f * a2;
  }
  return out;
}

std::vector<StrandChain> snake_chains(const Scene& scene) {
  const std::vector<glm::vec3> sites = backbone_sites(scene);
  std::vector<StrandChain> chains(scene.strands.size());
  for (std::size_t s = 0; s < scene.strands.size(); ++s) {
    StrandChain& c = chains[s];
    c.radius = kSnakeRadius;
    c.smooth = true;
    for (std::int32_t nt : scene.strands[s].nucleotides) {
      if (nt >= 0 && std::size_t(nt) < sites.size()) c.points.push_back(sites[std::size_t(nt)]);
    }
  }
  return chains;
}

std::vector<SnakePiece> snake_pieces(const Scene& scene, const std::vector<StrandChain>& chains,
                                     float max_link) {
  std::vector<SnakePiece> out;
  const float max2 = max_link * max_link;
  for (std::size_t s = 0; s < chains.size(); ++s) {
    const auto& pts = chains[s].points;
    std::size_t start = 0;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const bool last = j + 1 == pts.size();
      if (!last) {
        const glm::vec3 d = pts[j + 1] - pts[j];
        if (glm::dot(d, d) <= max2) continue;
      }
      SnakePiece piece;
      piece.strand = int(s);
      piece.first = int(start);
      piece.chain.radius = chains[s].radius;
      piece.chain.smooth = chains[s].smooth;
      piece.chain.points.assign(pts.begin() + std::ptrdiff_t(start), pts.begin() + std::ptrdiff_t(j + 1));
      out.push_back(std::move(piece));
      start = j + 1;
    }
    // A whole circular strand closes its loop when its ends are close.
    const bool circular = s < scene.strands.size() && scene.strands[s].circular;
    if (circular && !out.empty() && out.back().strand == int(s) && out.back().first == 0 && pts.size() > 2) {
      const glm::vec3 d = pts.front() - pts.back();
      if (glm::dot(d, d) <= max2) out.back().chain.points.push_back(pts.front());
    }
  }
  return out;
}

namespace detail {

std::vector<std::vector<std::uint8_t>> snake_breaks(const std::vector<StrandChain>& chains) {
  std::vector<std::vector<std::uint8_t>> flags(chains.size());
  const float max2 = kSnakeBreakDistance * kSnakeBreakDistance;
  for (std::size_t s = 0; s < chains.size(); ++s) {
    const auto& p = chains[s].points;
    flags[s].assign(p.size(), 0);
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      const glm::vec3 d = p[j + 1] - p[j];
      flags[s][j] = glm::dot(d, d) > max2 ? 1 : 0;
    }
  }
  return flags;
}

void add_snake_layer(const Scene& scene, const View& view, const std::vector<StrandChain>& chains,
                     const std::vector<std::vector<std::uint8_t>>* break_after, float opacity, DrawList& out,
                     float min_spacing_px) {
  DrawLayer layer;
  layer.opacity = opacity;
  float radius = kSnakeRadius;
  // Cut at the given break flags (the target's, during a morph) or at long links.
  std::vector<SnakePiece> pieces;
  if (break_after == nullptr) {
    pieces = snake_pieces(scene, chains);
  } else {
    for (std::size_t s = 0; s < chains.size(); ++s) {
      const auto& pts = chains[s].points;
      std::size_t start = 0;
      for (std::size_t j = 0; j < pts.size(); ++j) {
        const bool cut = j + 1 == pts.size() ||
                         (s < break_after->size() && j < (*break_after)[s].size() && (*break_after)[s][j]);
        if (!cut) continue;
        SnakePiece piece;
        piece.strand = int(s);
        piece.first = int(start);
        piece.chain = chains[s];
        piece.chain.points.assign(pts.begin() + std::ptrdiff_t(start), pts.begin() + std::ptrdiff_t(j + 1));
        pieces.push_back(std::move(piece));
        start = j + 1;
      }
    }
  }
  // Reserved at once: grown by doubling, these vectors were copied and faulted in again and again (half
  // of the layer's build time at 10^5 nt).
  std::size_t colours = 0, points = 0;
  for (const SnakePiece& piece : pieces) {
    colours += std::max<std::size_t>(scene.strands[std::size_t(piece.strand)].nucleotides.size(), 1);
    points += piece.chain.points.size();
  }
  layer.inside_colours.reserve(colours);
  layer.contour_colours.reserve(colours);
  layer.colour_nucleotides.reserve(colours);
  layer.chains.reserve(pieces.size());
  layer.spheres.reserve(2 * points);
  // The closest spacing counts pixels of the internal resolution (the preset's), where the spheres are
  // drawn: at half resolution far snakes (10^5 nucleotides seen whole) need 40 % fewer spheres.
  const float internal_scale = std::max(quality_settings(scene.quality).resolution_scale, 0.25f);
  for (const SnakePiece& piece : pieces) {
    std::vector<Rgba8> inside, contour;
    heatbar_colours(scene, piece.strand, inside, contour);
    ChainSpec spec = chain_spec(piece.chain, std::move(inside), std::move(contour), 1.0f, 0.0f);
    spec.nucleotides = scene.strands[std::size_t(piece.strand)].nucleotides;
    for (std::size_t i = 0; i < spec.c.size(); ++i) spec.c[i] = float(piece.first) + float(i);
    if (piece.chain.points.size() > 1 && std::size_t(piece.first) + piece.chain.points.size() >
                                             scene.strands[std::size_t(piece.strand)].nucleotides.size()) {
      spec.c.back() = spec.c[spec.c.size() - 2] + 0.5f;  // the closing link of a circular strand
    }
    radius = piece.chain.radius;
    BallchainOptions options;
    options.min_spacing_px = min_spacing_px / internal_scale;
    append_ballchain(spec, view, layer, options);
  }
  layer.halo_band = kTubeHaloBand;
  layer.halo_depth_threshold = 0.5f * radius;
  layer.ao_radius = 2.0f * radius;
  out.layers.push_back(std::move(layer));
}

}  // namespace detail

namespace {

class PreciseSnakes final : public Representation {
 public:
  const char* name() const override { return "precise-snakes"; }
  void build(const Scene& scene, const View& view, DrawList& out) const override {
    detail::add_snake_layer(scene, view, snake_chains(scene), nullptr, 1.0f, out);
  }
};

}  // namespace

const Representation& detail::precise_snakes_representation() {
  static const PreciseSnakes rep;
  return rep;
}

}  // namespace synopset::renderer
