// Stream: what the dataset says at a tick, and the messages built from its live data.
#include <algorithm>

#include "stream.hpp"

namespace synopset::net {
namespace {

protocol::Progress progress_message(const DatasetProgress& p) {
  protocol::Progress msg;
  // While the index is built (also after ready, while the rest of a large file is indexed): its bytes.
  if (p.indexing) {
    msg.stage = protocol::Stage::index;
    msg.done = static_cast<double>(p.index_bytes);
    msg.total = static_cast<double>(p.file_bytes);
    msg.per_second = p.index_per_second;
    msg.eta_s = p.index_eta_s;
  } else {
    msg.stage = protocol::Stage::bonds;
    msg.done = static_cast<double>(p.bonds.done);
    msg.total = static_cast<double>(p.bonds.total);
    msg.per_second = p.bonds.frames_per_second;
    msg.eta_s = p.bonds.eta_s;
  }
  return msg;
}

playback::StrandMap strand_map(const trajectory::Topology& topology) {
  playback::StrandMap map;
  map.nucleotides = static_cast<std::int64_t>(topology.size());
  for (const auto& strand : topology.strands)
    map.strands.push_back(
        playback::runs_of(std::vector<std::int64_t>(strand.nucleotides.begin(), strand.nucleotides.end())));
  return map;
}

}  // namespace

DatasetFacts Stream::facts() const {
  DatasetFacts f;
  const auto p = dataset_->progress();
  f.failed = p.phase == DatasetProgress::Phase::failed;
  f.error = p.error;
  f.progress = progress_message(p);
  f.ready = dataset_->ready();
  if (!f.ready) return f;
  f.frames = dataset_->frame_count();
  f.frames_expected = p.frames_expected;
  if (!strands_) strands_ = std::make_shared<const playback::StrandMap>(strand_map(dataset_->topology()));
  f.strands = strands_;
  if (dataset_->table()) {
    f.has_table = true;
    f.bonds_done = p.bonds.done;
    f.bonds_complete = p.bonds.complete;  // false while the rest of the file is indexed
  }
  return f;
}

protocol::SynopBond Stream::synopbond_message(const analysis::SynopBondTable& table,
                                              int columns_wanted) const {
  const std::size_t frames = dataset_->frame_count();
  const std::size_t columns =
      std::min<std::size_t>(std::max(1, columns_wanted), std::max<std::size_t>(frames, 1));
  const auto buckets = table.columns(0, frames, columns);
  const auto& lengths = table.strand_lengths();
  protocol::SynopBond msg;
  msg.frames_total = static_cast<std::int64_t>(frames);
  msg.columns = static_cast<int>(buckets.size());
  msg.col_from = 0;
  msg.col_to = msg.columns;
  for (auto l : lengths) msg.strand_lengths.push_back(static_cast<int>(l));
  for (const auto& b : buckets) {
    msg.frame_ranges.emplace_back(static_cast<std::int64_t>(b.frame_from),
                                  static_cast<std::int64_t>(b.frame_to + 1));
    std::vector<double> row(lengths.size(), 0.0);
    if (b.frames_counted > 0)
      for (std::size_t s = 0; s < lengths.size(); ++s)
        row[s] = lengths[s] ? std::clamp(b.mean_bonded[s] / lengths[s], 0.0, 1.0) : 0.0;
    msg.bonded.push_back(std::move(row));
  }
  return msg;
}

}  // namespace synopset::net
