// `GET /api/datasets/{id}/frames/{n}/pair?i&j` through handle_request (issue 22): E_HB and bonded against
// oxDNA's own energies and pair lists of the committed oxDNA runs, the terms against hbond.md's
// geometry, and the refusals.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../analysis/test_support.hpp"
#include "run_server.hpp"
#include "test_data.hpp"

using namespace synopset::net;
using nlohmann::json;
namespace an = synopset::analysis;
namespace tr = synopset::trajectory;
namespace fs = std::filesystem;

namespace {

// A served run with one more request: the pair endpoint.
struct PairServer : synopset::testing::RunServer {
  using RunServer::RunServer;
  HttpResponse get_pair(std::size_t frame, const std::string& query) {
    return get(base + "/frames/" + std::to_string(frame) + "/pair?" + query);
  }
  json pair(std::size_t frame, std::int32_t i, std::int32_t j) {
    return get_json(base + "/frames/" + std::to_string(frame) + "/pair?i=" + std::to_string(i) +
                    "&j=" + std::to_string(j));
  }
};

// hbond.md's geometry, written out here: the vectors as oxDNA holds them, r_hb with the minimum image of
// the centres, theta1 and theta4.
struct Geometry {
  double r_hb, theta1, theta4;
};
Geometry geometry(const tr::Frame& f, std::int32_t p, std::int32_t q) {
  const auto held = [&](std::int32_t i) {
    const glm::dvec3 a3 = glm::normalize(f.a3[i]), a1 = glm::normalize(f.a1[i]);
    return std::pair{glm::normalize(a1 - a3 * glm::dot(a1, a3)), a3};
  };
  const auto [a1, a3] = held(p);
  const auto [b1, b3] = held(q);
  glm::dvec3 d = f.r[q] - f.r[p];
  for (int k = 0; k < 3; ++k) d[k] -= f.box[k] * std::round(d[k] / f.box[k]);
  const glm::dvec3 r_hb = d + 0.4 * (b1 - a1);
  return {glm::length(r_hb), std::acos(std::clamp(-glm::dot(a1, b1), -1.0, 1.0)),
          std::acos(std::clamp(glm::dot(a3, b3), -1.0, 1.0))};
}

double product(const json& terms) {
  double e = terms["f1"].get<double>();
  for (const char* k : {"theta1", "theta2", "theta3", "theta4", "theta7", "theta8"})
    e *= terms[std::string("f4_") + k].get<double>();
  return e;
}

}  // namespace

TEST_CASE("pair: E_HB equals oxDNA's hb_energy_pairs and bonded its pair list, in every frame",
          "[rest][pair]") {
  std::mt19937 rng(7);
  for (const char* run : {"duplex20-melt", "duplex20-pbc", "hairpin-vmmc", "tetrahedron-25C"}) {
    SECTION(run) {
      PairServer s(run);
      const fs::path dir = synopset::test::fixtures(std::string("oxdna-runs/") + run);
      const auto energies = an::test::read_hb_energies(dir / "hb_energy_pairs.txt");
      const auto truth = an::test::read_hb_truth(dir / "hb_truth.txt");
      const auto& top = s.dataset->topology();
      const auto n = static_cast<std::int32_t>(top.size());
      REQUIRE(energies.size() == s.dataset->frame_count());
      std::size_t bonded = 0, checked = 0;
      tr::Frame f;
      for (std::size_t frame = 0; frame < energies.size(); ++frame) {
        s.dataset->store()->read_frame(frame, f);
        const std::set<std::pair<std::int32_t, std::int32_t>> paired(truth[frame].begin(),
                                                                     truth[frame].end());
        for (const auto& [ij, e] : energies[frame]) {
          // Asked in either order: the answer is the pair's, with i and j as asked.
          const bool swap = (ij.first + frame) % 2 == 1;
          const auto [i, j] = swap ? std::pair{ij.second, ij.first} : ij;
          const json r = s.pair(frame, i, j);
          INFO(run << " frame " << frame << " pair " << i << " " << j << ": " << r.dump());
          CHECK(r["i"] == i);
          CHECK(r["j"] == j);
          CHECK(r["frame"] == frame);
          CHECK(r["step"] == f.step);
          CHECK(r["threshold"] == -0.1);
          CHECK(r["model"] == (std::string(run) == "hairpin-vmmc" ? "oxdna1" : "oxdna2"));
          CHECK(std::fabs(r["e_hb"].get<double>() - e) < 2e-3);
          CHECK(r["bonded"] == (paired.count(ij) == 1));
          bonded += r["bonded"].get<bool>();
          ++checked;
          const json& t = r["terms"];
          REQUIRE(t.is_object());
          if (r["e_hb"].get<double>() != 0.0)
            CHECK(product(t) == Approx(r["e_hb"].get<double>()).epsilon(1e-12));
          const Geometry g = geometry(f, i, j);
          CHECK(t["r_hb"].get<double>() == Approx(g.r_hb).margin(1e-9));
          CHECK(t["theta1"].get<double>() == Approx(g.theta1).margin(1e-9));
          CHECK(t["theta4"].get<double>() == Approx(g.theta4).margin(1e-9));
        }
        // Pairs oxDNA gives no energy: 0 (or below oxDNA's printed precision), never bonded.
        for (int k = 0; k < 3; ++k) {
          const std::int32_t i = static_cast<std::int32_t>(rng() % n),
                             j = static_cast<std::int32_t>(rng() % n);
          if (i == j || energies[frame].count({std::min(i, j), std::max(i, j)})) continue;
          const json r = s.pair(frame, i, j);
          CHECK(std::fabs(r["e_hb"].get<double>()) < 2e-3);
          CHECK(r["bonded"] == false);
        }
      }
      std::size_t truth_pairs = 0;
      for (const auto& t : truth) truth_pairs += t.size();
      CHECK(bonded == truth_pairs);  // every pair of oxDNA's lists was asked, and bonded
      CHECK(checked > bonded);       // and some unbonded ones with a non-zero energy
    }
  }
}

