#include "synopset/analysis/synopbond_rows.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace synopset::analysis {
namespace {

std::int64_t step_of(const SynopBondTable& table, std::size_t frame) {
  const auto& store = table.store();
  return frame < store.frame_count() ? store.step(frame) : 0;
}

void write_list(const std::vector<std::uint32_t>& v, std::ostream& out) {
  out << "[";
  for (std::size_t k = 0; k < v.size(); ++k) out << (k ? "," : "") << v[k];
  out << "]";
}

}  // namespace

void write_synopbond_csv(const SynopBondTable& table, std::size_t from, std::size_t to, std::ostream& out) {
  out << "frame,step";
  for (std::size_t s = 1; s <= table.strand_count(); ++s) out << ",s" << s;
  out << "\n";
  StrandCounts c;
  for (std::size_t f = from; f < std::min(to, table.frames_total()); ++f) {
    if (!table.counts(f, c)) continue;
    out << f << "," << step_of(table, f);
    for (auto b : c.bonded) out << "," << b;
    out << "\n";
  }
}

void write_synopbond_json_rows(const SynopBondTable& table, std::size_t from, std::size_t to,
                               std::ostream& out) {
  out << "[";
  bool first = true;
  StrandCounts c;
  for (std::size_t f = from; f < std::min(to, table.frames_total()); ++f) {
    if (!table.counts(f, c)) continue;
    out << (first ? "\n" : ",\n") << "{\"frame\":" << f << ",\"step\":" << step_of(table, f)
        << ",\"bonded\":";
    write_list(c.bonded, out);
    out << ",\"correct\":";
    write_list(c.correct, out);
    for (std::size_t s = 0; s < c.bonded.size(); ++s) c.bonded[s] -= c.correct[s];
    out << ",\"incorrect\":";  // bonded, not to the design partner: incorrect or single_bonded
    write_list(c.bonded, out);
    out << "}";
    first = false;
  }
  out << "\n]";
}

}  // namespace synopset::analysis
