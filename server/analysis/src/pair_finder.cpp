// Periodic cell list over the HB sites (r + 0.4 a1). Cells are at least the HB cut-off (0.783775) wide,
// so every pair with non-zero E_HB has its sites in neighbouring cells. Cells are hashed into a table of
// about 2N buckets, so memory follows N, not the box volume; a bucket may hold several cells, and a
// candidate is kept only when its own cell is the one being visited (no pair is seen twice).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "hb_terms.hpp"
#include "synopset/analysis/hbond.hpp"

namespace synopset::analysis {
namespace {

constexpr double kCellMin = detail::kRadialHigh * (1.0 + 1e-9);
// Below this box length the site-based cell search and the centre-based minimum image could pick
// different images; such boxes fall back to the all-pairs search.
constexpr double kSmallestBox = 4.0;

struct CellCoord {
  std::int32_t x, y, z;
  bool operator==(const CellCoord&) const = default;
};

}  // namespace

struct PairFinder::Impl {
  PairingSettings settings;
  std::vector<int> types;
  std::vector<std::int32_t> n3, n5;
  double eps[4][4] = {};  // by base type mod 4; complementarity is checked on the real types
  std::vector<glm::dvec3> sites;
  std::vector<CellCoord> cell;
  std::vector<std::uint32_t> bucket_of;
  std::vector<std::uint32_t> bucket_start;  // size buckets + 1
  std::vector<std::int32_t> order;          // nucleotides sorted by bucket
  std::uint32_t mask = 0;
  bool dense = false;
  std::int32_t n_cells[3] = {1, 1, 1};

  std::uint32_t bucket(const CellCoord& c) const {
    if (dense) return static_cast<std::uint32_t>((c.z * n_cells[1] + c.y) * n_cells[0] + c.x);
    const std::uint32_t h = static_cast<std::uint32_t>(c.x) * 73856093u ^
                            static_cast<std::uint32_t>(c.y) * 19349663u ^
                            static_cast<std::uint32_t>(c.z) * 83492791u;
    return h & mask;
  }

  double well_depth(int tp, int tq) const { return eps[((tp % 4) + 4) % 4][((tq % 4) + 4) % 4]; }

  void evaluate(const trajectory::Frame& f, std::int32_t p, std::int32_t q, std::vector<Pair>& out) const {
    const int tp = types[p], tq = types[q];
    if (tp + tq != 3 || n3[p] == q || n5[p] == q) return;
    glm::dvec3 d = f.r[q] - f.r[p];
    d -= f.box * glm::dvec3(std::nearbyint(d.x / f.box.x), std::nearbyint(d.y / f.box.y),
                            std::nearbyint(d.z / f.box.z));
    const glm::dvec3 r_hb = d + detail::kHbSiteOffset * (f.a1[q] - f.a1[p]);
    const double e =
        detail::hb_energy_from_separation(r_hb, f.a1[p], f.a3[p], f.a1[q], f.a3[q], well_depth(tp, tq));
    if (e < kHbCut) out.push_back(Pair{std::min(p, q), std::max(p, q), e});
  }

