#pragma once
// Selections (issue 22 item 2): sets of nucleotides as runs of consecutive indices, and what a `select`
// message makes of one. Pure.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "synopset/protocol/messages.hpp"

namespace synopset::playback {

/// A set of global nucleotide indices as runs [from, to): ascending, disjoint and not touching (the
/// canonical form, so that equal sets are equal vectors).
using NucleotideRuns = std::vector<protocol::NucleotideRange>;

/// The canonical runs of `indices` (any order, repeats allowed).
NucleotideRuns runs_of(std::vector<std::int64_t> indices);
/// The canonical form of any runs (unordered, overlapping, touching or empty ones).
NucleotideRuns canonical(NucleotideRuns runs);
/// Union and difference of canonical runs; the results are canonical.
NucleotideRuns unite(const NucleotideRuns& a, const NucleotideRuns& b);
NucleotideRuns subtract(const NucleotideRuns& a, const NucleotideRuns& b);
/// How many nucleotides the runs hold.
std::int64_t count(const NucleotideRuns& runs);
/// True when every nucleotide of `part` is in `set` (both canonical).
bool contains(const NucleotideRuns& set, const NucleotideRuns& part);

/// The topology as selections see it: the nucleotide count, and per strand (index = 1-based id - 1)
/// the canonical runs of its nucleotides.
struct StrandMap {
  std::int64_t nucleotides = 0;
  std::vector<NucleotideRuns> strands;
};

/// A `select` applied to a selection: the new selection, or the error that refuses it (the selection
/// then stays as it was).
struct SelectOutcome {
  NucleotideRuns runs;
  std::optional<protocol::Error> error;
};
/// Applies `select` to `current` (canonical): `bad_selection` names the first strand id or nucleotide
/// index `map` does not have; `selection_too_large` when the result has more than `max_runs` runs.
SelectOutcome apply_select(const NucleotideRuns& current, const protocol::Select& select,
                           const StrandMap& map, std::size_t max_runs);

/// The ids of the strands whose every nucleotide is in `runs`, ascending.
std::vector<int> whole_strands(const NucleotideRuns& runs, const StrandMap& map);

}  // namespace synopset::playback
