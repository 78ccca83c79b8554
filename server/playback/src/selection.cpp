#include "synopset/playback/selection.hpp"

#include <algorithm>
#include <iterator>
#include <string>

namespace synopset::playback {

NucleotideRuns runs_of(std::vector<std::int64_t> indices) {
  std::sort(indices.begin(), indices.end());
  NucleotideRuns out;
  for (const std::int64_t i : indices) {
    if (!out.empty() && i <= out.back().to) {
      out.back().to = std::max(out.back().to, i + 1);
    } else {
      out.push_back({i, i + 1});
    }
  }
  return out;
}

NucleotideRuns canonical(NucleotideRuns runs) {
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.from < b.from; });
  NucleotideRuns out;
  for (const auto& r : runs) {
    if (r.to <= r.from) continue;
    if (!out.empty() && r.from <= out.back().to) {
      out.back().to = std::max(out.back().to, r.to);
    } else {
      out.push_back(r);
    }
  }
  return out;
}

NucleotideRuns unite(const NucleotideRuns& a, const NucleotideRuns& b) {
  NucleotideRuns both = a;
  both.insert(both.end(), b.begin(), b.end());
  return canonical(std::move(both));
}

NucleotideRuns subtract(const NucleotideRuns& a, const NucleotideRuns& b) {
  NucleotideRuns out;
  std::size_t j = 0;
  for (const auto& r : a) {
    std::int64_t from = r.from;
    while (j < b.size() && b[j].to <= from) ++j;
    // The runs of b that cut into r; the last may reach into the next run of a, so j stays on it.
    for (std::size_t k = j; k < b.size() && b[k].from < r.to; ++k) {
      if (b[k].from > from) out.push_back({from, b[k].from});
      from = std::max(from, b[k].to);
    }
    if (from < r.to) out.push_back({from, r.to});
  }
  return out;
}

std::int64_t count(const NucleotideRuns& runs) {
  std::int64_t n = 0;
  for (const auto& r : runs) n += r.to - r.from;
  return n;
}

bool contains(const NucleotideRuns& set, const NucleotideRuns& part) {
  for (const auto& p : part) {
    // The last run of `set` that starts at or before p: canonical runs do not touch, so p lies in one.
    auto it = std::upper_bound(set.begin(), set.end(), p.from,
                               [](std::int64_t x, const protocol::NucleotideRange& r) { return x < r.from; });
    if (it == set.begin() || std::prev(it)->to < p.to) return false;
  }
  return true;
}

namespace {

SelectOutcome refused(const std::string& code, const std::string& message) {
  return {{}, protocol::Error{code, "select: " + message}};
}

}  // namespace

SelectOutcome apply_select(const NucleotideRuns& current, const protocol::Select& select,
                           const StrandMap& map, std::size_t max_runs) {
  NucleotideRuns named;
  const auto strands = static_cast<std::int64_t>(map.strands.size());
  for (const int id : select.strands) {
    if (id < 1 || id > strands)
      return refused("bad_selection", "no strand " + std::to_string(id) + " (the strands are 1 to " +
                                          std::to_string(strands) + ")");
    const auto& runs = map.strands[static_cast<std::size_t>(id - 1)];
    named.insert(named.end(), runs.begin(), runs.end());
  }
  for (const std::int64_t i : select.nucleotides)
    if (i < 0 || i >= map.nucleotides)
      return refused("bad_selection", "no nucleotide " + std::to_string(i) + " (the indices are 0 to " +
                                          std::to_string(map.nucleotides - 1) + ")");
  named = unite(canonical(std::move(named)), runs_of(select.nucleotides));
  SelectOutcome out;
  switch (select.mode) {
    case protocol::SelectMode::set:
      out.runs = std::move(named);
      break;
    case protocol::SelectMode::add:
      out.runs = unite(current, named);
      break;
    case protocol::SelectMode::remove:
      out.runs = subtract(current, named);
      break;
  }
  if (out.runs.size() > max_runs)
    return refused("selection_too_large", "the selection would hold " + std::to_string(out.runs.size()) +
                                              " runs of consecutive nucleotides (at most " +
                                              std::to_string(max_runs) + ")");
  return out;
}

std::vector<int> whole_strands(const NucleotideRuns& runs, const StrandMap& map) {
  std::vector<int> out;
  if (runs.empty()) return out;
  for (std::size_t s = 0; s < map.strands.size(); ++s)
    if (!map.strands[s].empty() && contains(runs, map.strands[s])) out.push_back(static_cast<int>(s) + 1);
  return out;
}

}  // namespace synopset::playback
