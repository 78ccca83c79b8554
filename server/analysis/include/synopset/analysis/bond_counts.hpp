#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace synopset::analysis {

/// A plain per-frame, per-strand table of counts (row-major: frame f, strand s at f * strands + s).
/// What events are computed from; SynopBondTable::snapshot() fills one, tests construct their own.
struct BondCounts {
  std::size_t strands = 0;
  std::vector<std::uint32_t> strand_lengths;  ///< nucleotides per strand
  std::vector<std::uint32_t> designed;        ///< nucleotides per strand with a design partner
  std::vector<std::int64_t> steps;            ///< per frame; its size is the frame count
  std::vector<std::uint32_t> bonded;          ///< frames x strands
  std::vector<std::uint32_t> correct;         ///< frames x strands
  std::vector<std::uint32_t> inter;           ///< frames x strands: bonded to another strand

  std::size_t frames() const { return steps.size(); }
  std::uint32_t bonded_at(std::size_t f, std::size_t s) const { return bonded[f * strands + s]; }
  std::uint32_t correct_at(std::size_t f, std::size_t s) const { return correct[f * strands + s]; }
  std::uint32_t inter_at(std::size_t f, std::size_t s) const { return inter[f * strands + s]; }
  /// Nucleotides with a design partner, over all strands.
  std::uint64_t designed_total() const {
    std::uint64_t n = 0;
    for (auto d : designed) n += d;
    return n;
  }
  /// The structure's correct fraction at frame f: correct nucleotides / designed_total() (0 when nothing
  /// is designed). The one definition that events' correct_fraction crossings and comparison milestones
  /// share.
  double correct_fraction_at(std::size_t f) const {
    const std::uint64_t d = designed_total();
    if (d == 0) return 0.0;
    std::uint64_t c = 0;
    for (std::size_t s = 0; s < strands; ++s) c += correct_at(f, s);
    return static_cast<double>(c) / static_cast<double>(d);
  }
  /// Whether a correct fraction has reached `level` (within 1e-12, so that 3 of 4 reaches 0.75 whatever
  /// the rounding); below it otherwise.
  static bool fraction_reached(double fraction, double level) { return fraction >= level - 1e-12; }
  /// Appends one frame's row (each vector has `strands` entries).
  void push_frame(std::int64_t step, const std::vector<std::uint32_t>& b, const std::vector<std::uint32_t>& c,
                  const std::vector<std::uint32_t>& i) {
    steps.push_back(step);
    bonded.insert(bonded.end(), b.begin(), b.end());
    correct.insert(correct.end(), c.begin(), c.end());
    inter.insert(inter.end(), i.begin(), i.end());
  }
};

}  // namespace synopset::analysis
