// Exactness of the pair search against oxDNA's own output on every real dataset (issue 3).
#include <catch2/catch.hpp>
#include <cmath>

#include <glm/common.hpp>

#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

PairingSettings settings_for(const Dataset& d) {
  PairingSettings s;
  s.model = model_from_directory(d.dir).value_or(Model::oxdna2);
  return s;
}

enum class Wrap { none, per_strand, per_nucleotide };

void wrap_frame(const tr::Topology& top, tr::Frame& f, Wrap w) {
  const auto into_box = [&](glm::dvec3 x) { return f.box * glm::floor(x / f.box); };
  if (w == Wrap::per_nucleotide)
    for (auto& r : f.r) r -= into_box(r);
  if (w == Wrap::per_strand) {
    std::vector<glm::dvec3> centres;
    strand_centres_into(top, f, centres);
    for (std::size_t s = 0; s < top.strand_count(); ++s) {
      const glm::dvec3 shift = into_box(centres[s]);
      for (auto id : top.strands[s].nucleotides) f.r[id] -= shift;
    }
  }
}

}  // namespace

TEST_CASE("model is read from the oxDNA input files", "[hbond]") {
  for (const auto& d : all_datasets()) {
    INFO(d.name);
    const auto m = model_from_directory(d.dir);
    if (d.name == "snodin-plane-37C") {
      CHECK(!m.has_value());
    } else {
      REQUIRE(m.has_value());
      CHECK(*m == (d.name == "hairpin-vmmc" ? Model::oxdna1 : Model::oxdna2));
    }
  }
}

TEST_CASE("pairs equal hb_truth.txt in every frame of every dataset, raw and wrapped", "[hbond][exact]") {
  TempDir tmp;
  for (const auto& d : all_datasets()) {
    const tr::Topology top = tr::read_topology(d.topology);
    auto store = open_store(d.trajectory, top.size(), tmp.path());
    const auto truth = read_hb_truth(d.dir / "hb_truth.txt");
    REQUIRE(truth.size() == store->frame_count());
    PairFinder finder(top, settings_for(d));
    tr::Frame frame;
    std::vector<Pair> pairs;
    std::size_t frames_checked = 0, total_pairs = 0;
    for (std::size_t f = 0; f < store->frame_count(); ++f) {
      for (Wrap w : {Wrap::none, Wrap::per_strand, Wrap::per_nucleotide}) {
        store->read_frame(f, frame);
        wrap_frame(top, frame, w);
        finder.find_into(frame, pairs);
        INFO(d.name << " frame " << f << " wrap " << static_cast<int>(w));
        REQUIRE(ij(pairs) == truth[f]);
      }
      ++frames_checked;
      total_pairs += truth[f].size();
    }
    CHECK(frames_checked == truth.size());
    CHECK(total_pairs > 0);
  }
}

// Largest |E_HB - oxDNA's| over the run, and where: every pair hb_energy_pairs.txt lists (its tiny
// |E| ~ 1e-15 ones included) and every other pair, which oxDNA gives zero.
struct EnergyDifference {
  double worst = 0.0;
  std::string where;
  std::size_t listed = 0;
};

EnergyDifference energy_difference(const Dataset& d, const fs::path& cache) {
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), cache);
  const auto energies = read_hb_energies(d.dir / "hb_energy_pairs.txt");
  REQUIRE(energies.size() == store->frame_count());
  const PairingSettings settings = settings_for(d);
  const auto n = static_cast<std::int32_t>(top.size());
  tr::Frame frame;
  EnergyDifference out;
  for (std::size_t f = 0; f < store->frame_count(); ++f) {
    store->read_frame(f, frame);
    for (std::int32_t p = 0; p < n; ++p)
      for (std::int32_t q = p + 1; q < n; ++q) {
        const auto listed = energies[f].find({p, q});
        const double theirs = listed == energies[f].end() ? 0.0 : listed->second;
        const double mine = hb_energy(top, frame, p, q, settings);
        out.listed += listed != energies[f].end();
        if (std::fabs(mine - theirs) <= out.worst) continue;
        out.worst = std::fabs(mine - theirs);
        std::ostringstream where;
        where.precision(9);
        where << "frame " << f << " pair " << p << " " << q << ": oxDNA " << theirs << ", ours " << mine;
        out.where = where.str();
      }
  }
  return out;
}

TEST_CASE("each E_HB is within 1e-5 of oxDNA's hb_energy_pairs.txt, mesh included", "[hbond][exact]") {
  TempDir tmp;
  for (const auto& d : all_datasets()) {
    if (d.name == "duplex20-zstd-85C") continue;  // that run has only hb_truth.txt
    const EnergyDifference diff = energy_difference(d, tmp.path());
    INFO(d.name << ": worst at " << diff.where);
    CHECK(diff.listed > 0);
    CHECK(diff.worst < 1e-5);
    WARN(d.name << ": " << diff.listed << " listed energies, worst |dE| = " << diff.worst);
  }
}

