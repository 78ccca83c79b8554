#include <catch2/catch.hpp>
#include <chrono>

#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"
#include "test_data.hpp"

using namespace synopset::trajectory;

TEST_CASE("classic topology of the Snodin plane", "[topology]") {
  const Topology t = read_topology(synopset::test::shared_data("snodin-plane-37C/generated.top"));
  REQUIRE(t.size() == 768);
  REQUIRE(t.strand_count() == 13);
  CHECK(t.strands[0].nucleotides.size() == 384);
  CHECK(t.strands[1].nucleotides.size() == 32);
  // Classic rows run 3'->5': the first row of a strand is its 3' end.
  CHECK(t.n3[0] == -1);
  CHECK(t.n5[0] == 1);
  CHECK(t.strands[0].five_to_three.front() == 383);
  CHECK(t.strands[0].five_to_three.back() == 0);
}

TEST_CASE("new 5->3 topology with capitalised tokens", "[topology]") {
  const Topology t = read_topology(synopset::test::shared_data("oxdna-runs/duplex20-pbc/new_generated.top"));
  REQUIRE(t.size() == 40);
  REQUIRE(t.strand_count() == 2);
  CHECK(t.new_format);
  CHECK(t.sequence_5to3(0) == "ACGTTCGAATCGATGCCGTA");
  CHECK(t.n3[0] == 1);  // rows run 5'->3'
  CHECK(t.n5[0] == -1);
  CHECK(t.n3[19] == -1);
  CHECK(t.strand_of[20] == 1);
}

TEST_CASE("circular classic strands close the loop", "[topology]") {
  const Topology t = read_topology(synopset::test::shared_data("oxdna-runs/tetrahedron-25C/tetra.top"));
  REQUIRE(t.strand_count() == 4);
  for (const auto& s : t.strands) {
    CHECK(s.circular);
    CHECK(s.five_to_three.size() == 60);
  }
}

TEST_CASE("new format: custom bases, circular, type tokens in any case", "[topology]") {
  const Topology t = parse_topology("7 2 5->3\nAA(-10)G Circular=TRUE TYPE=dna\r\nCGT\n", "x.top");
  REQUIRE(t.size() == 7);
  CHECK(t.base_type[2] == -10);
  CHECK(t.base_letter[2] == '?');
  CHECK(t.strands[0].circular);
  CHECK(t.n5[0] == 3);
  CHECK(t.n3[3] == 0);
  CHECK_FALSE(t.strands[1].circular);
}

TEST_CASE("topology errors name file and line", "[topology]") {
  CHECK_THROWS_WITH(parse_topology("", "e.top"), Catch::Contains("e.top:1"));
  CHECK_THROWS_WITH(parse_topology("3 1\n1 A -1 1\n1 X 0 2\n1 T 1 -1\n", "b.top"),
                    Catch::Contains("b.top:3"));
  CHECK_THROWS_WITH(parse_topology("3 1\n1 A -1 1\n1 T 0 2\n", "s.top"), Catch::Contains("announces 3"));
  CHECK_THROWS_WITH(parse_topology("2 1\n1 A -1 1\n1 T 0\n", "c.top"), Catch::Contains("c.top:3"));
  // Found by fuzz_topology: a huge strand id made the parser allocate strands up to it.
  CHECK_THROWS_WITH(parse_topology("2 1\n1 A -1 1\n1555555555555555 T 0 -1\n", "h.top"),
                    Catch::Contains("h.top:3") && Catch::Contains("outside [1, 1]"));
}

TEST_CASE("a strand id beyond the header is refused before anything grows to it", "[topology]") {
  // A 20-byte file used to take 180 MB (and id 30,000,000 1.8 GB): the strand list grew to the row's id
  // before the header check.
  const std::string text = "1 1\n3000000 A -1 -1\n";
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(parse_topology(text, "/data/run/huge_id.top"),
                    Catch::StartsWith("/data/run/huge_id.top:2:") && Catch::Contains("strand id 3000000"));
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(200));
  CHECK_THROWS_WITH(parse_topology("2 1\n1 A -1 1\n2 T 0 -1\n", "two.top"),
                    Catch::StartsWith("two.top:3:") && Catch::Contains("strand id 2"));
}

TEST_CASE("new format: color= as #rrggbb or oxView's integer, with the strand's line", "[topology]") {
  const Topology t =
      parse_topology("6 3 5->3\nACG color=#3355AA\n\nGT type=DNA color=16711680\nA\n", "colours.top");
  REQUIRE(t.strand_count() == 3);
  CHECK(t.strands[0].colour == 0x3355aau);
  CHECK(t.strands[0].line == 2);
  CHECK(t.strands[1].colour == 0xff0000u);
  CHECK(t.strands[1].line == 4);
  CHECK_FALSE(t.strands[2].colour);
  CHECK(t.strands[2].line == 5);
  for (const char* bad : {"#12345", "#12345g", "-1", "16777216", "red", "#1234567"}) {
    INFO(bad);
    try {
      parse_topology(std::string("2 1 5->3\nAC color=") + bad + "\n", "bad.top");
      FAIL("no error");
    } catch (const ParseError& e) {
      CHECK(std::string(e.what()).find("bad.top:2") != std::string::npos);
      CHECK(std::string(e.what()).find("color") != std::string::npos);
    }
  }
}

TEST_CASE("blank lines in a topology: empty, blanks and tabs only, CRLF, anywhere, true line numbers",
          "[topology]") {
  const Topology t =
      parse_topology("\n  \t\r\n3 1\r\n\r\n1 A -1 1\n \t \n1 C 0 2\r1 G 1 -1\n\n\t\n", "b.top");
  CHECK(t.size() == 3);
  CHECK(t.sequence_5to3(0) == "GCA");
  CHECK_THROWS_WITH(parse_topology("\n\t\n2 1\n \n1 A -1 1\n1 X 0 -1\n", "l.top"),
                    Catch::Contains("l.top:6"));
  CHECK_THROWS_WITH(parse_topology("1 1\n1 A -1 -1\n\n \n1 A -1 -1\n", "m.top"),
                    Catch::Contains("m.top:5") && Catch::Contains("more lines"));
}
