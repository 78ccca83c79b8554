// Request handlers as pure functions: routing, path rejection, static files, dataset discovery.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/dataset_files.hpp"
#include "synopset/net/handle_request.hpp"
#include "synopset/net/http_types.hpp"
#include "temp_dir.hpp"
#include "test_data.hpp"

using namespace synopset::net;
namespace fs = std::filesystem;

TEST_CASE("targets are split and decoded, traversal is rejected in every spelling", "[net]") {
  auto t = parse_target("/api/datasets/a%2Db/synopbond?from=3&to=10&format=csv");
  REQUIRE(t.ok);
  CHECK(t.segments == std::vector<std::string>{"api", "datasets", "a-b", "synopbond"});
  CHECK(t.query.at("from") == "3");
  CHECK(t.query.at("format") == "csv");
  for (const char* bad : {"/../etc/passwd", "/js/../../x", "/%2e%2e/x", "/%2E%2e/x", "/.%2e/x", "/a/%2f/b",
                          "/a/..%2fb", "/a%5c..%5cb", "/a/%00", "/a//b", "relative", "/%zz", "/./x"}) {
    INFO(bad);
    CHECK_FALSE(parse_target(bad).ok);
  }
}

TEST_CASE("host names come from Host and Origin without the port, only this server's names pass", "[net]") {
  CHECK(host_name_from_header("127.0.0.1:8080") == "127.0.0.1");
  CHECK(host_name_from_header("LocalHost") == "localhost");
  CHECK(host_name_from_header("[::1]:9000") == "[::1]");
  CHECK(host_name_from_header("node17.cluster:80") == "node17.cluster");
  for (const char* bad : {"", "a b:80", "x:80:80", "x:abc", "[::1", "[zz]:1", "x:1234567", "a/b"}) {
    INFO(bad);
    CHECK(host_name_from_header(bad).empty());
  }
  CHECK(host_name_from_origin("http://localhost:5173") == "localhost");
  CHECK(host_name_from_origin("HTTPS://Lab.Example") == "lab.example");
  CHECK(host_name_from_origin("null").empty());
  CHECK(host_name_from_origin("file://x").empty());

  const std::vector<std::string> none;
  for (const char* ok : {"127.0.0.1", "localhost", "[::1]"}) CHECK(host_allowed(ok, "127.0.0.1", none));
  // A DNS-rebinding page reaches us under its own name.
  CHECK_FALSE(host_allowed("evil.example", "127.0.0.1", none));
  CHECK_FALSE(host_allowed("", "127.0.0.1", none));
  // The listening name counts unless it is a wildcard; --allowed-host adds names.
  CHECK(host_allowed("10.0.0.5", "10.0.0.5", none));
  CHECK(host_allowed("[fe80::1]", "fe80::1", none));
  CHECK_FALSE(host_allowed("0.0.0.0", "0.0.0.0", none));
  CHECK_FALSE(host_allowed("node17", "0.0.0.0", none));
  CHECK(host_allowed("node17", "0.0.0.0", {"Node17"}));
}

TEST_CASE("dataset ids are names, never paths", "[net]") {
  CHECK(valid_dataset_id("snodin-plane-37C"));
  CHECK(valid_dataset_id("run_1.v2"));
  for (const char* bad : {"", ".", "..", ".hidden", "a/b", "a\\b", "/abs", "a b", "%2e"}) {
    INFO(bad);
    CHECK_FALSE(valid_dataset_id(bad));
  }
}