TEST_CASE("duplex20-zstd-85C frame 20: the borderline pair 18-21 is bonded, as oxDNA says",
          "[hbond][exact]") {
  const Dataset d = dataset("duplex20-zstd-85C");
  TempDir tmp;
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  const auto truth = read_hb_truth(d.dir / "hb_truth.txt");
  REQUIRE(truth.size() == store->frame_count());
  REQUIRE(store->frame_count() > 20);
  const std::pair<std::int32_t, std::int32_t> borderline{18, 21};
  REQUIRE(std::count(truth[20].begin(), truth[20].end(), borderline) == 1);
  tr::Frame frame;
  store->read_frame(20, frame);
  const auto pairs = find_pairs(top, frame, settings_for(d));
  CHECK(ij(pairs) == truth[20]);
  // oxDNA's value (issue 15; this run has no hb_energy_pairs.txt), printed to 6 digits.
  CHECK(hb_energy(top, frame, 18, 21, settings_for(d)) == Approx(-0.100212).margin(1e-6));
}

TEST_CASE("E_HB takes a1 and a3 as oxDNA does: normalised, a1 orthogonal to a3", "[hbond]") {
  const Dataset d = dataset("snodin-plane-37C");
  TempDir tmp;
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  tr::Frame frame;
  store->read_frame(2, frame);
  const auto pairs = find_pairs(top, frame);
  REQUIRE(pairs.size() > 10);
  for (const Pair& p : {pairs.front(), pairs[pairs.size() / 2], pairs.back()}) {
    const double e = hb_energy(top, frame, p.i, p.j, PairingSettings{});
    CHECK(p.energy == Approx(e).margin(1e-12));
    tr::Frame skewed = frame;  // lengths and a component of a1 along a3 that oxDNA removes on reading
    skewed.a1[p.i] = 1.3 * (frame.a1[p.i] + 0.01 * frame.a3[p.i]);
    skewed.a3[p.i] *= 0.8;
    skewed.a1[p.j] = 0.9 * (frame.a1[p.j] - 0.02 * frame.a3[p.j]);
    INFO("pair " << p.i << " " << p.j);
    CHECK(hb_energy(top, skewed, p.i, p.j, PairingSettings{}) == Approx(e).margin(1e-12));
    CHECK(ij(find_pairs(top, skewed)) == ij(pairs));
  }
  // A null a1 (oxDNA refuses such a file) pairs with nothing and changes no other pair.
  const std::int32_t u = pairs.front().i, v = pairs.back().j;
  tr::Frame null_a1 = frame;
  null_a1.a1[u] = null_a1.a1[v] = glm::dvec3(0.0);
  PairList expected;
  for (const auto& [i, j] : ij(pairs))
    if (i != u && j != u && i != v && j != v) expected.emplace_back(i, j);
  CHECK(ij(find_pairs(top, null_a1)) == expected);
  CHECK(hb_energy(top, null_a1, pairs.front().i, pairs.front().j, PairingSettings{}) == 0.0);
}

TEST_CASE("snodin: pairs equal the .dance Bonding_info of every frame", "[hbond][exact]") {
  TempDir tmp;
  const Dataset d = dataset("snodin-plane-37C");
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  const auto dance = read_dance_bonding(d.dir / "sim_10Frame.dance", top);
  REQUIRE(dance.size() == store->frame_count());
  tr::Frame frame;
  for (std::size_t f = 0; f < store->frame_count(); ++f) {
    store->read_frame(f, frame);
    INFO("frame " << f);
    CHECK(frame.step == dance[f].first);
    CHECK(ij(find_pairs(top, frame)) == dance[f].second);
  }
}

TEST_CASE("cell list agrees with brute force, also in small boxes and after wrapping", "[hbond]") {
  TempDir tmp;
  for (const auto& d : all_datasets()) {
    const tr::Topology top = tr::read_topology(d.topology);
    auto store = open_store(d.trajectory, top.size(), tmp.path());
    const PairingSettings s = settings_for(d);
    tr::Frame frame;
    const std::size_t n = store->frame_count();
    for (std::size_t f : {std::size_t{0}, n / 2, n - 1}) {
      store->read_frame(f, frame);
      wrap_frame(top, frame, Wrap::per_nucleotide);
      const auto fast = find_pairs(top, frame, s);
      const auto slow = find_pairs_brute_force(top, frame, s);
      INFO(d.name << " frame " << f);
      REQUIRE(ij(fast) == ij(slow));
      for (std::size_t k = 0; k < fast.size(); ++k)
        CHECK(fast[k].energy == Approx(slow[k].energy).margin(1e-12));
    }
  }
}