TEST_CASE("pair: pairs that cannot bond whatever their geometry say why", "[rest][pair]") {
  PairServer s("duplex20-melt");
  const auto& top = s.dataset->topology();
  // Two bases of one type (not complementary), and two backbone neighbours of complementary types.
  std::int32_t same_a = -1, same_b = -1, nb_a = -1, nb_b = -1;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(top.size()); ++i)
    for (std::int32_t j = i + 1; j < static_cast<std::int32_t>(top.size()); ++j) {
      if (same_a < 0 && top.base_type[i] == top.base_type[j] && !top.backbone_neighbours(i, j))
        same_a = i, same_b = j;
      if (nb_a < 0 && an::complementary(top.base_type[i], top.base_type[j]) && top.backbone_neighbours(i, j))
        nb_a = i, nb_b = j;
    }
  REQUIRE(same_a >= 0);
  REQUIRE(nb_a >= 0);
  json r = s.pair(0, same_a, same_b);
  CHECK(r["e_hb"] == 0.0);
  CHECK(r["bonded"] == false);
  CHECK(r["terms"].is_null());
  CHECK(r["reason"].get<std::string>().find("not Watson-Crick complementary") != std::string::npos);
  r = s.pair(0, nb_a, nb_b);
  CHECK(r["e_hb"] == 0.0);
  CHECK(r["bonded"] == false);
  CHECK(r["reason"].get<std::string>().find("backbone neighbours") != std::string::npos);
  // A pair that can bond has no reason.
  CHECK_FALSE(s.pair(0, 1, 38).contains("reason"));
}

TEST_CASE("pair: bad indices and frames are refused with the bound named", "[rest][pair]") {
  PairServer s("duplex20-melt");  // 40 nucleotides, 60 frames
  const auto expect = [&](std::size_t frame, const std::string& query, int status, const std::string& code,
                          const std::string& text) {
    const auto r = s.get_pair(frame, query);
    INFO(query << " -> " << r.body);
    CHECK(r.status == status);
    const json e = json::parse(r.body)["error"];
    CHECK(e["code"] == code);
    CHECK(e["message"].get<std::string>().find(text) != std::string::npos);
  };
  expect(0, "i=3&j=3", 400, "bad_pair", "two different nucleotides");
  expect(0, "i=40&j=3", 400, "bad_query", "below 40");
  expect(0, "i=3&j=1000", 400, "bad_query", "'j' = 1000");
  expect(0, "i=3", 400, "bad_query", "'j'");
  expect(0, "j=3", 400, "bad_query", "'i'");
  expect(0, "i=-1&j=3", 400, "bad_query", "non-negative integer");
  expect(0, "i=x&j=3", 400, "bad_query", "non-negative integer");
  expect(60, "i=1&j=38", 404, "no_such_frame", "60 frames");
}
