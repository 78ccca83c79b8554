// `synopset demo` run as a process, then `synopset info` on what it wrote.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "../trajectory/test_util.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

using synopset::test::read_file;
using synopset::test::TempDir;
namespace demo = synopset::demo;
namespace trajectory = synopset::trajectory;

TEST_CASE("synopset demo as a process, then synopset info on its output", "[demo]") {
  TempDir dir;
  const std::string bin = SYNOPSET_BINARY;
  const std::string out = (dir / "d").string();
  const std::string cmd =
      "'" + bin + "' demo '" + out + "' --nucleotides 128 --frames 25 --kind assembly --seed 9 2>/dev/null";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string info = "'" + bin + "' info '" + out + "/demo.top' '" + out +
                           "/trajectory.dat' --cache-dir '" + (dir / "c").string() + "' > '" +
                           (dir / "info.json").string() + "'";
  REQUIRE(std::system(info.c_str()) == 0);
  const std::string json = read_file(dir / "info.json");
  CHECK_THAT(json, Catch::Contains("\"nucleotides\":128") && Catch::Contains("\"frames\":25") &&
                       Catch::Contains("\"columns\":15") && Catch::Contains("\"first_step\":1000"));
  const std::string bad = "'" + bin + "' demo '" + out + "' --kind sideways 2>/dev/null";
  const int rc = std::system(bad.c_str());
  CHECK(WEXITSTATUS(rc) != 0);
}

TEST_CASE("demo --compress: oxDNA's compressed format, frame for frame the uncompressed demo",
          "[demo][zstd]") {
  TempDir dir;
  const std::string bin = SYNOPSET_BINARY;
  const std::string plain = (dir / "plain").string(), packed = (dir / "packed").string();
  const std::string args =
      " --nucleotides 128 --frames 30 --kind disassembly --seed 5 --threads 2 2>/dev/null";
  REQUIRE(std::system(("'" + bin + "' demo '" + plain + "'" + args).c_str()) == 0);
  REQUIRE(std::system(("'" + bin + "' demo '" + packed + "' --compress" + args).c_str()) == 0);
  const std::filesystem::path z = dir / "packed" / demo::kCompressedTrajectoryFile;
  const std::string bytes = read_file(z);
  // The header oxDNA writes (level 3), then the zstd magic of the first configuration's frame.
  REQUIRE(bytes.size() > 12);
  CHECK(bytes.substr(0, 12) == std::string("OXD\x01\x01\x03\x00\x00\x28\xb5\x2f\xfd", 12));
  CHECK(bytes.size() < std::filesystem::file_size(dir / "plain" / demo::kTrajectoryFile) / 2);
  CHECK_THAT(read_file(dir / "packed" / demo::kManifestFile),
             Catch::Contains(std::string("\"trajectory\": \"") + demo::kCompressedTrajectoryFile + "\""));
  const auto top = trajectory::read_topology(dir / "packed" / demo::kTopologyFile);
  CHECK(read_file(dir / "packed" / demo::kTopologyFile) == read_file(dir / "plain" / demo::kTopologyFile));
  trajectory::StoreOptions so;
  so.cache_dir = dir / "cache";
  auto t = trajectory::TrajectoryStore::open(dir / "plain" / demo::kTrajectoryFile, top.size(), so);
  auto c = trajectory::TrajectoryStore::open(z, top.size(), so);
  REQUIRE(c->frame_count() == 30);
  REQUIRE(t->frame_count() == 30);
  CHECK(c->tail_warning().empty());
  CHECK(c->indexed_bytes() == bytes.size());
  trajectory::Frame a, b;
  for (std::size_t k = 0; k < 30; ++k) {
    INFO("frame " << k);
    CHECK(c->step(k) == t->step(k));
    c->read_frame(k, a);
    t->read_frame(k, b);
    CHECK(a.step == b.step);
    CHECK(a.box == b.box);
    CHECK(a.energy == b.energy);
    CHECK(a.r == b.r);
    CHECK(a.a1 == b.a1);
    CHECK(a.a3 == b.a3);
  }
  // Threads do not change the bytes.
  REQUIRE(std::system(("'" + bin + "' demo '" + (dir / "one").string() +
                       "' --compress --nucleotides 128 --frames 30 --kind disassembly --seed 5 --threads 1 "
                       "2>/dev/null")
                          .c_str()) == 0);
  CHECK(read_file(dir / "one" / demo::kCompressedTrajectoryFile) == bytes);
}