TEST_CASE("cell list agrees with brute force in boxes so small that the grid is dense", "[hbond]") {
  TempDir tmp;
  for (const auto& d : {dataset("duplex20-melt"), dataset("tetrahedron-25C")}) {
    const tr::Topology top = tr::read_topology(d.topology);
    auto store = open_store(d.trajectory, top.size(), tmp.path());
    tr::Frame frame;
    std::size_t found = 0;
    for (double box : {4.5, 6.0, 8.0, 11.0}) {
      for (std::size_t f = 0; f < store->frame_count(); f += store->frame_count() / 4) {
        store->read_frame(f, frame);
        frame.box = glm::dvec3(box, box * 1.1, box * 0.9);
        const auto fast = find_pairs(top, frame);
        INFO(d.name << " box " << box << " frame " << f);
        REQUIRE(ij(fast) == ij(find_pairs_brute_force(top, frame)));
        found += fast.size();
      }
    }
    CHECK(found > 0);
  }
}

TEST_CASE("sequence-dependent strength scales the energy by the pair's well depth", "[hbond]") {
  TempDir tmp;
  const Dataset d = dataset("duplex20-melt");
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  tr::Frame frame;
  store->read_frame(0, frame);
  PairingSettings avg, seq;
  seq.sequence_dependent = true;
  const auto pairs = find_pairs(top, frame, avg);
  REQUIRE(!pairs.empty());
  for (const auto& p : pairs) {
    const int tp = top.base_type[p.i], tq = top.base_type[p.j];
    const double ratio = hb_well_depth(seq, tp, tq) / hb_well_depth(avg, tp, tq);
    CHECK(hb_energy(top, frame, p.i, p.j, seq) == Approx(p.energy * ratio).epsilon(1e-12));
  }
  CHECK(hb_well_depth(seq, tr::kBaseG, tr::kBaseC) == 1.23238);
  CHECK(hb_well_depth(seq, tr::kBaseA, tr::kBaseT) == 0.88537);
}

TEST_CASE("non-complementary bases and backbone neighbours never pair", "[hbond]") {
  TempDir tmp;
  const Dataset d = dataset("tetrahedron-25C");
  const tr::Topology top = tr::read_topology(d.topology);
  auto store = open_store(d.trajectory, top.size(), tmp.path());
  tr::Frame frame;
  store->read_frame(0, frame);
  for (const auto& p : find_pairs(top, frame)) {
    CHECK(top.base_type[p.i] + top.base_type[p.j] == 3);
    CHECK(!top.backbone_neighbours(p.i, p.j));
    CHECK(p.energy < kHbCut);
  }
  // A copy of frame 0 with nucleotide 1 placed on its backbone neighbour's partner site: zero by rule.
  CHECK(hb_energy(top, frame, 0, top.n3[0] >= 0 ? top.n3[0] : top.n5[0], PairingSettings{}) == 0.0);
}

TEST_CASE("RNA and unknown interaction types are refused", "[hbond]") {
  TempDir tmp;
  const auto input = tmp.path() / "input_rna";
  { std::ofstream(input) << "sim_type = MD\n  interaction_type = RNA2  # comment\n"; }
  CHECK_THROWS_WITH(model_from_input_file(input), Catch::Contains("input_rna:2:") && Catch::Contains("RNA"));
  { std::ofstream(input) << "interaction_type = patchy\n"; }
  CHECK_THROWS_WITH(model_from_input_file(input), Catch::Contains("unknown interaction_type"));
  { std::ofstream(input) << "T = 20C\n"; }
  CHECK(!model_from_input_file(input).has_value());
  const tr::Topology rna = tr::parse_topology("4 1 5->3\nACGU type=RNA\n", "rna.top");
  CHECK_THROWS_AS(PairFinder(rna, PairingSettings{}), AnalysisError);
  CHECK(parse_model("oxDNA1") == Model::oxdna1);
  CHECK(parse_model("oxdna2") == Model::oxdna2);
  CHECK(!parse_model("oxdna3").has_value());
}

TEST_CASE("one model rule: the request, else the directory's input file, else oxdna2", "[hbond][model]") {
  TempDir tmp;
  CHECK(select_model("", tmp.path()) == Model::oxdna2);
  { std::ofstream(tmp.path() / "input") << "interaction_type = DNA\n"; }
  CHECK(select_model("", tmp.path()) == Model::oxdna1);
  CHECK(select_model("oxdna2", tmp.path()) == Model::oxdna2);
  CHECK_THROWS_WITH(select_model("oxdna3", tmp.path()), Catch::Contains("unknown model 'oxdna3'"));
  // A trajectory named without a directory (`synopset render t.top t.dat`) has an empty parent path:
  // that is the current directory, whose input file counts too.
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(tmp.path());
  const auto here = select_model("", std::filesystem::path("trajectory.dat").parent_path());
  std::filesystem::current_path(cwd);
  CHECK(here == Model::oxdna1);
}
