#include <catch2/catch.hpp>

#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/parse_error.hpp"

using namespace synopset::trajectory;

TEST_CASE("frame with and without an energy line, 9 and 15 columns", "[frame]") {
  Frame f;
  parse_frame("t = 100\nb = 10 10 10\nE = 1 2 3\n1 2 3 1 0 0 0 0 1\n4 5 6 0 1 0 0 0 1\n", 2, {"a.dat", 1, 0},
              f);
  CHECK(f.step == 100);
  CHECK(f.columns == 9);
  CHECK(f.has_energy);
  CHECK(f.r[1].y == 5);
  parse_frame("t = 7\r\nb = 3 4 5\r\n\r\n1 2 3 1 0 0 0 0 1 0 0 0 0 0 0\r\n", 1, {"a.dat", 1, 0}, f);
  CHECK(f.columns == 15);
  CHECK_FALSE(f.has_energy);
  CHECK(f.box.z == 5);
}

TEST_CASE("frame errors carry file, line and frame", "[frame]") {
  Frame f;
  const std::string head = "t = 1\nb = 1 1 1\nE = 0 0 0\n";
  CHECK_THROWS_WITH(parse_frame(head + "1 2 3 1 0 0 0 0 1 0 0 0 0 0\n", 1, {"f.dat", 10, 3}, f),
                    Catch::Contains("f.dat:13: frame 3:") && Catch::Contains("9 or 15"));
  CHECK_THROWS_WITH(parse_frame(head + "1 2 nan 1 0 0 0 0 1\n", 1, {"f.dat", 1, 0}, f),
                    Catch::Contains("non-finite"));
  CHECK_THROWS_WITH(parse_frame(head + "1 2 3 1 0 0 0 0 1\n", 2, {"f.dat", 1, 0}, f),
                    Catch::Contains("expected 2"));
  CHECK_THROWS_WITH(parse_frame("t = 1\nc = 1 1 1\n", 1, {"f.dat", 1, 0}, f), Catch::Contains("f.dat:2"));
}

TEST_CASE("blank lines in a frame: before the header, between rows, blanks and tabs only", "[frame]") {
  Frame f;
  parse_frame("\n \t\nt = 5\n\r\nb = 2 2 2\n\t\n1 2 3 1 0 0 0 0 1\n  \n\r\n4 5 6 0 1 0 0 0 1\n \t\n", 2,
              {"b.dat", 1, 0}, f);
  CHECK(f.step == 5);
  CHECK(f.r[1].x == 4);
  CHECK_FALSE(f.has_energy);
  // Line numbers count the blank lines.
  CHECK_THROWS_WITH(parse_frame("t = 5\n\nb = 2 2 2\n \t\n1 2 3 1 0 0 0 0 1\n\n1 2 nan 1 0 0 0 0 1\n", 2,
                                {"b.dat", 1, 0}, f),
                    Catch::Contains("b.dat:7:") && Catch::Contains("non-finite"));
}
