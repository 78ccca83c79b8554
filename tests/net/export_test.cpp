// The exports for other tools (issue 24) through handle_request: oxView's files, .oxview JSON, overlays,
// provenance headers and the REST CORS allow-list. Data: the oxDNA runs in tests/data (text and zstd).
#include <zstd.h>

#include <fstream>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../structure/many_strands.hpp"
#include "../structure/structure_parsers.hpp"
#include "run_server.hpp"
#include "synopset/trajectory/topology.hpp"

using namespace synopset::net;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using synopset::testing::RunServer;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string header(const HttpResponse& r, const std::string& name) {
  for (const auto& [k, v] : r.headers)
    if (k == name) return v;
  return {};
}

// Frame n's text of a text trajectory, found independently: from its `t = ` line to the next one.
std::string text_frame(const std::string& file, std::size_t n) {
  std::vector<std::size_t> starts;
  for (std::size_t at = 0; at < file.size(); at = file.find('\n', at) + 1) {
    if (file.compare(at, 4, "t = ") == 0) starts.push_back(at);
    if (file.find('\n', at) == std::string::npos) break;
  }
  starts.push_back(file.size());
  REQUIRE(n + 1 < starts.size());
  return file.substr(starts[n], starts[n + 1] - starts[n]);
}

// Frame n of oxDNA's zstd format: skip the 8-byte header, walk n zstd frames, decompress the next.
std::string zstd_frame(const std::string& file, std::size_t n) {
  REQUIRE(file.compare(0, 3, "OXD") == 0);
  std::size_t at = 8;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t size = ZSTD_findFrameCompressedSize(file.data() + at, file.size() - at);
    REQUIRE_FALSE(ZSTD_isError(size));
    at += size;
  }
  const std::size_t size = ZSTD_findFrameCompressedSize(file.data() + at, file.size() - at);
  const auto content = ZSTD_getFrameContentSize(file.data() + at, size);
  REQUIRE(content != ZSTD_CONTENTSIZE_ERROR);
  REQUIRE(content != ZSTD_CONTENTSIZE_UNKNOWN);
  std::string out(content, '\0');
  const std::size_t got = ZSTD_decompress(out.data(), out.size(), file.data() + at, size);
  REQUIRE_FALSE(ZSTD_isError(got));
  out.resize(got);
  return out;
}

}  // namespace

TEST_CASE("the topology comes back byte for byte, as an attachment", "[net][export]") {
  RunServer s("duplex20-melt");
  auto r = s.get(s.base + "/topology");
  REQUIRE(r.status == 200);
  CHECK(r.body == read_file(s.dataset->files().topology));
  CHECK(header(r, "Content-Disposition") == "attachment; filename=\"generated.top\"");
  CHECK(header(r, "X-Synopset-Dataset") == "duplex20-melt");
}

TEST_CASE("a frame's conf is its text in the trajectory, text and zstd", "[net][export]") {
  for (const std::string run : {"duplex20-melt", "duplex20-zstd-85C"}) {
    INFO(run);
    RunServer s(run);
    const std::string file = read_file(s.dataset->files().trajectory);
    const bool zstd = run.find("zstd") != std::string::npos;
    for (const std::size_t n : {std::size_t{0}, std::size_t{3}, s.dataset->frame_count() - 1}) {
      auto r = s.get(s.base + "/frames/" + std::to_string(n) + "/conf");
      REQUIRE(r.status == 200);
      CHECK(r.body == (zstd ? zstd_frame(file, n) : text_frame(file, n)));
      CHECK(r.body.rfind("t = " + std::to_string(s.dataset->step(n)), 0) == 0);
      CHECK(header(r, "Content-Disposition") ==
            "attachment; filename=\"" + run + "-frame" + std::to_string(n) + ".dat\"");
      CHECK(header(r, "X-Synopset-Frame") == std::to_string(n));
      CHECK(header(r, "X-Synopset-Step") == std::to_string(s.dataset->step(n)));
      CHECK(header(r, "X-Synopset-Model") == "oxdna2");
    }
    const auto past = s.get(s.base + "/frames/" + std::to_string(s.dataset->frame_count()) + "/conf");
    CHECK(past.status == 404);
  }
}