namespace {
struct Fixture {
  synopset::testing::TempDir tmp;
  DatasetRegistry registry;
  Metrics metrics;
  fs::path web = tmp.path() / "web";
  ApiContext ctx{registry, metrics, web};
  Fixture() {
    fs::create_directories(web / "js");
    std::ofstream(web / "index.html") << "<html>hi</html>";
    std::ofstream(web / "js" / "app.js") << "export {}";
    std::ofstream(tmp.path() / "secret.txt") << "secret";
    fs::create_symlink(tmp.path() / "secret.txt", web / "leak.txt");
  }
  HttpResponse get(const std::string& target, const std::string& method = "GET") {
    auto r = handle_request({method, target}, ctx);
    REQUIRE(std::holds_alternative<HttpResponse>(r));
    return std::get<HttpResponse>(r);
  }
};
}  // namespace

TEST_CASE("static files come only from the web root", "[net]") {
  Fixture f;
  auto index = f.get("/");
  CHECK(index.status == 200);
  CHECK(index.body == "<html>hi</html>");
  CHECK(index.content_type.rfind("text/html", 0) == 0);
  auto js = f.get("/js/app.js");
  CHECK(js.status == 200);
  CHECK(js.content_type.rfind("text/javascript", 0) == 0);
  CHECK(f.get("/leak.txt").status == 404);  // symlink out of the root
  CHECK(f.get("/../secret.txt").status == 400);
  CHECK(f.get("/%2e%2e/secret.txt").status == 400);
  CHECK(f.get("/nope.js").status == 404);
  CHECK(f.get("/js/app.js", "POST").status == 405);
}

TEST_CASE("API errors are JSON with a status code", "[net]") {
  Fixture f;
  auto health = f.get("/api/health");
  CHECK(health.status == 200);
  CHECK(nlohmann::json::parse(health.body).at("status") == "ok");
  CHECK(nlohmann::json::parse(f.get("/api/datasets").body).at("datasets").empty());
  auto missing = f.get("/api/datasets/nope");
  CHECK(missing.status == 404);
  const auto j = nlohmann::json::parse(missing.body);
  CHECK(j.at("error").at("code") == "not_found");
  CHECK_FALSE(j.at("error").at("message").get<std::string>().empty());
  CHECK(f.get("/api/datasets/..%2F..%2Fetc").status == 400);
  CHECK(f.get("/api/datasets/.hidden").status == 400);
  CHECK(f.get("/api/teapot").status == 404);
  auto metrics = f.get("/metrics");
  CHECK(metrics.status == 200);
  CHECK(metrics.body.find("# TYPE synopset_sessions_active gauge") != std::string::npos);
}

TEST_CASE("datasets are discovered by extension from the real samples", "[net]") {
  auto snodin = discover_dataset(synopset::test::shared_data("snodin-plane-37C"));
  CHECK(snodin.id == "snodin-plane-37C");
  CHECK(snodin.topology.filename() == "generated.top");
  CHECK(snodin.trajectory.filename() == "trajectory_sim_10Frame.dat");
  CHECK(snodin.design.filename() == "sim_10Frame.dance");
  CHECK(snodin.layout2d.filename() == "plane.finalShape");
  CHECK(snodin.layout3d.filename() == "plane.finalShape3D");
  auto tetra = discover_dataset(synopset::test::shared_data("oxdna-runs/tetrahedron-25C"));
  CHECK(tetra.design.filename() == "designed_pairs.txt");  // pairs file preferred over the configuration
  CHECK(tetra.trajectory.filename() == "trajectory.dat");
  auto melt = discover_dataset(synopset::test::shared_data("oxdna-runs/duplex20-melt"));
  CHECK(melt.design.empty());  // inferred later
  CHECK(melt.layout2d.empty());
}

