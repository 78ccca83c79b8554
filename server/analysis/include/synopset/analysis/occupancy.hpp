#pragma once
// Occupancy over a range of frames (issue 22 item 4): per nucleotide, how many frames it is correct,
// incorrect and bonded, and its most frequent wrong partner. The SynopBond table answers any range from
// its per-nucleotide store (SynopBondTable::occupancy); the functions here read frames themselves.
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/parallel/thread_budget.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::analysis {

/// Per nucleotide, frames of [from, to) in each state. Every bonded nucleotide is correct or incorrect
/// (its lowest-energy partner is its design partner or not), so bonded = correct + incorrect.
struct OccupancyCounts {
  std::size_t from = 0, to = 0;
  std::vector<std::uint32_t> correct;    ///< Status::correct
  std::vector<std::uint32_t> incorrect;  ///< Status::incorrect or Status::single_bonded
  std::size_t frames_read = 0;           ///< frames read from the trajectory to answer
};

/// Fractions of the frames of [from, to), each in [0, 1], per nucleotide.
struct Occupancy {
  std::size_t from = 0, to = 0;
  std::vector<double> correct;    ///< bonded to its design partner
  std::vector<double> incorrect;  ///< bonded, not (only) to its design partner: incorrect or single_bonded
  std::vector<double> bonded;     ///< in at least one pair
  /// Most frequent wrong partner (see WrongPartners), -1 when none; empty when not asked for.
  std::vector<std::int32_t> wrong_partner;
};

/// Adds one frame's statuses to the counts (correct / incorrect per nucleotide; sizes must match).
void add_occupancy(const std::vector<Status>& status, std::uint32_t* correct, std::uint32_t* incorrect);

/// Counts of how often each nucleotide is incorrect with each partner: in a frame where its status is
/// incorrect or single_bonded, its partner is the one its status names (the lowest-energy one).
class WrongPartners {
 public:
  explicit WrongPartners(std::size_t nucleotides) : counts_(nucleotides) {}
  /// Adds one frame: `status` and `partner` (the lowest-energy partners, compute_status_into's scratch).
  void add(const std::vector<Status>& status, const std::vector<std::int32_t>& partner);
  /// Adds another counter's frames.
  void merge(const WrongPartners& other);
  /// Per nucleotide the partner counted most often (the lowest index among equals), -1 when none.
  std::vector<std::int32_t> most_frequent() const;

 private:
  std::vector<std::unordered_map<std::int32_t, std::uint32_t>> counts_;
};

/// Reads frames [from, to) of `store` (from < to <= frame count) and counts their statuses, in chunks on
/// the budget's workers (on a worker of it, the caller works too). With `wrong` set, also adds every
/// frame to it. Throws trajectory::ParseError for a frame that cannot be read and std::out_of_range for
/// an empty or out-of-range [from, to).
OccupancyCounts count_occupancy(const trajectory::TrajectoryStore& store,
                                const trajectory::Topology& topology, const Design& design,
                                const PairingSettings& settings, std::size_t from, std::size_t to,
                                parallel::ThreadBudget& budget, WrongPartners* wrong = nullptr);

/// The counts as fractions of their frames (wrong_partner left empty).
Occupancy occupancy_fractions(const OccupancyCounts& counts);

/// The one JSON form (REST `/occupancy`, `bonds --occupancy`): `{"from", "to", "correct", "incorrect",
/// "bonded"[, "wrong_partner"][, "meta"]}`; `meta`, when not empty, is JSON text written as is. Numbers
/// in their shortest exact form.
void write_occupancy_json(const Occupancy& o, std::ostream& out, std::string_view meta = {});
/// CSV: `nucleotide,correct,incorrect,bonded[,wrong_partner]`, one row per nucleotide (0-based index).
void write_occupancy_csv(const Occupancy& o, std::ostream& out);
/// oxView's overlay: `{"occupancy": [correct fraction per nucleotide]}` and nothing else.
void write_occupancy_overlay(const Occupancy& o, std::ostream& out);

}  // namespace synopset::analysis
