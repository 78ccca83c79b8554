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
