#include "synopset/analysis/occupancy.hpp"

#include <charconv>
#include <mutex>
#include <stdexcept>
#include <string>

namespace synopset::analysis {
namespace {

constexpr std::size_t kFramesPerTask = 16;  // frames per parallel_for chunk (one PairFinder each)

template <class T>
void write_number(std::ostream& out, T v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.write(buf, end - buf);
}

template <class T>
void write_array(std::ostream& out, const std::vector<T>& v) {
  out << '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out << ',';
    write_number(out, v[i]);
  }
  out << ']';
}

bool is_incorrect(Status s) {
  return s == Status::incorrect || s == Status::single_bonded;
}

}  // namespace

void add_occupancy(const std::vector<Status>& status, std::uint32_t* correct, std::uint32_t* incorrect) {
  for (std::size_t i = 0; i < status.size(); ++i) {
    correct[i] += status[i] == Status::correct;
    incorrect[i] += is_incorrect(status[i]);
  }
}

void WrongPartners::add(const std::vector<Status>& status, const std::vector<std::int32_t>& partner) {
  for (std::size_t i = 0; i < status.size(); ++i)
    if (is_incorrect(status[i]) && partner[i] >= 0) ++counts_[i][partner[i]];
}

void WrongPartners::merge(const WrongPartners& other) {
  for (std::size_t i = 0; i < counts_.size(); ++i)
    for (const auto& [j, n] : other.counts_[i]) counts_[i][j] += n;
}

std::vector<std::int32_t> WrongPartners::most_frequent() const {
  std::vector<std::int32_t> out(counts_.size(), -1);
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    std::uint32_t best = 0;
    for (const auto& [j, n] : counts_[i])
      if (n > best || (n == best && j < out[i])) {
        best = n;
        out[i] = j;
      }
  }
  return out;
}

OccupancyCounts count_occupancy(const trajectory::TrajectoryStore& store,
                                const trajectory::Topology& topology, const Design& design,
                                const PairingSettings& settings, std::size_t from, std::size_t to,
                                parallel::ThreadBudget& budget, WrongPartners* wrong) {
  if (from >= to || to > store.frame_count())
    throw std::out_of_range("occupancy: frames [" + std::to_string(from) + ", " + std::to_string(to) +
                            ") are empty or beyond the " + std::to_string(store.frame_count()) + " frames");
  const std::size_t n = topology.size();
  OccupancyCounts out;
  out.from = from;
  out.to = to;
  out.correct.assign(n, 0);
  out.incorrect.assign(n, 0);
  out.frames_read = to - from;
  std::mutex merge;
  // Sums do not depend on the order in which chunks are merged.
  parallel::parallel_for(budget, to - from, kFramesPerTask, [&](std::size_t b, std::size_t e) {
    PairFinder finder(topology, settings);
    trajectory::Frame frame;
    std::vector<Pair> pairs;
    std::vector<Status> status;
    std::vector<std::int32_t> partner;
    std::vector<std::uint32_t> correct(n, 0), incorrect(n, 0);
    WrongPartners local(wrong ? n : 0);
    for (std::size_t k = from + b; k < from + e; ++k) {
      store.read_frame(k, frame);
      finder.find_into(frame, pairs);
      compute_status_into(topology, design, pairs, status, partner);
      add_occupancy(status, correct.data(), incorrect.data());
      if (wrong) local.add(status, partner);
    }
    std::lock_guard lock(merge);
    for (std::size_t i = 0; i < n; ++i) {
      out.correct[i] += correct[i];
      out.incorrect[i] += incorrect[i];
    }
    if (wrong) wrong->merge(local);
  });
  return out;
}

Occupancy occupancy_fractions(const OccupancyCounts& c) {
  Occupancy out;
  out.from = c.from;
  out.to = c.to;
  const double frames = c.to > c.from ? static_cast<double>(c.to - c.from) : 1.0;
  const std::size_t n = c.correct.size();
  out.correct.resize(n);
  out.incorrect.resize(n);
  out.bonded.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.correct[i] = c.correct[i] / frames;
    out.incorrect[i] = c.incorrect[i] / frames;
    out.bonded[i] = (c.correct[i] + c.incorrect[i]) / frames;
  }
  return out;
}

void write_occupancy_json(const Occupancy& o, std::ostream& out, std::string_view meta) {
  out << "{\"from\":" << o.from << ",\"to\":" << o.to << ",\"correct\":";
  write_array(out, o.correct);
  out << ",\"incorrect\":";
  write_array(out, o.incorrect);
  out << ",\"bonded\":";
  write_array(out, o.bonded);
  if (!o.wrong_partner.empty()) {
    out << ",\"wrong_partner\":";
    write_array(out, o.wrong_partner);
  }
  if (!meta.empty()) out << ",\"meta\":" << meta;
  out << "}";
}

void write_occupancy_csv(const Occupancy& o, std::ostream& out) {
  out << "nucleotide,correct,incorrect,bonded" << (o.wrong_partner.empty() ? "" : ",wrong_partner") << "\n";
  for (std::size_t i = 0; i < o.correct.size(); ++i) {
    out << i << ',';
    write_number(out, o.correct[i]);
    out << ',';
    write_number(out, o.incorrect[i]);
    out << ',';
    write_number(out, o.bonded[i]);
    if (!o.wrong_partner.empty()) {
      out << ',';
      write_number(out, o.wrong_partner[i]);
    }
    out << "\n";
  }
}

void write_occupancy_overlay(const Occupancy& o, std::ostream& out) {
  out << "{\"occupancy\":";
  write_array(out, o.correct);
  out << "}";
}

}  // namespace synopset::analysis
