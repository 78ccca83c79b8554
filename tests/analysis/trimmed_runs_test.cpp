// The committed trimmed oxDNA runs (tests/data/oxdna-runs): real data that a plain clone always has. Steps,
// pairs and HB energies against oxDNA's own output for every frame (the full runs: hbond_test.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/analysis/synopbond_rows.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "test_data.hpp"
#include "test_support.hpp"

using namespace synopset::analysis;
using namespace synopset::analysis::test;
namespace tr = synopset::trajectory;

namespace {

struct Trimmed {
  std::string name, top;
  std::size_t frames;
};

const std::vector<Trimmed> kRuns = {
    {"duplex20-melt", "generated.top", 60},
    {"hairpin-vmmc", "initial.top", 120},
    {"duplex20-pbc", "new_generated.top", 40},
    {"tetrahedron-25C", "tetra.top", 8},
};

}  // namespace

TEST_CASE("trimmed oxDNA runs: steps, pairs and HB energies equal oxDNA's in every frame",
          "[hbond][trimmed]") {
  TempDir tmp;
  for (const auto& run : kRuns) {
    SECTION(run.name) {
      const fs::path dir = synopset::test::fixtures("oxdna-runs/" + run.name);
      const tr::Topology top = tr::read_topology(dir / run.top);
      auto store = open_store(dir / "trajectory.dat", top.size(), tmp.path());
      const auto steps = frame_steps(dir / "frame_steps.txt");
      const auto truth = read_hb_truth(dir / "hb_truth.txt");
      const auto energies = read_hb_energies(dir / "hb_energy_pairs.txt");
      REQUIRE(store->frame_count() == run.frames);
      REQUIRE(steps.size() == run.frames);
      REQUIRE(truth.size() == run.frames);
      REQUIRE(energies.size() == run.frames);
      PairingSettings settings;
      settings.model = model_from_directory(dir).value_or(Model::oxdna2);
      PairFinder finder(top, settings);
      tr::Frame frame;
      std::vector<Pair> pairs;
      std::size_t total_pairs = 0;
      for (std::size_t f = 0; f < run.frames; ++f) {
        INFO(run.name << " frame " << f);
        REQUIRE(store->step(f) == steps[f]);
        store->read_frame(f, frame);
        finder.find_into(frame, pairs);
        REQUIRE(ij(pairs) == truth[f]);
        total_pairs += pairs.size();
        for (const auto& [key, e] : energies[f])
          if (std::fabs(e) >= 1e-6)
            REQUIRE(std::fabs(hb_energy(top, frame, key.first, key.second, settings) - e) < 2e-3);
      }
      CHECK(total_pairs > 0);
    }
  }
}

TEST_CASE("the SynopBond rows writer: CSV and JSON rows of the same frames, steps from the trajectory",
          "[synopbond][rows]") {
  TempDir tmp;
  const fs::path dir = synopset::test::fixtures("oxdna-runs/duplex20-melt");
  const tr::Topology top = tr::read_topology(dir / "generated.top");
  auto store = open_store(dir / "trajectory.dat", top.size(), tmp.path());
  BondTableOptions o;
  o.cache_dir = tmp.path();
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(1);
  SynopBondTable table(*store, top, infer_design(*store, top, o.settings), o);
  table.run();
  std::ostringstream csv, rows;
  write_synopbond_csv(table, 2, 4, csv);
  write_synopbond_json_rows(table, 2, 4, rows);
  StrandCounts c2, c3;
  REQUIRE(table.counts(2, c2));
  REQUIRE(table.counts(3, c3));
  const auto csv_row = [&](std::size_t f, const StrandCounts& c) {
    return std::to_string(f) + "," + std::to_string(store->step(f)) + "," + std::to_string(c.bonded[0]) +
           "," + std::to_string(c.bonded[1]) + "\n";
  };
  CHECK(csv.str() == "frame,step,s1,s2\n" + csv_row(2, c2) + csv_row(3, c3));
  const auto json_row = [&](std::size_t f, const StrandCounts& c) {
    return "{\"frame\":" + std::to_string(f) + ",\"step\":" + std::to_string(store->step(f)) +
           ",\"bonded\":[" + std::to_string(c.bonded[0]) + "," + std::to_string(c.bonded[1]) +
           "],\"correct\":[" + std::to_string(c.correct[0]) + "," + std::to_string(c.correct[1]) +
           "],\"incorrect\":[" + std::to_string(c.bonded[0] - c.correct[0]) + "," +
           std::to_string(c.bonded[1] - c.correct[1]) + "]}";
  };
  CHECK(rows.str() == "[\n" + json_row(2, c2) + ",\n" + json_row(3, c3) + "\n]");
  std::ostringstream empty;
  write_synopbond_json_rows(table, 5, 5, empty);
  CHECK(empty.str() == "[\n]");
}

TEST_CASE("the compressed oxDNA run (trajectory.zst.dat, copied whole): steps and pairs equal oxDNA's",
          "[hbond][trimmed][zstd]") {
  TempDir tmp;
  const fs::path dir = synopset::test::fixtures("oxdna-runs/duplex20-zstd-85C");
  const tr::Topology top = tr::read_topology(dir / "generated.top");
  auto store = open_store(dir / "trajectory.zst.dat", top.size(), tmp.path());
  const auto steps = frame_steps(dir / "frame_steps.txt");
  const auto truth = read_hb_truth(dir / "hb_truth.txt");
  REQUIRE(store->frame_count() == 100);
  REQUIRE(steps.size() == 100);
  REQUIRE(truth.size() == 100);
  CHECK(store->tail_warning().empty());
  PairingSettings settings;
  settings.model = model_from_directory(dir).value_or(Model::oxdna2);
  CHECK(settings.model == Model::oxdna2);
  PairFinder finder(top, settings);
  tr::Frame frame;
  std::vector<Pair> pairs;
  for (std::size_t f = 0; f < 100; ++f) {
    INFO("frame " << f);
    REQUIRE(store->step(f) == steps[f]);
    store->read_frame(f, frame);
    finder.find_into(frame, pairs);
    REQUIRE(ij(pairs) == truth[f]);
  }
  CHECK(truth.front().size() == 18);
}
