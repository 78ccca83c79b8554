// Periodic cell list over the HB sites (r + 0.4 a1), wrapped into the box. Cells are at least the HB
// cut-off (0.783775) wide, so every pair with non-zero E_HB has its sites in the same or neighbouring
// cells. Cells are hashed into a table of about 2N buckets (memory follows N, not the box volume); the
// sites are copied in bucket order, so each cell's sites are contiguous. Every occupied cell is paired
// with itself and its 13 "forward" neighbours (half shell), so each pair of cells is visited once; a
// bucket may hold several cells, and only sites of the visited cell are used.
//
// The separation of the HB sites is the minimum image of the difference of the wrapped sites. It equals
// oxDNA's minimum image of the centre-to-centre vector plus 0.4 (b1 - a1) whenever the energy is
// non-zero and the box is longer than twice the largest site distance (kSmallestBox), up to rounding.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "hb_terms.hpp"
#include "synopset/analysis/hbond.hpp"

namespace synopset::analysis {
namespace {

constexpr double kCellMin = detail::kRadialHigh * (1.0 + 1e-9);
constexpr double kCut2 = detail::kRadialHigh * detail::kRadialHigh;
constexpr double kSmallestBox = 4.0;  // smaller boxes use the all-pairs search on centres

struct CellCoord {
  std::int32_t x, y, z;
  bool operator==(const CellCoord&) const = default;
};

}  // namespace

struct PairFinder::Impl {
  PairingSettings settings;
  const detail::HbMeshes* meshes = &detail::hb_meshes();
  std::vector<int> types;
  std::vector<std::int32_t> n3, n5;
  double eps[4][4] = {};  // by base type mod 4; complementarity is checked on the real types

  // Workspace, reused between frames. Arrays ending in _s are in bucket order.
  std::vector<glm::dvec3> a1, a3;  // the frame's vectors as oxDNA holds them (oxdna_orientation)
  std::vector<CellCoord> cell;
  std::vector<std::uint32_t> bucket_of;
  std::vector<std::uint32_t> bucket_start;  // buckets + 1 entries
  std::vector<glm::dvec3> site_s, site_tmp;
  std::vector<CellCoord> cell_s;
  std::vector<std::int32_t> index_s;
  std::vector<int> type_s;
  std::vector<std::uint32_t> pair_count;  // per nucleotide, for sorting the output
  std::vector<Pair> unsorted;
  std::uint32_t mask = 0;
  bool dense = false;
  std::int32_t n_cells[3] = {1, 1, 1};
  int n_offsets = 0;
  CellCoord offsets[13] = {};

  std::uint32_t bucket(const CellCoord& c) const {
    if (dense) return static_cast<std::uint32_t>((c.z * n_cells[1] + c.y) * n_cells[0] + c.x);
    const std::uint32_t h = static_cast<std::uint32_t>(c.x) * 73856093u ^
                            static_cast<std::uint32_t>(c.y) * 19349663u ^
                            static_cast<std::uint32_t>(c.z) * 83492791u;
    return h & mask;
  }

  double well_depth(int tp, int tq) const { return eps[((tp % 4) + 4) % 4][((tq % 4) + 4) % 4]; }

  // Full test of a candidate from the all-pairs search (centre-based minimum image, as oxDNA does).
  void evaluate_centres(const trajectory::Frame& f, std::int32_t p, std::int32_t q,
                        std::vector<Pair>& out) const {
    const int tp = types[p], tq = types[q];
    if (tp + tq != 3 || n3[p] == q || n5[p] == q) return;
    glm::dvec3 d = f.r[q] - f.r[p];
    d -= f.box * glm::dvec3(std::nearbyint(d.x / f.box.x), std::nearbyint(d.y / f.box.y),
                            std::nearbyint(d.z / f.box.z));
    const glm::dvec3 r_hb = d + detail::kHbSiteOffset * (a1[q] - a1[p]);
    const double e =
        detail::hb_energy_from_separation(r_hb, a1[p], a3[p], a1[q], a3[q], well_depth(tp, tq), *meshes);
    if (e < kHbCut) out.push_back(Pair{std::min(p, q), std::max(p, q), e});
  }

