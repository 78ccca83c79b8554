// REST `compare` against figures computed here from each run's own `synopbond` and `strands` answers:
// two assembly demos with different seeds, an assembly against a disassembly, refusals.
#include <cmath>
#include <future>
#include <map>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "synopset/net/http_types.hpp"
#include "temp_dir.hpp"

using namespace synopset;
using namespace synopset::net;
using nlohmann::json;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

struct Runs {
  testing::TempDir tmp;
  DatasetRegistry registry;
  Metrics metrics;
  ApiContext ctx{registry, metrics, tmp.path() / "web"};

  /// A demo run of `kind` in directory `id`, served from a cache of its own.
  void add(const std::string& id, demo::Kind kind, std::uint64_t seed, std::size_t frames,
           std::size_t nucleotides = 96, std::shared_ptr<parallel::ThreadBudget> budget = {}) {
    demo::DemoOptions o;
    o.nucleotides = nucleotides;
    o.frames = frames;
    o.kind = kind;
    o.seed = seed;
    o.first_step = seed * 500;  // the runs start at different steps
    demo::write_demo(tmp.path() / id, o);
    DatasetOptions d;
    d.cache_dir = tmp.path() / ("cache-" + id);
    if (budget) d.budget = budget;
    registry.add(std::make_shared<Dataset>(discover_dataset(tmp.path() / id), d));
  }
  void start_and_wait() {
    registry.start_all();
    for (const auto& d : registry.all()) {
      REQUIRE(d->wait_ready(120s));
      REQUIRE(d->table()->wait(120s));
    }
  }
  HttpResponse get(const std::string& target) {
    auto r = handle_request({"GET", target}, ctx);
    REQUIRE(std::holds_alternative<HttpResponse>(r));
    return std::get<HttpResponse>(r);
  }
  json get_json(const std::string& target) {
    const auto r = get(target);
    INFO(target << ": " << r.body.substr(0, 300));
    REQUIRE(r.status == 200);
    return json::parse(r.body);
  }
};

// One run as its own REST answers give it.
struct Rows {
  std::vector<std::int64_t> steps;
  std::vector<std::vector<double>> bonded, correct;  // per frame, per strand
  std::vector<double> lengths;
  double designed = 0;
};

Rows rows_of(Runs& runs, const std::string& id) {
  const auto sb = runs.get_json("/api/datasets/" + id + "/synopbond");
  const auto strands = runs.get_json("/api/datasets/" + id + "/strands");
  Rows r;
  for (const auto& l : sb.at("strand_lengths")) r.lengths.push_back(l.get<double>());
  for (const auto& s : strands.at("strands")) r.designed += s.at("designed").get<double>();
  for (const auto& f : sb.at("frames")) {
    r.steps.push_back(f.at("step").get<std::int64_t>());
    r.bonded.push_back(f.at("bonded").get<std::vector<double>>());
    r.correct.push_back(f.at("correct").get<std::vector<double>>());
  }
  return r;
}

double clock_of(const Rows& r, std::size_t f, bool fraction) {
  if (!fraction) return double(r.steps[f]);
  const double span = double(r.steps.back() - r.steps.front());
  return span == 0 ? 0.0 : double(r.steps[f] - r.steps.front()) / span;
}

double correct_fraction(const Rows& r, std::size_t f) {
  double c = 0;
  for (double x : r.correct[f]) c += x;
  return c / r.designed;
}

// The expected milestone steps, from the rows: first reaching (assembly) or falling below (disassembly).
json expected_milestones(const Rows& r) {
  json m;
  const double start = correct_fraction(r, 0), end = correct_fraction(r, r.steps.size() - 1);
  for (int pct : {25, 50, 75}) {
    json at = nullptr;
    for (std::size_t f = 0; f < r.steps.size() && start != end && at.is_null(); ++f) {
      const bool reached = correct_fraction(r, f) >= pct / 100.0 - 1e-12;
      if (reached == (end > start)) at = r.steps[f];
    }
    m[std::to_string(pct)] = at;
  }
  return m;
}