  void build_cells(const trajectory::Frame& f);
  void search(const trajectory::Frame& f, std::vector<Pair>& out) const;
  void brute(const trajectory::Frame& f, std::vector<Pair>& out) const {
    const auto n = static_cast<std::int32_t>(types.size());
    for (std::int32_t p = 0; p < n; ++p)
      for (std::int32_t q = p + 1; q < n; ++q) evaluate(f, p, q, out);
  }
};

void PairFinder::Impl::build_cells(const trajectory::Frame& f) {
  const std::size_t n = types.size();
  double cell_len[3];
  std::int64_t total = 1;
  for (int k = 0; k < 3; ++k) {
    auto c = static_cast<std::int32_t>(std::floor(f.box[k] / kCellMin));
    n_cells[k] = c < 3 ? 1 : c;  // fewer than 3 cells would make neighbour cells coincide
    cell_len[k] = f.box[k] / n_cells[k];
    total *= n_cells[k];
  }
  std::size_t buckets = 16;
  while (buckets < 2 * n) buckets <<= 1;
  dense = total <= static_cast<std::int64_t>(buckets);
  if (dense) buckets = static_cast<std::size_t>(total);
  mask = static_cast<std::uint32_t>(buckets - 1);
  sites.resize(n);
  cell.resize(n);
  bucket_of.resize(n);
  order.resize(n);
  bucket_start.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 s = f.r[i] + detail::kHbSiteOffset * f.a1[i];
    std::int32_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double w = s[k] - f.box[k] * std::floor(s[k] / f.box[k]);
      c[k] = std::clamp(static_cast<std::int32_t>(w / cell_len[k]), 0, n_cells[k] - 1);
    }
    cell[i] = {c[0], c[1], c[2]};
    bucket_of[i] = bucket(cell[i]);
    ++bucket_start[bucket_of[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) bucket_start[b + 1] += bucket_start[b];
  // Counting sort, filling each bucket from its end so the prefix sums end up as bucket starts.
  for (std::size_t i = n; i-- > 0;) order[--bucket_start[bucket_of[i] + 1]] = static_cast<std::int32_t>(i);
  // bucket_start[b + 1] now holds the start of bucket b; shift back by one.
  for (std::size_t b = 0; b < buckets; ++b) bucket_start[b] = bucket_start[b + 1];
  bucket_start[buckets] = static_cast<std::uint32_t>(n);
}

void PairFinder::Impl::search(const trajectory::Frame& f, std::vector<Pair>& out) const {
  const auto n = static_cast<std::int32_t>(types.size());
  int span[3];
  for (int k = 0; k < 3; ++k) span[k] = n_cells[k] == 1 ? 0 : 1;
  for (std::int32_t p = 0; p < n; ++p) {
    const CellCoord c = cell[p];
    for (int dz = -span[2]; dz <= span[2]; ++dz)
      for (int dy = -span[1]; dy <= span[1]; ++dy)
        for (int dx = -span[0]; dx <= span[0]; ++dx) {
          CellCoord nc{c.x + dx, c.y + dy, c.z + dz};
          if (nc.x < 0) nc.x += n_cells[0];
          if (nc.x >= n_cells[0]) nc.x -= n_cells[0];
          if (nc.y < 0) nc.y += n_cells[1];
          if (nc.y >= n_cells[1]) nc.y -= n_cells[1];
          if (nc.z < 0) nc.z += n_cells[2];
          if (nc.z >= n_cells[2]) nc.z -= n_cells[2];
          const std::uint32_t b = bucket(nc);
          for (std::uint32_t k = bucket_start[b], e = bucket_start[b + 1]; k < e; ++k) {
            const std::int32_t q = order[k];
            if (q > p && cell[q] == nc) evaluate(f, p, q, out);
          }
        }
  }
}

PairFinder::PairFinder(const trajectory::Topology& topology, PairingSettings settings)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& s : topology.strands)
    if (s.rna)
      throw AnalysisError("strand " + std::to_string(s.id) +
                          " is RNA: base pairing is computed for DNA only");
  impl_->settings = settings;
  impl_->types = topology.base_type;
  impl_->n3 = topology.n3;
  impl_->n5 = topology.n5;
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q) impl_->eps[p][q] = hb_well_depth(settings, p, q);
}

PairFinder::~PairFinder() = default;
PairFinder::PairFinder(PairFinder&&) noexcept = default;
PairFinder& PairFinder::operator=(PairFinder&&) noexcept = default;

const PairingSettings& PairFinder::settings() const {
  return impl_->settings;
}

void PairFinder::find_into(const trajectory::Frame& frame, std::vector<Pair>& out) {
  out.clear();
  if (frame.size() != impl_->types.size())
    throw AnalysisError("PairFinder::find_into: frame has " + std::to_string(frame.size()) +
                        " nucleotides, topology " + std::to_string(impl_->types.size()));
  if (std::min({frame.box.x, frame.box.y, frame.box.z}) < kSmallestBox) {
    impl_->brute(frame, out);
  } else {
    impl_->build_cells(frame);
    impl_->search(frame, out);
  }
  std::sort(out.begin(), out.end(),
            [](const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
}

std::vector<Pair> find_pairs(const trajectory::Topology& topology, const trajectory::Frame& frame,
                             const PairingSettings& settings) {
  std::vector<Pair> out;
  PairFinder(topology, settings).find_into(frame, out);
  return out;
}

std::vector<Pair> find_pairs_brute_force(const trajectory::Topology& topology, const trajectory::Frame& frame,
                                         const PairingSettings& settings) {
  PairFinder finder(topology, settings);
  std::vector<Pair> out;
  const auto n = static_cast<std::int32_t>(topology.size());
  for (std::int32_t p = 0; p < n; ++p)
    for (std::int32_t q = p + 1; q < n; ++q) {
      const double e = hb_energy(topology, frame, p, q, settings);
      if (e < kHbCut) out.push_back(Pair{p, q, e});
    }
  return out;
}

}  // namespace synopset::analysis