TEST_CASE("oxview export: structure, neighbours from the topology, bp from the frame's bonds",
          "[net][export]") {
  RunServer s("duplex20-melt");
  const std::size_t frame = 2;
  const auto ox = s.get_json(s.base + "/frames/2/oxview");
  const auto bonds = s.get_json(s.base + "/frames/2/bonds");
  const auto strands_rest = s.get_json(s.base + "/strands").at("strands");
  const auto top = synopset::trajectory::read_topology(s.dataset->files().topology);
  CHECK(ox.at("meta").at("dataset") == "duplex20-melt");
  CHECK(ox.at("meta").at("frame") == frame);
  CHECK(ox.at("meta").at("step") == bonds.at("step"));
  CHECK(ox.at("meta").at("model") == "oxdna2");
  CHECK(ox.at("meta").at("units").get<std::string>().find("oxDNA") != std::string::npos);
  REQUIRE(ox.at("systems").size() == 1);
  const auto& strands = ox["systems"][0].at("strands");
  REQUIRE(strands.size() == top.strand_count());
  // Each nucleotide once; bonded nucleotides' bp is a partner they are paired with in /bonds, and
  // pairing is symmetric.
  std::vector<std::vector<int>> paired(top.size());
  for (const auto& p : bonds.at("pairs")) {
    paired[p[0].get<std::size_t>()].push_back(p[1]);
    paired[p[1].get<std::size_t>()].push_back(p[0]);
  }
  std::map<int, int> bp;
  std::size_t seen = 0;
  for (std::size_t k = 0; k < strands.size(); ++k) {
    const auto& st = strands[k];
    CHECK(st.at("class") == "NucleicAcidStrand");
    const std::string hex = strands_rest[k].at("colour");
    const int colour = std::stoi(hex.substr(1), nullptr, 16);
    for (const auto& m : st.at("monomers")) {
      const int id = m.at("id");
      const auto u = static_cast<std::size_t>(id);
      ++seen;
      CHECK(top.strand_of[u] == static_cast<int>(k));
      CHECK(m.at("n3") == top.n3[u]);
      CHECK(m.at("n5") == top.n5[u]);
      CHECK(m.at("type") == std::string(1, top.base_letter[u]));
      CHECK(m.at("class") == "DNA");
      CHECK(m.at("p").size() == 3);
      CHECK(m.at("a1").size() == 3);
      CHECK(m.at("a3").size() == 3);
      CHECK(m.at("color") == colour);
      const int b = m.at("bp");
      bp[id] = b;
      if (paired[u].empty()) {
        CHECK(b == -1);
      } else {
        CHECK(std::find(paired[u].begin(), paired[u].end(), b) != paired[u].end());
      }
    }
  }
  CHECK(seen == top.size());
  std::size_t with_partner = 0;
  for (const auto& [i, b] : bp) {
    if (b < 0) continue;
    ++with_partner;
    CHECK(bp.at(b) == i);
  }
  CHECK(with_partner > 0);
  // Status colours on request; anything else is refused.
  const auto by_status = s.get_json(s.base + "/frames/2/oxview?color=status");
  std::set<int> colours;
  for (const auto& st : by_status["systems"][0]["strands"])
    for (const auto& m : st["monomers"]) colours.insert(m.at("color").get<int>());
  CHECK(colours.size() <= 4);
  CHECK(s.get(s.base + "/frames/2/oxview?color=rainbow").status == 400);
}

