#include "synopset/analysis/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace synopset::analysis {
namespace {

std::string strand_name(std::size_t s) {
  return "strand " + std::to_string(s + 1);
}

// Sharp changes of one strand: runs of frames where |b(f) - b(f - W)| >= threshold with one sign; one
// event per run, at the frame of the largest single-frame step in that direction within [start - W, end].
void bond_changes(const BondCounts& c, std::size_t s, const EventSettings& cfg, std::vector<Event>& out) {
  const std::size_t n = c.frames(), w = std::max<std::size_t>(cfg.window, 1);
  if (n <= 1) return;
  const double threshold =
      std::max<double>(cfg.min_change_nucleotides, cfg.min_change_fraction * c.strand_lengths[s]);
  const auto diff = [&](std::size_t f) {
    const std::size_t back = f >= w ? f - w : 0;
    return static_cast<long>(c.bonded_at(f, s)) - static_cast<long>(c.bonded_at(back, s));
  };
  std::size_t f = 1;
  while (f < n) {
    const long d = diff(f);
    if (std::labs(d) < threshold) {
      ++f;
      continue;
    }
    const int sign = d > 0 ? 1 : -1;
    const std::size_t run_start = f;
    while (f < n && std::labs(diff(f)) >= threshold && (diff(f) > 0 ? 1 : -1) == sign) ++f;
    const std::size_t lo = run_start >= w ? run_start - w + 1 : 1;
    std::size_t best = lo;
    long best_step = 0;
    for (std::size_t g = lo; g < f; ++g) {
      const long step =
          sign * (static_cast<long>(c.bonded_at(g, s)) - static_cast<long>(c.bonded_at(g - 1, s)));
      if (step > best_step) best_step = step, best = g;
    }
    const long total = static_cast<long>(c.bonded_at(f - 1, s)) - static_cast<long>(c.bonded_at(lo - 1, s));
    Event e{static_cast<std::int64_t>(best), EventKind::bond_change, static_cast<std::int32_t>(s),
            static_cast<double>(total), ""};
    e.text =
        strand_name(s) + (total >= 0 ? " gained " : " lost ") + std::to_string(std::labs(total)) + " bonds";
    out.push_back(std::move(e));
  }
}

void detachments(const BondCounts& c, std::size_t s, const EventSettings& cfg, std::vector<Event>& out) {
  const std::size_t n = c.frames();
  for (std::size_t f = 1; f < n; ++f) {
    if (c.inter_at(f, s) != 0 || c.inter_at(f - 1, s) == 0) continue;
    std::size_t g = f;
    while (g < n && g - f < cfg.detach_hold && c.inter_at(g, s) == 0) ++g;
    if (g - f >= cfg.detach_hold || g == n)
      out.push_back({static_cast<std::int64_t>(f), EventKind::detached, static_cast<std::int32_t>(s), 0.0,
                     strand_name(s) + " detached"});
  }
}

void design_reached(const BondCounts& c, std::size_t s, std::vector<Event>& out) {
  const std::uint32_t designed = s < c.designed.size() ? c.designed[s] : 0;
  if (designed == 0) return;
  for (std::size_t f = 0; f < c.frames(); ++f)
    if (c.correct_at(f, s) >= designed) {
      if (f == 0) return;  // at its design from the start: nothing was reached
      out.push_back({static_cast<std::int64_t>(f), EventKind::design_reached, static_cast<std::int32_t>(s),
                     1.0, strand_name(s) + " reached its design"});
      return;
    }
}

void fraction_crossings(const BondCounts& c, const EventSettings& cfg, std::vector<Event>& out) {
  if (c.designed_total() == 0) return;
  static constexpr double kLevels[] = {0.25, 0.5, 0.75, 1.0};
  bool above[4] = {};
  for (std::size_t f = 0; f < c.frames(); ++f) {
    const double x = c.correct_fraction_at(f);
    for (int k = 0; k < 4; ++k) {
      const double level = kLevels[k];
      const bool up = !above[k] && BondCounts::fraction_reached(x, level);
      const bool down = above[k] && x < level - cfg.fraction_hysteresis;
      if (!up && !down) continue;
      above[k] = up;
      if (f == 0 && up) continue;  // a start above a level is not a crossing
      char text[64];
      std::snprintf(text, sizeof text, "correct fraction %s %d %%", up ? "rose to" : "fell below",
                    static_cast<int>(std::lround(level * 100)));
      out.push_back(
          {static_cast<std::int64_t>(f), EventKind::correct_fraction, -1, up ? level : -level, text});
    }
  }
}

}  // namespace

std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::bond_change:
      return "bond_change";
    case EventKind::detached:
      return "detached";
    case EventKind::design_reached:
      return "design_reached";
    case EventKind::correct_fraction:
      return "correct_fraction";
  }
  return "bond_change";
}

std::vector<Event> find_events(const BondCounts& counts, const EventSettings& settings) {
  std::vector<Event> out;
  for (std::size_t s = 0; s < counts.strands; ++s) {
    bond_changes(counts, s, settings, out);
    detachments(counts, s, settings, out);
    design_reached(counts, s, out);
  }
  fraction_crossings(counts, settings, out);
  std::stable_sort(out.begin(), out.end(), [](const Event& a, const Event& b) {
    if (a.frame != b.frame) return a.frame < b.frame;
    if (a.kind != b.kind) return a.kind < b.kind;
    return a.strand < b.strand;
  });
  return out;
}

}  // namespace synopset::analysis
