// A served dataset when its files change in place or are bad (issue 14): shrink, same-size corruption,
// deletion, manifest paths leaving the directory, and what /api/datasets publishes about errors.
#include <fstream>
#include <memory>

#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "temp_dir.hpp"
#include "test_data.hpp"

using namespace synopset::net;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The server log while it lives (warnings and up).
struct LogCapture {
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink =
      std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(256);
  LogCapture() { spdlog::default_logger()->sinks().push_back(sink); }
  ~LogCapture() { spdlog::default_logger()->sinks().pop_back(); }
  std::size_t count(const std::string& text) const {
    std::size_t n = 0;
    for (const auto& line : sink->last_formatted()) n += line.find(text) != std::string::npos;
    return n;
  }
  std::string all() const {
    std::string out;
    for (const auto& line : sink->last_formatted()) out += line;
    return out;
  }
};

/// A copy of the Snodin sample, served through handle_request (no sockets), its table computed.
struct SnodinCopy {
  synopset::testing::TempDir tmp;
  fs::path dir = tmp.path() / "snodin";
  fs::path traj = dir / "trajectory_sim_10Frame.dat";
  std::string text;
  DatasetRegistry registry;
  Metrics metrics;
  ApiContext ctx{registry, metrics, {}};
  std::shared_ptr<Dataset> dataset;
  SnodinCopy() {
    fs::copy(synopset::test::shared_data("snodin-plane-37C"), dir);
    text = read_text(traj);
    DatasetOptions o;
    o.cache_dir = tmp.path() / "cache";
    o.budget = std::make_shared<synopset::parallel::ThreadBudget>(2);
    dataset = std::make_shared<Dataset>(discover_dataset(dir), o);
    registry.add(dataset);
    registry.start_all();
    REQUIRE(dataset->wait_ready(std::chrono::seconds(120)));
    REQUIRE(dataset->table()->wait(std::chrono::seconds(120)));
  }
  json status() {
    auto r = handle_request({"GET", "/api/datasets/" + dataset->id()}, ctx);
    REQUIRE(std::holds_alternative<HttpResponse>(r));
    return json::parse(std::get<HttpResponse>(r).body);
  }
  void rewrite(const std::string& content) {
    std::ofstream(traj, std::ios::binary | std::ios::trunc) << content;
  }
};

}  // namespace

TEST_CASE("a shrunk trajectory is logged as re-indexed, not as new frames", "[net][faults]") {
  SnodinCopy s;
  LogCapture log;
  s.rewrite(s.text.substr(0, s.text.find("t = 5000")));
  CHECK(s.dataset->refresh() == 0);  // used to answer 4 ("4 new frames")
  CHECK(s.dataset->frame_count() == 4);
  CHECK(log.count("shrank") == 1);
  CHECK(log.count("4 frames (was 10)") == 1);
  REQUIRE(s.dataset->table()->wait(std::chrono::seconds(60)));
  CHECK(s.dataset->table()->frames_total() == 4);
}

TEST_CASE("a same-size corruption is logged once and the table recomputed", "[net][faults]") {
  SnodinCopy s;
  LogCapture log;
  const auto old_table = s.dataset->table();
  std::string bad = s.text;
  bad[bad.find("t = 10000") + 4] = 'x';  // the last frame's step: the file cannot be indexed again
  s.rewrite(bad);
  for (int k = 0; k < 3; ++k) CHECK_NOTHROW(s.dataset->refresh());  // used to throw every time
  INFO(log.all());
  CHECK(log.count("refresh:") == 1);
  CHECK(s.dataset->table() != old_table);  // the old one kept the pre-corruption counts of frame 9
  s.dataset->table()->wait(std::chrono::seconds(60));
  CHECK_FALSE(s.dataset->table()->frame_done(9));
  const json st = s.status();
  CHECK_THAT(st["progress"]["bonds"]["error"].get<std::string>(),
             Catch::StartsWith("trajectory_sim_10Frame.dat:") && Catch::Contains("frame 9"));
  CHECK(st["progress"].contains("warning"));
  s.rewrite(s.text);  // repaired: served as before, the warning gone, frame 9 counted again
  CHECK(s.dataset->refresh() == 0);
  CHECK_FALSE(s.status()["progress"].contains("warning"));
  REQUIRE(s.dataset->table()->wait(std::chrono::seconds(60)));
  CHECK(s.dataset->table()->frame_done(9));
}