TEST_CASE("status and occupancy overlays agree with the frames' bonds", "[net][export]") {
  RunServer s("duplex20-melt");
  const std::map<std::string, int> code = {
      {"correct", 2}, {"incorrect", -2}, {"single_bonded", -1}, {"single", 1}, {"unbonded", 0}};
  std::vector<double> correct(40, 0.0), bonded(40, 0.0);
  for (int n = 1; n < 4; ++n) {
    const auto st = s.get_json(s.base + "/frames/" + std::to_string(n) + "/status");
    const auto b = s.get_json(s.base + "/frames/" + std::to_string(n) + "/bonds");
    CHECK(st.at("meta").at("frame") == n);
    REQUIRE(st.at("status").size() == 40);
    for (std::size_t i = 0; i < 40; ++i) {
      const std::string name = b["status"][i];
      CHECK(st["status"][i] == code.at(name));
      correct[i] += name == "correct";
      bonded[i] += name == "correct" || name == "incorrect" || name == "single_bonded";
    }
  }
  auto r = s.get(s.base + "/occupancy?from=1&to=4");
  REQUIRE(r.status == 200);
  CHECK(header(r, "X-Synopset-From") == "1");
  CHECK(header(r, "X-Synopset-To") == "4");
  const auto occ = json::parse(r.body);
  CHECK(occ.at("meta").at("from") == 1);
  CHECK(occ.at("meta").at("to") == 4);
  REQUIRE(occ.at("correct").size() == 40);
  for (std::size_t i = 0; i < 40; ++i) {
    CHECK(occ["correct"][i].get<double>() == Approx(correct[i] / 3));
    CHECK(occ["bonded"][i].get<double>() == Approx(bonded[i] / 3));
  }
  const auto overlay = s.get_json(s.base + "/occupancy?from=1&to=4&format=oxview");
  CHECK(overlay.size() == 1);
  CHECK(overlay.at("occupancy") == occ.at("correct"));
  CHECK(json::parse(s.get(s.base + "/occupancy?from=4&to=4").body)["error"]["code"] == "bad_range");
  CHECK(json::parse(s.get(s.base + "/occupancy?from=x").body)["error"]["code"] == "bad_query");
}

TEST_CASE("REST CORS: listed origins only, preflight for GET", "[net][export][cors]") {
  const std::string oxview = "https://sim.oxdna.org";
  RunServer s("duplex20-melt", {oxview});
  auto ok = s.get(s.base + "/topology", "GET", oxview);
  CHECK(ok.status == 200);
  CHECK(header(ok, "Access-Control-Allow-Origin") == oxview);
  CHECK(header(ok, "Access-Control-Expose-Headers").find("Content-Disposition") != std::string::npos);
  auto other = s.get(s.base + "/topology", "GET", "https://evil.example");
  CHECK(other.status == 200);  // the browser withholds it: no Access-Control-Allow-Origin
  CHECK(header(other, "Access-Control-Allow-Origin").empty());
  CHECK(header(other, "Vary") == "Origin");
  auto pre = s.get(s.base + "/frames/0/conf", "OPTIONS", oxview);
  CHECK(pre.status == 204);
  CHECK(header(pre, "Access-Control-Allow-Origin") == oxview);
  CHECK(header(pre, "Access-Control-Allow-Methods") == "GET, HEAD");
  auto refused = s.get(s.base + "/frames/0/conf", "OPTIONS", "https://evil.example");
  CHECK(refused.status == 403);
  CHECK(header(refused, "Access-Control-Allow-Origin").empty());
  CHECK(s.get(s.base, "GET", oxview).body.find("\"cors_origins\":[\"https://sim.oxdna.org\"]") !=
        std::string::npos);
  // Without --cors-origin nothing changes: no CORS headers, preflights refused.
  RunServer plain("duplex20-melt");
  auto none = plain.get(plain.base + "/topology", "GET", oxview);
  CHECK(header(none, "Access-Control-Allow-Origin").empty());
  CHECK(plain.get(plain.base + "/topology", "OPTIONS", oxview).status == 403);
  CHECK(plain.get(plain.base + "/topology", "POST", oxview).status == 405);
}

