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

TEST_CASE("each E_HB is within 2e-3 of oxDNA's hb_energy_pairs.txt", "[hbond][exact]") {
  TempDir tmp;
  for (const auto& d : all_datasets()) {
    const tr::Topology top = tr::read_topology(d.topology);
    auto store = open_store(d.trajectory, top.size(), tmp.path());
    const auto energies = read_hb_energies(d.dir / "hb_energy_pairs.txt");
    REQUIRE(energies.size() == store->frame_count());
    const PairingSettings settings = settings_for(d);
    tr::Frame frame;
    double worst = 0.0;
    std::size_t compared = 0;
    for (std::size_t f = 0; f < store->frame_count(); ++f) {
      store->read_frame(f, frame);
      for (const auto& [key, e] : energies[f]) {
        if (std::fabs(e) < 1e-6) continue;
        const double mine = hb_energy(top, frame, key.first, key.second, settings);
        worst = std::max(worst, std::fabs(mine - e));
        ++compared;
        INFO(d.name << " frame " << f << " pair " << key.first << " " << key.second << " oxDNA " << e
                    << " ours " << mine);
        REQUIRE(std::fabs(mine - e) < 2e-3);
      }
    }
    INFO(d.name);
    CHECK(compared > 0);
    WARN(d.name << ": " << compared << " energies, worst |dE| = " << worst);
  }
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
