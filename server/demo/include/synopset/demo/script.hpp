#pragma once
#include <cstdint>
#include <vector>

#include "synopset/demo/tile.hpp"

namespace synopset::demo {

enum class Kind { kAssembly, kDisassembly };

/// The scripted process: every staple attaches (assembly) or detaches (disassembly) one domain after the
/// other at times drawn from the seed; a dangling domain peels away from the tile, a free staple drifts
/// off; thermal noise on every coordinate. Deterministic: frame(f) depends only on (tile, frames, kind,
/// seed, f), so frames can be made in any order on any thread.
class Script {
 public:
  Script(const Tile& tile, std::size_t frames, Kind kind, std::uint64_t seed);

  /// Box edge length (cubic box), oxDNA units.
  double box() const { return box_; }
  /// Nucleotides of frame f, in topology order, in box coordinates (the tile near the box centre).
  /// `attached_fraction` gets the fraction of staple domains bound in this frame.
  void frame(std::size_t f, std::vector<Nucleotide>& out, double& attached_fraction) const;
  /// Whether staple domain `domain` (0 or 1) of staple strand `strand` (>= 1) is bound at frame f.
  bool attached(std::int32_t strand, int domain, std::size_t f) const;
  std::uint64_t seed() const { return seed_; }

 private:
  // How long domain d of strand s has been (disassembly) or will stay (assembly) unbound at frame f;
  // negative while bound.
  double unbound_for(std::int32_t strand, int domain, std::size_t f) const;
  const Tile& tile_;
  std::size_t frames_;
  Kind kind_;
  std::uint64_t seed_;
  double box_, ramp_;
  std::vector<double> times_;   // 2 per strand: when each domain binds or unbinds (frames)
  std::vector<double> phases_;  // 2 per strand: drift phases
};

}  // namespace synopset::demo
