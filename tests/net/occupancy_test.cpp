// `GET /api/datasets/{id}/occupancy` (issue 22 item 4) through handle_request: the counts against the
// frames' own statuses, the wrong partners of duplex20-melt's misbonds, CSV and the oxView overlay, errors.
#include <catch2/catch.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_server.hpp"
#include "test_data.hpp"

using nlohmann::json;
using synopset::testing::RunServer;

namespace {

/// Per nucleotide over frames [from, to), from each frame's `/bonds` statuses and pairs: frames correct,
/// incorrect (incorrect or single_bonded), and how often it is incorrect with each partner (its only
/// partner when it has one; these runs have no nucleotide in two pairs, checked).
struct Counted {
  std::vector<int> correct, incorrect;
  std::vector<std::map<int, int>> wrong;
};

Counted count_frames(RunServer& s, std::size_t from, std::size_t to) {
  Counted c{std::vector<int>(40, 0), std::vector<int>(40, 0), std::vector<std::map<int, int>>(40)};
  for (std::size_t f = from; f < to; ++f) {
    const auto b = s.get_json(s.base + "/frames/" + std::to_string(f) + "/bonds");
    std::vector<int> partner(40, -1);
    for (const auto& p : b["pairs"]) {
      const int i = p[0], j = p[1];
      REQUIRE(partner[i] < 0);
      REQUIRE(partner[j] < 0);
      partner[i] = j;
      partner[j] = i;
    }
    for (std::size_t i = 0; i < 40; ++i) {
      const std::string st = b["status"][i];
      c.correct[i] += st == "correct";
      const bool wrong = st == "incorrect" || st == "single_bonded";
      c.incorrect[i] += wrong;
      if (wrong) ++c.wrong[i][partner[i]];
    }
  }
  return c;
}

int most_frequent(const std::map<int, int>& n) {
  int best = 0, who = -1;
  for (const auto& [j, k] : n)
    if (k > best) best = k, who = j;
  return who;
}

}  // namespace

TEST_CASE("occupancy: fractions of the frames' statuses over the default and other ranges",
          "[net][occupancy]") {
  RunServer s("duplex20-melt");  // 60 frames
  REQUIRE(s.dataset->table()->wait(std::chrono::seconds(60)));
  const auto all = s.get_json(s.base + "/occupancy");
  CHECK(all["from"] == 0);
  CHECK(all["to"] == 60);
  CHECK_FALSE(all.contains("wrong_partner"));  // only when asked for
  for (const auto& [from, to] :
       std::vector<std::pair<std::size_t, std::size_t>>{{0, 60}, {7, 31}, {59, 60}}) {
    const auto o =
        s.get_json(s.base + "/occupancy?from=" + std::to_string(from) + "&to=" + std::to_string(to));
    const Counted c = count_frames(s, from, to);
    const double n = static_cast<double>(to - from);
    REQUIRE(o["correct"].size() == 40);
    for (std::size_t i = 0; i < 40; ++i) {
      INFO("[" << from << ", " << to << ") nucleotide " << i);
      CHECK(o["correct"][i].get<double>() == Approx(c.correct[i] / n));
      CHECK(o["incorrect"][i].get<double>() == Approx(c.incorrect[i] / n));
      CHECK(o["bonded"][i].get<double>() == Approx((c.correct[i] + c.incorrect[i]) / n));
    }
  }
  CHECK(s.get_json(s.base + "/occupancy?to=1000")["to"] == 60);  // clipped to the frames
}

TEST_CASE("occupancy: CSV, the oxView overlay and bad queries", "[net][occupancy]") {
  RunServer s("duplex20-melt");
  const auto o = s.get_json(s.base + "/occupancy?from=2&to=9&wrong_partner=true");
  const auto csv = s.get(s.base + "/occupancy?from=2&to=9&format=csv&wrong_partner=true");
  REQUIRE(csv.status == 200);
  CHECK(csv.content_type == "text/csv");
  std::istringstream in(csv.body);
  std::string line;
  std::getline(in, line);
  CHECK(line == "nucleotide,correct,incorrect,bonded,wrong_partner");
  std::size_t rows = 0;
  for (; std::getline(in, line); ++rows) {
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 5);
    CHECK(v[0] == rows);
    CHECK(v[1] == Approx(o["correct"][rows].get<double>()));
    CHECK(v[3] == Approx(o["bonded"][rows].get<double>()));
    CHECK(v[4] == o["wrong_partner"][rows].get<int>());
  }
  CHECK(rows == 40);
  // The overlay is what oxView loads: one key, one value per nucleotide, no meta.
  const auto overlay = json::parse(s.get(s.base + "/occupancy?from=2&to=9&format=oxview").body);
  CHECK(overlay.size() == 1);
  REQUIRE(overlay.at("occupancy").size() == 40);
  CHECK(overlay["occupancy"] == o["correct"]);
  const auto code = [&](const std::string& q) {
    const auto r = s.get(s.base + "/occupancy" + q);
    CHECK(r.status == 400);
    return json::parse(r.body)["error"]["code"].get<std::string>();
  };
  CHECK(code("?from=5&to=5") == "bad_range");
  CHECK(code("?from=60") == "bad_range");
  CHECK(code("?from=-1") == "bad_query");
  CHECK(code("?format=xml") == "bad_query");
  CHECK(code("?wrong_partner=yes") == "bad_query");
}

TEST_CASE("occupancy: duplex20-melt's misbonds and their partners (full run)", "[net][occupancy][exact]") {
  RunServer s("duplex20-melt", {}, synopset::test::shared_data("oxdna-runs/duplex20-melt"));  // 500 frames
  REQUIRE(s.dataset->table()->wait(std::chrono::seconds(120)));
  const auto o = s.get_json(s.base + "/occupancy?from=190&to=360&wrong_partner=true");
  const auto plain = s.get_json(s.base + "/occupancy?from=190&to=360");
  const Counted c = count_frames(s, 190, 360);
  int misbonded = 0;
  for (std::size_t i = 0; i < 40; ++i) {
    INFO("nucleotide " << i);
    CHECK(o["incorrect"][i].get<double>() == Approx(c.incorrect[i] / 170.0));
    CHECK(plain["incorrect"][i] == o["incorrect"][i]);  // the table's chunks give the frames' counts
    CHECK(plain["correct"][i] == o["correct"][i]);
    CHECK(o["wrong_partner"][i].get<int>() == most_frequent(c.wrong[i]));
    misbonded += o["wrong_partner"][i].get<int>() >= 0;
  }
  CHECK(misbonded >= 6);
  CHECK(o["wrong_partner"][12] == 26);  // the 12-26 misbond of frames 198 and 199
}