TEST_CASE("ambiguous or incomplete directories are refused with the candidates", "[net]") {
  synopset::testing::TempDir tmp;
  const fs::path d = tmp.path() / "two-tops";
  fs::create_directories(d);
  std::ofstream(d / "a.top") << "1 1\n1 A -1 -1\n";
  std::ofstream(d / "b.top") << "1 1\n1 A -1 -1\n";
  std::ofstream(d / "traj.dat")
      << "t = 1\nb = 1 1 1\nE = 0 0 0\n0 0 0 1 0 0 0 0 1\nt = 2\nb = 1 1 1\nE = 0 0 0\n0 0 0 1 0 0 0 0 1\n";
  try {
    discover_dataset(d);
    FAIL("no error");
  } catch (const DatasetError& e) {
    const std::string what = e.what();
    CHECK(what.find("a.top") != std::string::npos);
    CHECK(what.find("b.top") != std::string::npos);
    CHECK(what.find("ambiguous") != std::string::npos);
  }
  fs::remove(d / "b.top");
  CHECK(discover_dataset(d).topology.filename() == "a.top");
  std::ofstream(d / "last_conf.dat") << "t = 1\nb = 1 1 1\n";  // ignored by name
  CHECK_NOTHROW(discover_dataset(d));
  CHECK_THROWS_AS(discover_dataset(tmp.path() / "missing"), DatasetError);
}

TEST_CASE("a manifest names the files and the id, bad ids are refused", "[net]") {
  synopset::testing::TempDir tmp;
  const fs::path d = tmp.path() / "m";
  fs::create_directories(d);
  std::ofstream(d / "x.top") << "1 1\n1 A -1 -1\n";
  std::ofstream(d / "x.traj") << "t = 1\n";
  std::ofstream(d / "dataset.json") << R"({"id": "my-run", "name": "My run", "topology": "x.top",
                                          "trajectory": "x.traj", "model": "oxdna1", "strand_order": [1]})";
  auto f = discover_dataset(d);
  CHECK(f.id == "my-run");
  CHECK(f.name == "My run");
  CHECK(f.trajectory.filename() == "x.traj");
  CHECK(f.model == "oxdna1");
  CHECK(f.strand_order == std::vector<int>{1});
  std::ofstream(d / "dataset.json") << R"({"id": "../evil", "topology": "x.top", "trajectory": "x.traj"})";
  CHECK_THROWS_AS(discover_dataset(d), DatasetError);
}

TEST_CASE("a compressed trajectory is discovered as the trajectory, whatever its extension", "[net][zstd]") {
  // The committed copy of oxDNA's compressed run: generated.top, trajectory.zst.dat (and files ignored by
  // name). Read as text it has no `t =` line and was taken for a one-frame configuration.
  const fs::path run = synopset::test::fixtures("oxdna-runs/duplex20-zstd-85C");
  const auto f = discover_dataset(run);
  CHECK(f.trajectory.filename() == "trajectory.zst.dat");
  CHECK(f.topology.filename() == "generated.top");
  CHECK(f.design.empty());
  synopset::testing::TempDir tmp;
  const fs::path d = tmp.path() / "renamed";
  fs::create_directories(d);
  fs::copy_file(run / "generated.top", d / "generated.top");
  fs::copy_file(run / "trajectory.zst.dat", d / "run.oxdna");
  CHECK(discover_dataset(d).trajectory.filename() == "run.oxdna");
}

TEST_CASE("/api/limits serves limits.json for a default server and the effective bounds otherwise", "[net]") {
  std::ifstream in(fs::path(SYNOPSET_PROTOCOL_FIXTURES) / "other" / "limits.json");
  REQUIRE(in);
  const auto file = nlohmann::json::parse(in);
  Fixture f;
  auto r = f.get("/api/limits");
  CHECK(r.status == 200);
  CHECK(r.content_type == "application/json");
  CHECK(nlohmann::json::parse(r.body) == file);
  // A server configured tighter says so: the page must not believe the shipped defaults.
  ServerConfig tight;
  tight.max_message_bytes = 4096;
  tight.max_connections = 3;
  const auto served = nlohmann::json::parse(limits_json(tight));
  CHECK(served.at("max_message_bytes") == 4096);
  CHECK(served.at("max_connections") == 3);
  CHECK(served.at("max_image_side") == file.at("max_image_side"));
  CHECK(served.size() == file.size());
}
