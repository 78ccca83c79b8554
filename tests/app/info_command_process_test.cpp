// `synopset info` run as a process: exit status, stderr and the JSON keys.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "../trajectory/test_util.hpp"
#include "run_synopset.hpp"
#include "test_data.hpp"

using synopset::test::TempDir;

namespace {

using Result = synopset::testing::ProcessResult;

Result run_info(const std::string& top, const std::string& traj) {
  static TempDir tmp;
  return synopset::testing::run_synopset("info '" + top + "' '" + traj + "'", tmp.path());
}

const std::string kFix = std::string(SYNOPSET_FIXTURES) + "/";

}  // namespace

TEST_CASE("info prints exactly the documented keys", "[info]") {
  const std::string d = synopset::test::shared_data("snodin-plane-37C").string() + "/";
  const Result r = run_info(d + "generated.top", d + "trajectory_sim_10Frame.dat");
  REQUIRE(r.status == 0);
  CHECK(r.err.empty());
  CHECK(
      r.out ==
      "{\"nucleotides\":768,\"strands\":13,\"strand_lengths\":[384,32,32,32,32,32,32,32,32,32,32,32,32],"
      "\"frames\":10,\"box\":[300.0,300.0,300.0],\"first_step\":1000,\"last_step\":10000,\"columns\":15}\n");
}

TEST_CASE("info on the new-format duplex", "[info]") {
  const std::string d = synopset::test::shared_data("oxdna-runs/duplex20-pbc").string() + "/";
  const Result r = run_info(d + "new_generated.top", d + "trajectory.dat");
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("\"frames\":300") && Catch::Contains("\"strand_lengths\":[20,20]") &&
                        Catch::Contains("\"box\":[15.0,15.0,15.0]"));
}

TEST_CASE("info: truncated last frame is exit 0 with a warning", "[info]") {
  const Result r = run_info(kFix + "tiny.top", kFix + "truncated_last.dat");
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("warning") && Catch::Contains("incomplete last frame"));
  CHECK_THAT(r.out, Catch::Contains("\"frames\":3"));
}

TEST_CASE("info: bad input is exit 1 with file:line: message", "[info]") {
  struct Case {
    const char *top, *traj, *expect;
  };
  for (const Case& c :
       {Case{"tiny.top", "col14.dat", "col14.dat:12: frame 1: expected 9 or 15 columns"},
        Case{"tiny.top", "nan.dat", "nan.dat:6: frame 0: non-finite"},
        Case{"tiny.top", "header_typo.dat", "header_typo.dat:9: frame 1:"},
        Case{"tiny.top", "wrong_n.dat", "wrong_n.dat:1: frame 0:"},
        Case{"tiny5.top", "tiny_ok.dat", "do not belong together"},
        Case{"tiny.top", "empty.dat", "empty.dat:1:"}, Case{"tiny.top", "junk.bin", "junk.bin:1:"},
        Case{"junk.bin", "tiny_ok.dat", "junk.bin:1:"}}) {
    SECTION(c.traj + std::string(" with ") + c.top) {
      const Result r = run_info(kFix + c.top, kFix + c.traj);
      CHECK(r.status == 1);
      CHECK(r.out.empty());
      CHECK_THAT(r.err, Catch::Contains(c.expect));
    }
  }
}
