#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "synopset/analysis/bond_counts.hpp"

namespace synopset::analysis {

/// What happened (SPEC §3 "Events").
enum class EventKind {
  bond_change,       ///< a strand's bonded count changed sharply (value: signed change)
  detached,          ///< a strand lost its last pair with another strand (stays so for `detach_hold`)
  design_reached,    ///< first frame where all designed nucleotides of a strand are correct (not frame 0)
  correct_fraction,  ///< the structure's correct fraction crossed 25/50/75/100 % (value: +level rising,
                     ///< -level falling)
};

/// "bond_change", "detached", "design_reached", "correct_fraction".
std::string_view to_string(EventKind kind);

/// One event. Strand is the 0-based strand index, -1 for whole-structure events.
struct Event {
  std::int64_t frame = 0;  ///< 0-based frame index
  EventKind kind = EventKind::bond_change;
  std::int32_t strand = -1;
  double value = 0.0;  ///< kind-specific, see EventKind
  std::string text;    ///< human-readable, strands named by their 1-based id ("strand 3 detached")
};

/// Thresholds of the detectors. The defaults suit trajectories of a few hundred frames and more.
struct EventSettings {
  /// bond_change: |bonded(f) - bonded(f - window)| >= max(min_change_nucleotides, min_change_fraction *
  /// length)
  std::size_t window = 10;
  double min_change_fraction = 0.25;
  std::uint32_t min_change_nucleotides = 4;
  /// detached: the strand must stay without inter-strand pairs this many frames (or to the end).
  std::size_t detach_hold = 10;
  /// correct_fraction: after crossing a level, a crossing back must go this far past it (fraction).
  double fraction_hysteresis = 0.02;
};

/// All events of a table, sorted by frame (then kind, then strand). A sharp change spanning several
/// frames yields one event, at the frame of its largest single-frame step; crossings are reported in both
/// directions ("rose above 50 %" / "fell below 50 %").
std::vector<Event> find_events(const BondCounts& counts, const EventSettings& settings = {});

}  // namespace synopset::analysis
