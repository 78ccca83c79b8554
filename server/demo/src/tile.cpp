#include "synopset/demo/tile.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

namespace synopset::demo {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Centre of mass to the helix axis along -a1: the base (H-bond) site r + 0.4 a1 then sits 0.2 from the
// axis, so paired sites are 0.4 apart and face each other (oxDNA's ideal duplex, as its generators
// build it).
constexpr double kCentreToAxis = 0.6;

char complement(char b) {
  switch (b) {
    case 'A':
      return 'T';
    case 'T':
      return 'A';
    case 'G':
      return 'C';
    default:
      return 'G';
  }
}

// Helices h and columns c so that 32 * h * c ~ n and the tile is about square (c ~ 0.4 h).
std::pair<int, int> tile_shape(std::size_t n) {
  const double m = std::max(1.0, static_cast<double>(n) / (2.0 * Tile::kDomain));
  int h = std::max(2, 2 * static_cast<int>(std::lround(std::sqrt(m / 0.4) / 2.0)));
  int c = std::max(1, static_cast<int>(std::lround(m / h)));
  return {h, c};
}

}  // namespace

Tile::Tile(std::size_t target_nucleotides) {
  const auto [h, c] = tile_shape(target_nucleotides);
  helices_ = h;
  helix_bp_ = c * kDomain;
  std::vector<Site> scaffold;
  for (int hx = 0; hx < helices_; ++hx)
    for (int k = 0; k < helix_bp_; ++k) {
      const int dir = hx % 2 == 0 ? 1 : -1;
      scaffold.push_back({hx, dir > 0 ? k : helix_bp_ - 1 - k, dir});
    }
  add_strand(scaffold);
  // Staples run opposite to the scaffold: on an even helix (scaffold +x) a staple runs -x over its
  // column, crosses over to the odd helix above and runs back +x.
  for (int hx = 0; hx + 1 < helices_; hx += 2)
    for (int col = 0; col < c; ++col) {
      std::vector<Site> staple;
      const int lo = col * kDomain, hi = lo + kDomain - 1;
      for (int b = hi; b >= lo; --b) staple.push_back({hx, b, -1});
      for (int b = lo; b <= hi; ++b) staple.push_back({hx + 1, b, 1});
      add_strand(staple);
    }
  // Geometry, sequence and partners from each nucleotide's site.
  std::map<std::tuple<int, int, int>, std::int32_t> at;
  const double twist = kTwistDeg * kPi / 180.0;
  std::uint64_t x = 0x2545f4914f6cdd1dull;
  for (std::size_t i = 0; i < sites_.size(); ++i) {
    const Site& s = sites_[i];
    // Each helix starts at its own phase so that neighbouring helices do not look identical.
    const double phi = s.bp * twist + 1.1 * s.helix;
    const glm::dvec3 u{0.0, std::cos(phi), std::sin(phi)};
    Nucleotide nt;
    nt.a1 = -static_cast<double>(s.dir) * u;
    nt.a3 = {static_cast<double>(s.dir), 0.0, 0.0};
    nt.r = axis_point(s.helix, s.bp) - kCentreToAxis * nt.a1;
    design_[i] = nt;
    at[{s.helix, s.bp, s.dir}] = static_cast<std::int32_t>(i);
    if (strand_of_[i] == 0) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      bases_[i] = "ACGT"[x & 3];
    }
  }
  for (std::size_t i = 0; i < sites_.size(); ++i) {
    const Site& s = sites_[i];
    auto it = at.find({s.helix, s.bp, -s.dir});
    partner_[i] = it == at.end() ? -1 : it->second;
  }
  for (std::size_t i = 0; i < sites_.size(); ++i)
    if (strand_of_[i] != 0 && partner_[i] >= 0)
      bases_[i] = complement(bases_[static_cast<std::size_t>(partner_[i])]);
  for (const auto& nt : design_) radius_ = std::max(radius_, glm::length(nt.r));
}

glm::dvec3 Tile::axis_point(int h, int bp) const {
  return {(bp - 0.5 * (helix_bp_ - 1)) * kRise, (h - 0.5 * (helices_ - 1)) * kHelixSpacing, 0.0};
}

void Tile::add_strand(const std::vector<Site>& path) {
  const auto first = static_cast<std::int32_t>(sites_.size());
  const auto strand = static_cast<std::int32_t>(strands_.size());
  strands_.push_back({first, static_cast<std::int32_t>(path.size())});
  for (const Site& s : path) {
    sites_.push_back(s);
    strand_of_.push_back(strand);
    partner_.push_back(-1);
    bases_.push_back('A');
    design_.push_back({});
  }
}

}  // namespace synopset::demo