// Checks one run's part of every bucket: its frames are those whose clock lies in the bucket, and the
// means are over them.
void check_run(const json& buckets, std::size_t run, const Rows& r, bool fraction) {
  for (std::size_t k = 0; k < buckets.size(); ++k) {
    const auto& b = buckets[k];
    const double lo = b.at("clock_from"), hi = b.at("clock_to");
    const bool last = k + 1 == buckets.size();
    std::vector<std::size_t> in;
    for (std::size_t f = 0; f < r.steps.size(); ++f) {
      const double c = clock_of(r, f, fraction);
      if (c >= lo && (c < hi || (last && c == hi))) in.push_back(f);
    }
    INFO("bucket " << k << " run " << run);
    if (in.empty()) {
      CHECK(b.at("frames")[run].is_null());
      CHECK(b.at("bonded")[run].is_null());
      continue;
    }
    CHECK(b.at("frames")[run] == json{in.front(), in.back() + 1});
    for (std::size_t s = 0; s < r.lengths.size(); ++s) {
      double bonded = 0, correct = 0;
      for (auto f : in) bonded += r.bonded[f][s] / r.lengths[s], correct += r.correct[f][s] / r.lengths[s];
      CHECK(b.at("bonded")[run][s].get<double>() == Approx(bonded / in.size()).margin(1e-12));
      CHECK(b.at("correct")[run][s].get<double>() == Approx(correct / in.size()).margin(1e-12));
    }
  }
}

void check_comparison(Runs& runs, const std::string& a, const std::string& b, bool fraction,
                      std::size_t buckets) {
  const auto ra = rows_of(runs, a), rb = rows_of(runs, b);
  const auto c = runs.get_json("/api/compare?datasets=" + a + "," + b +
                               "&buckets=" + std::to_string(buckets) + (fraction ? "&clock=fraction" : ""));
  CHECK(c.at("datasets") == json{a, b});
  CHECK(c.at("clock") == (fraction ? "fraction" : "step"));
  const auto& bk = c.at("buckets");
  REQUIRE(bk.size() == buckets);
  const double lo = fraction ? 0.0 : double(ra.steps.front()), hi = fraction ? 1.0 : double(ra.steps.back());
  for (std::size_t k = 0; k < buckets; ++k) {
    CHECK(bk[k].at("clock_from").get<double>() == lo + (hi - lo) * double(k) / double(buckets));
    if (k + 1 < buckets) CHECK(bk[k].at("clock_to") == bk[k + 1].at("clock_from"));
  }
  CHECK(bk.back().at("clock_to").get<double>() == hi);
  check_run(bk, 0, ra, fraction);
  check_run(bk, 1, rb, fraction);
  for (const auto& x : bk) {
    if (x.at("bonded")[0].is_null() || x.at("bonded")[1].is_null()) {
      CHECK(x.at("diff")[0].is_null());
      continue;
    }
    for (std::size_t s = 0; s < ra.lengths.size(); ++s)
      CHECK(x.at("diff")[0][s].get<double>() ==
            Approx(x.at("bonded")[1][s].get<double>() - x.at("bonded")[0][s].get<double>()).margin(1e-12));
  }
  CHECK(c.at("milestones").at(a) == expected_milestones(ra));
  CHECK(c.at("milestones").at(b) == expected_milestones(rb));
}

}  // namespace

TEST_CASE("REST compare equals figures computed from each run's own synopbond rows", "[net][rest][compare]") {
  Runs runs;
  runs.add("asm1", demo::Kind::kAssembly, 1, 60);
  runs.add("asm2", demo::Kind::kAssembly, 2, 45);  // shorter: by step it ends before asm1
  runs.add("dis1", demo::Kind::kDisassembly, 1, 60);
  runs.start_and_wait();
  SECTION("two assembly seeds by step") {
    check_comparison(runs, "asm1", "asm2", false, 7);
  }
  SECTION("two assembly seeds by fraction") {
    check_comparison(runs, "asm2", "asm1", true, 10);
  }
  SECTION("assembly against disassembly, default buckets") {
    check_comparison(runs, "asm1", "dis1", false, 100);
    const auto c = runs.get_json("/api/compare?datasets=asm1,dis1");
    CHECK(c.at("buckets").size() == 100);
    CHECK(c.at("runs")[0].at("direction") == "assembly");
    CHECK(c.at("runs")[1].at("direction") == "disassembly");
    // The demo's runs go all the way: every milestone is reached, in order.
    const auto& m = c.at("milestones");
    CHECK(m.at("asm1").at("25").get<std::int64_t>() <= m.at("asm1").at("75").get<std::int64_t>());
    CHECK(m.at("dis1").at("75").get<std::int64_t>() <= m.at("dis1").at("25").get<std::int64_t>());
  }
  SECTION("CSV has one line per bucket, run and strand, as the JSON") {
    const auto j = runs.get_json("/api/compare?datasets=asm1,dis1&buckets=3");
    const auto csv = runs.get("/api/compare?datasets=asm1,dis1&buckets=3&format=csv");
    CHECK(csv.content_type == "text/csv");
    const std::size_t strands = j.at("runs")[0].at("strand_lengths").size();
    std::istringstream in(csv.body);
    std::string line;
    std::getline(in, line);
    CHECK(line == "bucket,clock_from,clock_to,dataset,frame_from,frame_to,strand,bonded,correct,diff");
    std::size_t lines = 0;
    while (std::getline(in, line)) {
      const std::size_t k = lines / (2 * strands), r = lines / strands % 2, s = lines % strands;
      std::vector<std::string> cell;
      std::istringstream cells(line);
      for (std::string x; std::getline(cells, x, ',');) cell.push_back(x);
      if (line.back() == ',') cell.push_back("");
      REQUIRE(cell.size() == 10);
      CHECK(cell[3] == (r == 0 ? "asm1" : "dis1"));
      CHECK(std::stod(cell[7]) == j.at("buckets")[k].at("bonded")[r][s].get<double>());
      CHECK(cell[9].empty() == (r == 0));
      if (r == 1) CHECK(std::stod(cell[9]) == j.at("buckets")[k].at("diff")[0][s].get<double>());
      ++lines;
    }
    CHECK(lines == 3 * 2 * strands);
  }
}

