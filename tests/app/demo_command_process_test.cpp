// `synopset demo` run as a process, then `synopset info` on what it wrote.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "../trajectory/test_util.hpp"

using synopset::test::read_file;
using synopset::test::TempDir;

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
