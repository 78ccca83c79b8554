#include "synopset/analysis/occupancy.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "synopset/analysis/status.hpp"

namespace synopset::analysis {

Occupancy occupancy(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                    const Design& design, const PairingSettings& settings, std::size_t from, std::size_t to) {
  if (from >= to || to > store.frame_count())
    throw std::out_of_range("occupancy: frames [" + std::to_string(from) + ", " + std::to_string(to) +
                            ") are empty or beyond the " + std::to_string(store.frame_count()) + " frames");
  const std::size_t n = topology.size();
  std::vector<std::uint32_t> correct(n, 0), bonded(n, 0);
  PairFinder finder(topology, settings);
  trajectory::Frame frame;
  std::vector<Pair> pairs;
  std::vector<Status> status;
  std::vector<std::int32_t> scratch;
  for (std::size_t k = from; k < to; ++k) {
    store.read_frame(k, frame);
    finder.find_into(frame, pairs);
    compute_status_into(topology, design, pairs, status, scratch);
    for (std::size_t i = 0; i < n; ++i) {
      correct[i] += status[i] == Status::correct;
      bonded[i] += status[i] == Status::correct || status[i] == Status::incorrect ||
                   status[i] == Status::single_bonded;
    }
  }
  const double frames = static_cast<double>(to - from);
  Occupancy out;
  out.correct.resize(n);
  out.bonded.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.correct[i] = correct[i] / frames;
    out.bonded[i] = bonded[i] / frames;
  }
  return out;
}

}  // namespace synopset::analysis