  // Candidate sites x < y (bucket order) of complementary bases: minimum image of the wrapped sites,
  // then the energy.
  // Inlined into the search loops: most candidates fail the first test, and a call costs more than it.
  [[gnu::always_inline]] void try_pair(const trajectory::Frame& f, std::uint32_t x, std::uint32_t y,
                                       std::vector<Pair>& out) const {
    if (type_s[x] + type_s[y] != 3) return;
    glm::dvec3 d = site_s[y] - site_s[x];
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 0.5 * f.box[a])
        d[a] -= f.box[a];
      else if (d[a] < -0.5 * f.box[a])
        d[a] += f.box[a];
    }
    if (glm::dot(d, d) >= kCut2) return;
    const std::int32_t p = index_s[x], q = index_s[y];
    if (n3[p] == q || n5[p] == q) return;
    const double e = detail::hb_energy_from_separation(d, a1[p], a3[p], a1[q], a3[q],
                                                       well_depth(type_s[x], type_s[y]), *meshes);
    if (e < kHbCut) out.push_back(Pair{std::min(p, q), std::max(p, q), e});
  }

  void orient(const trajectory::Frame& f) {
    a1.resize(f.size());
    a3.resize(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      const detail::Orientation o = detail::oxdna_orientation(f.a1[i], f.a3[i]);
      a1[i] = o.a1;
      a3[i] = o.a3;
    }
  }
  void build_cells(const trajectory::Frame& f);
  void search(const trajectory::Frame& f, std::vector<Pair>& out) const;
  void cell_pairs(const trajectory::Frame& f, std::uint32_t a_begin, std::uint32_t a_end,
                  const CellCoord& b_cell, std::vector<Pair>& out) const;
  void sort_pairs(std::vector<Pair>& pairs);
  void brute(const trajectory::Frame& f, std::vector<Pair>& out) const {
    const auto n = static_cast<std::int32_t>(types.size());
    for (std::int32_t p = 0; p < n; ++p)
      for (std::int32_t q = p + 1; q < n; ++q) evaluate_centres(f, p, q, out);
  }
};

void PairFinder::Impl::build_cells(const trajectory::Frame& f) {
  const std::size_t n = types.size();
  double cell_len[3];
  std::int64_t total = 1;
  int span[3];
  for (int k = 0; k < 3; ++k) {
    auto c = static_cast<std::int32_t>(std::floor(f.box[k] / kCellMin));
    n_cells[k] = c < 3 ? 1 : c;  // fewer than 3 cells would make neighbour cells coincide
    cell_len[k] = f.box[k] / n_cells[k];
    span[k] = n_cells[k] == 1 ? 0 : 1;
    total *= n_cells[k];
  }
  n_offsets = 0;  // the half shell: offsets lexicographically after (0, 0, 0)
  for (int dz = 0; dz <= span[2]; ++dz)
    for (int dy = dz ? -span[1] : 0; dy <= span[1]; ++dy)
      for (int dx = (dz || dy) ? -span[0] : 1; dx <= span[0]; ++dx) offsets[n_offsets++] = {dx, dy, dz};
  std::size_t buckets = 16;
  while (buckets < 2 * n) buckets <<= 1;
  dense = total <= static_cast<std::int64_t>(buckets);
  if (dense) buckets = static_cast<std::size_t>(total);
  mask = static_cast<std::uint32_t>(buckets - 1);
  cell.resize(n);
  bucket_of.resize(n);
  site_s.resize(n);
  cell_s.resize(n);
  index_s.resize(n);
  type_s.resize(n);
  bucket_start.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 s = f.r[i] + detail::kHbSiteOffset * a1[i];
    std::int32_t c[3];
    glm::dvec3 w;
    for (int k = 0; k < 3; ++k) {
      w[k] = s[k] - f.box[k] * std::floor(s[k] / f.box[k]);
      c[k] = std::clamp(static_cast<std::int32_t>(w[k] / cell_len[k]), 0, n_cells[k] - 1);
    }
    cell[i] = {c[0], c[1], c[2]};
    bucket_of[i] = bucket(cell[i]);
    ++bucket_start[bucket_of[i] + 1];
    site_s[i] = w;  // temporarily in topology order; permuted below
  }
  for (std::size_t b = 0; b < buckets; ++b) bucket_start[b + 1] += bucket_start[b];
  // Counting sort, filling each bucket from its end; afterwards bucket_start[b + 1] is bucket b's start.
  for (std::size_t i = n; i-- > 0;) index_s[--bucket_start[bucket_of[i] + 1]] = static_cast<std::int32_t>(i);
  for (std::size_t b = 0; b < buckets; ++b) bucket_start[b] = bucket_start[b + 1];
  bucket_start[buckets] = static_cast<std::uint32_t>(n);
  // Gather in bucket order (site_s holds the wrapped sites in topology order until here).
  site_tmp.swap(site_s);
  site_s.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t i = index_s[k];
    site_s[k] = site_tmp[i];
    cell_s[k] = cell[i];
    type_s[k] = types[i];
  }
}

