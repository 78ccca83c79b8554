// The trajectory store on the real samples in ../shared/data: frame counts, steps, boxes and rows,
// checked against an independent line-by-line reading of the same files.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"
#include "test_util.hpp"

using namespace synopset::trajectory;
using synopset::test::TempDir;

namespace {

// Frame k of a trajectory read the slow, obvious way: header values and the rows as numbers.
struct PlainFrame {
  std::int64_t step = 0;
  std::vector<double> box;
  std::vector<std::vector<double>> rows;
};

PlainFrame plain_frame(const std::string& path, std::size_t k) {
  std::ifstream in(path);
  std::string line;
  PlainFrame f;
  std::size_t seen = 0;
  bool inside = false;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string first;
    if (!(ss >> first)) continue;
    if (first == "t") {
      if (inside) break;
      if (seen++ == k) {
        inside = true;
        std::string eq;
        ss >> eq >> f.step;
      }
      continue;
    }
    if (!inside || first == "E") continue;
    if (first == "b") {
      std::string eq;
      double v;
      ss >> eq;
      while (ss >> v) f.box.push_back(v);
      continue;
    }
    std::vector<double> row{std::strtod(first.c_str(), nullptr)};
    double v;
    while (ss >> v) row.push_back(v);
    f.rows.push_back(row);
  }
  return f;
}

std::vector<std::int64_t> frame_steps(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::int64_t> steps;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::size_t k;
    std::int64_t s;
    ss >> k >> s;
    REQUIRE(k == steps.size());
    steps.push_back(s);
  }
  return steps;
}

void check_rows_match(const Frame& f, const PlainFrame& p) {
  REQUIRE(p.rows.size() == f.size());
  for (std::size_t i : {std::size_t{0}, f.size() - 1}) {
    const auto& row = p.rows[i];
    REQUIRE(row.size() == 15);
    CHECK(f.r[i].x == Approx(row[0]).margin(1e-12));
    CHECK(f.r[i].y == Approx(row[1]).margin(1e-12));
    CHECK(f.r[i].z == Approx(row[2]).margin(1e-12));
    CHECK(f.a1[i].x == Approx(row[3]).margin(1e-12));
    CHECK(f.a1[i].z == Approx(row[5]).margin(1e-12));
    CHECK(f.a3[i].x == Approx(row[6]).margin(1e-12));
    CHECK(f.a3[i].z == Approx(row[8]).margin(1e-12));
  }
}

struct Run {
  std::string dir, top, traj;
  std::size_t nucleotides, frames;
  double box;
};

}  // namespace

TEST_CASE("oxDNA runs: frame counts, steps, boxes, first and last rows", "[store][real]") {
  const std::vector<Run> runs = {
      {"duplex20-melt", "generated.top", "trajectory.dat", 40, 500, 20},
      {"hairpin-vmmc", "initial.top", "trajectory.dat", 18, 300, 50},
      {"duplex20-pbc", "new_generated.top", "trajectory.dat", 40, 300, 15},
      {"tetrahedron-25C", "tetra.top", "trajectory.dat", 240, 200, 17},
  };
  TempDir cache;
  for (const auto& run : runs) {
    SECTION(run.dir) {
      const std::string dir = synopset::test::shared_data("oxdna-runs/" + run.dir).string() + "/";
      const Topology top = read_topology(dir + run.top);
      REQUIRE(top.size() == run.nucleotides);
      StoreOptions opts;
      opts.cache_dir = cache.path();
      auto store = TrajectoryStore::open(dir + run.traj, top.size(), opts);
      const auto steps = frame_steps(dir + "frame_steps.txt");
      REQUIRE(store->frame_count() == run.frames);
      REQUIRE(steps.size() == run.frames);
      for (std::size_t k = 0; k < steps.size(); ++k) REQUIRE(store->step(k) == steps[k]);
      CHECK(store->columns() == 15);
      CHECK(store->tail_warning().empty());
      Frame f;
      for (std::size_t k : {std::size_t{0}, run.frames / 2, run.frames - 1}) {
        store->read_frame(k, f);
        const PlainFrame p = plain_frame(dir + run.traj, k);
        CHECK(f.step == steps[k]);
        CHECK(f.box.x == run.box);
        CHECK(f.box.z == run.box);
        check_rows_match(f, p);
      }
    }
  }
}

TEST_CASE("Snodin plane: 10 frames, steps 1000..10000, box 300", "[store][real]") {
  const std::string dir = synopset::test::shared_data("snodin-plane-37C").string() + "/";
  const Topology top = read_topology(dir + "generated.top");
  TempDir cache;
  StoreOptions opts;
  opts.cache_dir = cache.path();
  auto store = TrajectoryStore::open(dir + "trajectory_sim_10Frame.dat", top.size(), opts);
  REQUIRE(store->frame_count() == 10);
  for (std::size_t k = 0; k < 10; ++k) CHECK(store->step(k) == static_cast<std::int64_t>(1000 * (k + 1)));
  Frame f;
  store->read_frame(9, f);
  CHECK(f.box == glm::dvec3(300.0));
  CHECK(f.has_energy);
  CHECK(f.energy[0] < 0);
  check_rows_match(f, plain_frame(dir + "trajectory_sim_10Frame.dat", 9));
  CHECK_NOTHROW(store->validate());
  // The cache went to the temporary directory, never beside ../shared/data.
  CHECK(TrajectoryStore::cache_path(dir + "trajectory_sim_10Frame.dat", opts).parent_path() == cache.path());
  CHECK(std::filesystem::exists(TrajectoryStore::cache_path(dir + "trajectory_sim_10Frame.dat", opts)));
}
