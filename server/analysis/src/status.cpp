#include "synopset/analysis/status.hpp"

namespace synopset::analysis {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::correct:
      return "correct";
    case Status::incorrect:
      return "incorrect";
    case Status::unbonded:
      return "unbonded";
    case Status::single:
      return "single";
    case Status::single_bonded:
      return "single_bonded";
  }
  return "single";
}

int synopframe_code(Status status) {
  switch (status) {
    case Status::correct:
      return 2;
    case Status::incorrect:
      return -2;
    case Status::single_bonded:
      return -1;
    case Status::single:
      return 1;
    case Status::unbonded:
      return 0;
  }
  return 0;
}

DesignPairCounts count_design_pairs(const Design& design, const std::vector<Pair>& pairs) {
  DesignPairCounts out;
  const auto n = static_cast<std::int32_t>(design.partner.size());
  for (const Pair& p : pairs) {
    const std::int32_t designed = p.i < n ? design.partner[p.i] : -1;
    if (designed <= p.i) continue;  // i has no design partner, or is the higher member of its pair
    ++out.total;
    ++(designed == p.j ? out.correct : out.incorrect);
  }
  return out;
}

void lowest_energy_partners_into(std::size_t nucleotides, const std::vector<Pair>& pairs,
                                 std::vector<std::int32_t>& out) {
  out.assign(nucleotides, -1);
  // Pairs are visited in list order; a strictly lower energy replaces (ties keep the first).
  thread_local std::vector<double> best;
  best.assign(nucleotides, 0.0);
  for (const Pair& p : pairs) {
    if (out[p.i] < 0 || p.energy < best[p.i]) {
      out[p.i] = p.j;
      best[p.i] = p.energy;
    }
    if (out[p.j] < 0 || p.energy < best[p.j]) {
      out[p.j] = p.i;
      best[p.j] = p.energy;
    }
  }
}

void compute_status_into(const trajectory::Topology& topology, const Design& design,
                         const std::vector<Pair>& pairs, std::vector<Status>& out,
                         std::vector<std::int32_t>& partner_scratch) {
  const std::size_t n = topology.size();
  lowest_energy_partners_into(n, pairs, partner_scratch);
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t designed = i < design.partner.size() ? design.partner[i] : -1;
    const std::int32_t actual = partner_scratch[i];
    if (designed >= 0)
      out[i] = actual < 0 ? Status::unbonded : actual == designed ? Status::correct : Status::incorrect;
    else
      out[i] = actual < 0 ? Status::single : Status::single_bonded;
  }
}

std::vector<Status> compute_status(const trajectory::Topology& topology, const Design& design,
                                   const std::vector<Pair>& pairs) {
  std::vector<Status> out;
  std::vector<std::int32_t> scratch;
  compute_status_into(topology, design, pairs, out, scratch);
  return out;
}

void count_strands_into(const trajectory::Topology& topology, const std::vector<Status>& status,
                        const std::vector<Pair>& pairs, StrandCounts& out) {
  const std::size_t s = topology.strand_count();
  out.bonded.assign(s, 0);
  out.correct.assign(s, 0);
  out.inter.assign(s, 0);
  for (std::size_t i = 0; i < status.size(); ++i) {
    const auto st = status[i];
    const auto strand = topology.strand_of[i];
    if (st == Status::correct || st == Status::incorrect || st == Status::single_bonded) ++out.bonded[strand];
    if (st == Status::correct) ++out.correct[strand];
  }
  thread_local std::vector<std::uint8_t> seen;
  seen.assign(topology.size(), 0);
  for (const Pair& p : pairs) {
    if (topology.strand_of[p.i] == topology.strand_of[p.j]) continue;
    for (std::int32_t x : {p.i, p.j})
      if (!seen[x]) {
        seen[x] = 1;
        ++out.inter[topology.strand_of[x]];
      }
  }
}

FrameBonds analyse_frame(const trajectory::Topology& topology, const Design& design,
                         const trajectory::Frame& frame, std::int64_t frame_index,
                         const PairingSettings& settings) {
  FrameBonds out;
  out.frame = frame_index;
  out.step = frame.step;
  out.pairs = find_pairs(topology, frame, settings);
  out.status = compute_status(topology, design, out.pairs);
  count_strands_into(topology, out.status, out.pairs, out.strands);
  return out;
}

}  // namespace synopset::analysis