// Pairs between sites [a_begin, a_end) of one cell and the sites of cell b_cell (a different cell).
void PairFinder::Impl::cell_pairs(const trajectory::Frame& f, std::uint32_t a_begin, std::uint32_t a_end,
                                  const CellCoord& b_cell, std::vector<Pair>& out) const {
  const std::uint32_t b = bucket(b_cell);
  const std::uint32_t b_begin = bucket_start[b], b_end = bucket_start[b + 1];
  for (std::uint32_t y = b_begin; y < b_end; ++y) {
    if (!(cell_s[y] == b_cell)) continue;
    for (std::uint32_t x = a_begin; x < a_end; ++x) try_pair(f, x, y, out);
  }
}

void PairFinder::Impl::search(const trajectory::Frame& f, std::vector<Pair>& out) const {
  const std::uint32_t n = static_cast<std::uint32_t>(types.size());
  std::uint32_t k = 0;
  while (k < n) {
    // The run [k, end) of sites of one cell (a bucket can hold several cells, interleaved: take the
    // sites of this cell that follow contiguously; the rest are handled when reached).
    const CellCoord c = cell_s[k];
    std::uint32_t end = k + 1;
    while (end < n && cell_s[end] == c) ++end;
    // Within the run.
    for (std::uint32_t x = k; x < end; ++x)
      for (std::uint32_t y = x + 1; y < end; ++y) try_pair(f, x, y, out);
    // Other runs of the same cell in the same bucket (hash collisions interleave cells) come later in
    // the bucket: pair this run with them too, so the cell is complete.
    const std::uint32_t b_end = bucket_start[bucket(c) + 1];
    for (std::uint32_t y0 = end; y0 < b_end; ++y0)
      if (cell_s[y0] == c) {
        std::uint32_t y1 = y0 + 1;
        while (y1 < b_end && cell_s[y1] == c) ++y1;
        for (std::uint32_t x = k; x < end; ++x)
          for (std::uint32_t y = y0; y < y1; ++y) try_pair(f, x, y, out);
        y0 = y1 - 1;
      }
    // Cells off the grid's faces need no periodic wrap of their neighbours (most cells, in large boxes).
    const bool interior =
        c.x > 0 && c.x < n_cells[0] - 1 && c.y > 0 && c.y < n_cells[1] - 1 && c.z < n_cells[2] - 1;
    for (int o = 0; o < n_offsets; ++o) {
      CellCoord nc{c.x + offsets[o].x, c.y + offsets[o].y, c.z + offsets[o].z};
      if (!interior) {
        if (nc.x < 0) nc.x += n_cells[0];
        if (nc.x >= n_cells[0]) nc.x -= n_cells[0];
        if (nc.y < 0) nc.y += n_cells[1];
        if (nc.y >= n_cells[1]) nc.y -= n_cells[1];
        if (nc.z >= n_cells[2]) nc.z -= n_cells[2];
      }
      cell_pairs(f, k, end, nc, out);
    }
    k = end;
  }
}

// Sorts by (i, j): a counting sort on i, then insertion sort of each i's few partners.
void PairFinder::Impl::sort_pairs(std::vector<Pair>& pairs) {
  const std::size_t n = types.size();
  unsorted.swap(pairs);
  pairs.resize(unsorted.size());
  pair_count.assign(n + 1, 0);
  for (const Pair& p : unsorted) ++pair_count[p.i + 1];
  for (std::size_t i = 0; i < n; ++i) pair_count[i + 1] += pair_count[i];
  for (const Pair& p : unsorted) pairs[pair_count[p.i]++] = p;
  for (std::size_t a = 1; a < pairs.size(); ++a)
    for (std::size_t b = a; b > 0 && pairs[b - 1].i == pairs[b].i && pairs[b - 1].j > pairs[b].j; --b)
      std::swap(pairs[b - 1], pairs[b]);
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
  impl_->orient(frame);
  if (std::min({frame.box.x, frame.box.y, frame.box.z}) < kSmallestBox) {
    impl_->brute(frame, out);
  } else {
    impl_->build_cells(frame);
    impl_->search(frame, out);
  }
  impl_->sort_pairs(out);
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