TEST_CASE("REST compare refuses what it cannot compare and bad queries", "[net][rest][compare]") {
  Runs runs;
  runs.add("small", demo::Kind::kAssembly, 1, 12);
  runs.add("small2", demo::Kind::kAssembly, 2, 12);
  runs.add("large", demo::Kind::kAssembly, 1, 12, 400);
  runs.start_and_wait();
  const auto strands = [&](const std::string& id) {
    return runs.get_json("/api/datasets/" + id).at("strands").get<std::size_t>();
  };
  REQUIRE(strands("small") != strands("large"));
  const auto refused = runs.get("/api/compare?datasets=small,large");
  CHECK(refused.status == 400);
  const auto e = json::parse(refused.body).at("error");
  CHECK(e.at("code") == "not_comparable");
  const auto msg = e.at("message").get<std::string>();
  CHECK(msg.find("'small' has " + std::to_string(strands("small")) + " strands") != std::string::npos);
  CHECK(msg.find("'large' has " + std::to_string(strands("large")) + " strands") != std::string::npos);
  const std::map<std::string, std::pair<int, std::string>> bad = {
      {"/api/compare", {400, "bad_query"}},
      {"/api/compare?datasets=small", {400, "bad_query"}},
      {"/api/compare?datasets=small,small", {400, "bad_query"}},
      {"/api/compare?datasets=small,", {400, "bad_dataset_id"}},
      {"/api/compare?datasets=small,..", {400, "bad_dataset_id"}},
      {"/api/compare?datasets=a,b,c,d,e", {400, "bad_query"}},
      {"/api/compare?datasets=small,nope", {404, "not_found"}},
      {"/api/compare?datasets=small,small2&clock=frame", {400, "bad_query"}},
      {"/api/compare?datasets=small,small2&buckets=0", {400, "bad_query"}},
      {"/api/compare?datasets=small,small2&buckets=10001", {400, "bad_query"}},
      {"/api/compare?datasets=small,small2&buckets=x", {400, "bad_query"}},
      {"/api/compare?datasets=small,small2&format=xml", {400, "bad_query"}},
  };
  for (const auto& [target, want] : bad) {
    INFO(target);
    const auto r = runs.get(target);
    CHECK(r.status == want.first);
    CHECK(json::parse(r.body).at("error").at("code") == want.second);
  }
  CHECK(runs.get("/api/compare?datasets=small,small2&buckets=10000").status == 200);
}

TEST_CASE("REST compare asks to retry while a run's table is being computed", "[net][rest][compare]") {
  Runs runs;
  runs.add("done", demo::Kind::kAssembly, 1, 30);
  // The other run's background work has one worker, which a task here holds once the run is loaded.
  auto budget = std::make_shared<parallel::ThreadBudget>(1);
  runs.add("busy", demo::Kind::kAssembly, 2, 30, 96, budget);
  runs.registry.start_all();
  // Behind the run's load on its one worker: the table's batches, posted by the load, queue behind it.
  std::promise<void> release;
  budget->post([gate = release.get_future().share()] { gate.wait(); });
  REQUIRE(runs.registry.find("done")->wait_ready(120s));
  REQUIRE(runs.registry.find("done")->table()->wait(120s));
  REQUIRE(runs.registry.find("busy")->wait_ready(120s));
  REQUIRE_FALSE(runs.registry.find("busy")->table()->complete());
  const auto r = runs.get("/api/compare?datasets=done,busy");
  CHECK(r.status == 503);
  CHECK(json::parse(r.body).at("error").at("code") == "bonds_incomplete");
  const auto retry = std::find_if(r.headers.begin(), r.headers.end(),
                                  [](const auto& h) { return h.first == "Retry-After"; });
  REQUIRE(retry != r.headers.end());
  CHECK(retry->second == "1");
  release.set_value();
  REQUIRE(runs.registry.find("busy")->table()->wait(120s));
  CHECK(runs.get("/api/compare?datasets=done,busy").status == 200);
}
