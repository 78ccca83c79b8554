#include "synopset/analysis/design.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "synopset/analysis/status.hpp"
#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/text_lines.hpp"

namespace synopset::analysis {

std::vector<std::pair<std::int32_t, std::int32_t>> Design::pairs() const {
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (std::size_t i = 0; i < partner.size(); ++i)
    if (partner[i] > static_cast<std::int32_t>(i)) out.emplace_back(static_cast<std::int32_t>(i), partner[i]);
  return out;
}

std::vector<std::uint32_t> Design::designed_per_strand(const trajectory::Topology& topology) const {
  std::vector<std::uint32_t> out(topology.strand_count(), 0);
  for (std::size_t i = 0; i < partner.size() && i < topology.size(); ++i)
    if (partner[i] >= 0) ++out[topology.strand_of[i]];
  return out;
}

Design design_from_pairs(const trajectory::Topology& topology,
                         const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs, std::string source,
                         const std::string& file, const std::vector<std::size_t>& lines) {
  Design d;
  d.source = std::move(source);
  d.partner.assign(topology.size(), -1);
  const auto n = static_cast<std::int32_t>(topology.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    const auto where = [&] {
      return (file.empty() ? std::string("design") : file) + ":" +
             std::to_string(k < lines.size() ? lines[k] : 0) + ": ";
    };
    if (i < 0 || j < 0 || i >= n || j >= n)
      throw AnalysisError(where() + "nucleotide index out of range (topology has " + std::to_string(n) + ")");
    if (i == j) throw AnalysisError(where() + "nucleotide " + std::to_string(i) + " paired with itself");
    for (std::int32_t x : {i, j}) {
      const std::int32_t other = x == i ? j : i;
      if (d.partner[x] >= 0 && d.partner[x] != other)
        throw AnalysisError(where() + "nucleotide " + std::to_string(x) + " already paired with " +
                            std::to_string(d.partner[x]));
    }
    d.partner[i] = j;
    d.partner[j] = i;
  }
  return d;
}

Design design_from_frame(const trajectory::Topology& topology, const std::vector<Pair>& pairs,
                         std::string source) {
  std::vector<std::int32_t> best;
  lowest_energy_partners_into(topology.size(), pairs, best);
  Design d;
  d.source = std::move(source);
  d.partner.assign(topology.size(), -1);
  for (std::size_t i = 0; i < best.size(); ++i)
    if (best[i] >= 0 && best[best[i]] == static_cast<std::int32_t>(i)) d.partner[i] = best[i];
  return d;
}

namespace {

using Line = trajectory::LineReader::Line;
using trajectory::LineReader;

bool parse_long(std::string_view s, long& out) {
  if (s.empty()) return false;
  const char* b = s.data();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

// `S.M.k` -> global index (S 1-based strand, k 0-based in the strand's topology order).
bool parse_dance_id(std::string_view token, const trajectory::Topology& topology, std::int32_t& out,
                    std::string& why) {
  long v[3];
  for (int f = 0; f < 3; ++f) {
    const auto dot = f < 2 ? token.find('.') : token.size();
    if (dot == std::string_view::npos || !parse_long(token.substr(0, dot), v[f])) {
      why = "expected S.1.k, got '" + std::string(token) + "'";
      return false;
    }
    token = f < 2 ? token.substr(dot + 1) : std::string_view{};
  }
  if (v[0] < 1 || v[0] > static_cast<long>(topology.strand_count())) {
    why = "strand " + std::to_string(v[0]) + " out of range (topology has " +
          std::to_string(topology.strand_count()) + ")";
    return false;
  }
  const auto& ids = topology.strands[v[0] - 1].nucleotides;
  if (v[2] < 0 || v[2] >= static_cast<long>(ids.size())) {
    why = "index " + std::to_string(v[2]) + " out of range in strand " + std::to_string(v[0]);
    return false;
  }
  out = ids[v[2]];
  return true;
}

Design load_dance(const std::vector<Line>& lines, const trajectory::Topology& topology,
                  const std::string& file) {
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  std::vector<std::size_t> numbers;
  bool in_section = false;
  for (const auto& l : lines) {
    if (l.text.rfind("##", 0) == 0) {
      in_section = LineReader::trim(l.text.substr(2)) == "Target_bonding_configuration";
      continue;
    }
    if (!in_section || l.text.empty() || l.text[0] == '#') continue;
    const auto tokens = trajectory::split_fields(l.text);
    std::int32_t a = 0, b = 0;
    std::string why = "expected two ids S.1.k";
    if (tokens.size() != 2 || !parse_dance_id(tokens[0], topology, a, why) ||
        !parse_dance_id(tokens[1], topology, b, why))
      throw AnalysisError(file + ":" + std::to_string(l.number) + ": " + why);
    pairs.emplace_back(std::min(a, b), std::max(a, b));
    numbers.push_back(l.number);
  }
  return design_from_pairs(topology, pairs, "dance", file, numbers);
}

Design load_pairs_file(const std::vector<Line>& lines, const trajectory::Topology& topology,
                       const std::string& file) {
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  std::vector<std::size_t> numbers;
  for (const auto& l : lines) {
    if (l.text.empty() || l.text[0] == '#') continue;
    const auto tokens = trajectory::split_fields(l.text);
    long a = 0, b = 0;
    if (tokens.size() != 2 || !parse_long(tokens[0], a) || !parse_long(tokens[1], b))
      throw AnalysisError(file + ":" + std::to_string(l.number) +
                          ": expected a pair 'i j' of 0-based nucleotide indices, got '" +
                          std::string(l.text) + "'");
    pairs.emplace_back(static_cast<std::int32_t>(std::min(a, b)), static_cast<std::int32_t>(std::max(a, b)));
    numbers.push_back(l.number);
  }
  if (pairs.empty()) throw AnalysisError(file + ":1: design file has no pairs");
  return design_from_pairs(topology, pairs, "pairs-file", file, numbers);
}

Design load_configuration(std::string_view text, const std::vector<Line>& lines,
                          const trajectory::Topology& topology, const PairingSettings& settings,
                          const std::string& file) {
  // Only the first frame counts: cut the text before a second `t =` line.
  std::size_t end = text.size();
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::int64_t step = 0;
    if (trajectory::parse_step_line(lines[k].text, step)) {
      end = static_cast<std::size_t>(lines[k].text.data() - text.data());
      break;
    }
  }
  trajectory::Frame frame;
  trajectory::parse_frame(text.substr(0, end), topology.size(), trajectory::FrameSource{file, 1, 0}, frame);
  return design_from_frame(topology, find_pairs(topology, frame, settings), "configuration");
}

}  // namespace

Design load_design(const std::filesystem::path& path, const trajectory::Topology& topology,
                   const PairingSettings& settings) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw AnalysisError(file + ":0: cannot read design file");
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::vector<Line> lines = trajectory::split_lines(text);
  for (const auto& l : lines)
    if (l.text.rfind("##", 0) == 0 && LineReader::trim(l.text.substr(2)) == "Target_bonding_configuration")
      return load_dance(lines, topology, file);
  for (const auto& l : lines) {
    if (l.text.empty()) continue;
    std::int64_t step = 0;
    if (trajectory::parse_step_line(l.text, step))
      return load_configuration(text, lines, topology, settings, file);
    break;
  }
  return load_pairs_file(lines, topology, file);
}

Design infer_design(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                    const PairingSettings& settings) {
  const std::size_t frames = store.frame_count();
  const std::size_t k = std::clamp<std::size_t>((frames + 99) / 100, 1, 10);
  std::vector<std::size_t> candidates;
  for (std::size_t f = 0; f < std::min(k, frames); ++f) candidates.push_back(f);
  for (std::size_t f = frames > k ? frames - k : 0; f < frames; ++f)
    if (candidates.empty() || f > candidates.back()) candidates.push_back(f);
  PairFinder finder(topology, settings);
  trajectory::Frame frame;
  std::vector<Pair> pairs, best_pairs;
  std::size_t best = 0;
  bool have = false;
  for (std::size_t f : candidates) {
    store.read_frame(f, frame);
    finder.find_into(frame, pairs);
    if (!have || pairs.size() > best_pairs.size()) {
      best_pairs = pairs;
      best = f;
      have = true;
    }
  }
  return design_from_frame(topology, best_pairs, "inferred:frame " + std::to_string(best));
}

}  // namespace synopset::analysis