TEST_CASE("a deleted trajectory is marked gone, and ready again when it is back", "[net][faults]") {
  SnodinCopy s;
  LogCapture log;
  fs::remove(s.traj);
  CHECK(s.dataset->refresh() == 0);
  CHECK(s.dataset->refresh() == 0);
  CHECK(s.status()["progress"]["phase"] == "gone");
  CHECK(log.count("was deleted") == 1);
  CHECK(s.dataset->frame_bonds(9).pairs.size() > 0);  // still served from the open file
  s.rewrite(s.text);
  s.dataset->refresh();
  CHECK(s.status()["progress"]["phase"] == "ready");
  CHECK(s.dataset->frame_count() == 10);
}

TEST_CASE("manifest paths stay inside the dataset directory unless allowed", "[net][faults]") {
  synopset::testing::TempDir tmp;
  const fs::path shared = synopset::test::shared_data("snodin-plane-37C");
  fs::create_directories(tmp.path() / "ds");
  fs::copy_file(shared / "generated.top", tmp.path() / "ds" / "generated.top");
  fs::copy_file(shared / "trajectory_sim_10Frame.dat", tmp.path() / "elsewhere.dat");
  fs::copy_file(shared / "trajectory_sim_10Frame.dat", tmp.path() / "ds" / "traj.dat");
  fs::create_directories(tmp.path() / "ds" / "a");
  for (const std::string& traj : std::vector<std::string>{
           "../elsewhere.dat", (tmp.path() / "elsewhere.dat").string(), "a/../../elsewhere.dat"}) {
    std::ofstream(tmp.path() / "ds" / "dataset.json")
        << json{{"topology", "generated.top"}, {"trajectory", traj}}.dump();
    CHECK_THROWS_WITH(discover_dataset(tmp.path() / "ds"),
                      Catch::Contains("dataset.json") && Catch::Contains("'trajectory' points outside"));
    CHECK(discover_dataset(tmp.path() / "ds", true).trajectory.filename() == "elsewhere.dat");
  }
  std::ofstream(tmp.path() / "ds" / "dataset.json")
      << json{{"topology", "./generated.top"}, {"trajectory", "a/../traj.dat"}}.dump();
  CHECK_NOTHROW(discover_dataset(tmp.path() / "ds"));
}

TEST_CASE("/api/datasets publishes basename:line: message, never file text", "[net][faults]") {
  synopset::testing::TempDir tmp;
  const fs::path shared = synopset::test::shared_data("snodin-plane-37C");
  const fs::path dir = tmp.path() / "ds";
  fs::create_directories(dir);
  fs::copy_file(shared / "trajectory_sim_10Frame.dat", dir / "traj.dat");
  std::string top = read_text(shared / "generated.top");
  const std::size_t row4 = [&] {
    std::size_t p = 0;
    for (int k = 0; k < 4; ++k) p = top.find('\n', p) + 1;
    return p;
  }();
  top.insert(row4, "SECRET-PASSWORD ");
  std::ofstream(dir / "generated.top") << top;
  LogCapture log;
  DatasetRegistry registry;
  Metrics metrics;
  ApiContext ctx{registry, metrics, {}};
  DatasetOptions o;
  o.cache_dir = tmp.path() / "cache";
  registry.add(std::make_shared<Dataset>(discover_dataset(dir), o));
  registry.start_all();
  CHECK_FALSE(registry.all()[0]->wait_ready(std::chrono::seconds(60)));
  auto r = handle_request({"GET", "/api/datasets"}, ctx);
  REQUIRE(std::holds_alternative<HttpResponse>(r));
  const std::string body = std::get<HttpResponse>(r).body;
  const std::string error = json::parse(body)["datasets"][0]["progress"]["error"];
  CHECK(error == "generated.top:5: expected 'strand base n3 n5'");
  CHECK(body.find("SECRET") == std::string::npos);
  CHECK(body.find(tmp.path().string()) == std::string::npos);
  CHECK(log.count("SECRET-PASSWORD") == 1);  // the full text is in the server log
  CHECK(public_error("/a/b/t.dat:12: frame 3: not a number in row 2: 'x1'") ==
        "t.dat:12: frame 3: not a number in row 2");
  CHECK(public_error("/a/b/t.top:2: unknown base 'Q'") == "t.top:2: unknown base");
}