TEST_CASE("structure: the frame's atoms as PDB and mmCIF with provenance headers",
          "[net][export][structure]") {
  RunServer s("duplex20-melt");
  const auto top = synopset::trajectory::read_topology(s.dataset->files().topology);
  auto r = s.get(s.base + "/frames/7/structure?format=pdb");
  REQUIRE(r.status == 200);
  const auto pdb = synopset::test::parse_pdb(r.body);
  CHECK(pdb.ters == top.strand_count());
  std::set<std::pair<char, int>> residues;
  for (const auto& a : pdb.atoms) residues.insert({a.chain, a.seq});
  CHECK(residues.size() == top.size());
  CHECK(header(r, "Content-Disposition") == "attachment; filename=\"duplex20-melt-frame7.pdb\"");
  CHECK(header(r, "X-Synopset-Frame") == "7");
  CHECK(header(r, "X-Synopset-Step") == std::to_string(s.dataset->step(7)));
  CHECK(header(r, "X-Synopset-Units").find("Angstrom") != std::string::npos);
  CHECK(header(r, "X-Synopset-Bfactor").find("1.00 correct") != std::string::npos);
  // The default format is PDB; mmCIF holds the same atoms.
  CHECK(s.get(s.base + "/frames/7/structure").body == r.body);
  auto c = s.get(s.base + "/frames/7/structure?format=cif");
  REQUIRE(c.status == 200);
  const auto cif = synopset::test::parse_mmcif(c.body);
  const auto& rows = cif.loop("_atom_site.").rows;
  REQUIRE(rows.size() == pdb.atoms.size());
  const std::size_t x = cif.loop("_atom_site.").column("_atom_site.Cartn_x");
  CHECK(std::stod(rows.back()[x]) == Approx(pdb.atoms.back().x).margin(1e-9));
  CHECK(cif.items.at("_synopset.frame") == "7");
  // Strands and occupancy.
  auto one = s.get(s.base + "/frames/7/structure?strands=2&bfactor=occupancy&from=0&to=10");
  REQUIRE(one.status == 200);
  const auto p2 = synopset::test::parse_pdb(one.body);
  CHECK(p2.ters == 1);
  CHECK(header(one, "X-Synopset-Bfactor") == "occupancy");
  CHECK(header(one, "X-Synopset-From") == "0");
  CHECK(header(one, "X-Synopset-To") == "10");
  const auto occ = s.get_json(s.base + "/occupancy?from=0&to=10").at("correct");
  const std::int32_t first = top.strands[1].five_to_three.front();
  CHECK(p2.atoms.front().bfactor == Approx(occ[std::size_t(first)].get<double>()).margin(5e-3));
}

TEST_CASE("structure: bad queries are 400 with the error shape and a frame past the end 404",
          "[net][export][structure]") {
  RunServer s("duplex20-melt");
  const auto error_of = [&](const std::string& query, int status) {
    auto r = s.get(s.base + "/frames/3/structure" + query);
    INFO(query << " -> " << r.body);
    CHECK(r.status == status);
    const auto j = json::parse(r.body);
    CHECK(j.at("error").at("message").get<std::string>().size() > 0);
    return j.at("error").at("code").get<std::string>();
  };
  CHECK(error_of("?format=xyz", 400) == "bad_query");
  CHECK(error_of("?bfactor=rainbow", 400) == "bad_query");
  CHECK(error_of("?bfactor=occupancy&from=9&to=3", 400) == "bad_range");
  CHECK(error_of("?bfactor=occupancy&from=x", 400) == "bad_query");
  CHECK(error_of("?from=0&to=5", 400) == "bad_query");  // a range without bfactor=occupancy
  CHECK(error_of("?strands=9", 400) == "bad_query");
  CHECK(error_of("?strands=1-", 400) == "bad_query");
  const auto past = s.get(s.base + "/frames/" + std::to_string(s.dataset->frame_count()) + "/structure");
  CHECK(past.status == 404);
  CHECK(json::parse(past.body).at("error").at("code") == "no_such_frame");
}

TEST_CASE("structure: beyond PDB's limits the answer is 400 too_large_for_pdb and mmCIF works",
          "[net][export][structure]") {
  synopset::testing::TempDir data;
  RunServer s("", {}, synopset::test::write_many_strands(data.path() / "many", 63, 80));
  auto r = s.get(s.base + "/frames/1/structure?format=pdb");
  CHECK(r.status == 400);
  CHECK(json::parse(r.body).at("error").at("code") == "too_large_for_pdb");
  CHECK(r.body.find("use cif") != std::string::npos);
  auto cif = s.get(s.base + "/frames/1/structure?format=cif");
  REQUIRE(cif.status == 200);
  CHECK(synopset::test::parse_mmcif(cif.body).loop("_struct_asym.").rows.size() == 63);
}
