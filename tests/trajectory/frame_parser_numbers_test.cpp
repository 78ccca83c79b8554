// The row parser's number fast paths against a plain reference: every token read whole by fast_float
// (std::from_chars without it; one leading '+' allowed), as the parser did before it had fast paths. Same
// accepted text, same errors, bit-identical values, for positions and velocity columns alike.
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#if __has_include(<fast_float/fast_float.h>)
#include <fast_float/fast_float.h>
#define REFERENCE_FAST_FLOAT 1
#endif

#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/parse_error.hpp"

using namespace synopset::trajectory;

namespace {

// The reference: whether the token is a number, and its value.
bool reference_number(const std::string& token, double& v) {
  const char* p = token.data();
  const char* end = p + token.size();
  if (p < end && *p == '+') ++p;
#ifdef REFERENCE_FAST_FLOAT
  const auto r = fast_float::from_chars(p, end, v);
#else
  const auto r = std::from_chars(p, end, v);
#endif
  return r.ec == std::errc() && r.ptr == end;
}

std::string formatted(std::mt19937_64& rng) {
  static const char* formats[] = {"%.15g", "%.17g", "%.6f", "%.20f", "%e", "%.0f", "%.3E", "%g", "%.1f"};
  std::uniform_int_distribution<int> pick(0, 8), scale(-30, 30);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double x = unit(rng) * std::pow(10.0, scale(rng));
  char buf[128];
  std::snprintf(buf, sizeof buf, formats[pick(rng)], x);
  return buf;
}

// A formatted number, often mutated (a character inserted, removed or replaced) into something that
// may or may not still be a number.
std::string token(std::mt19937_64& rng) {
  static const std::string extra = "+-.eE0123456789xn";
  static const char* special[] = {"inf",
                                  "-inf",
                                  "nan",
                                  "+1",
                                  "1.",
                                  ".5",
                                  "-.5",
                                  "-0",
                                  "-0.0",
                                  "1e400",
                                  "1e-400",
                                  "0x1p3",
                                  "1e+05",
                                  "1e-0005",
                                  "00000000000000000000000001.25",
                                  "9007199254740993",
                                  "12345678901234567890123",
                                  "0.000000000000000000000000123456789"};
  std::uniform_int_distribution<int> what(0, 9);
  const int w = what(rng);
  if (w == 0) return special[std::uniform_int_distribution<std::size_t>(0, std::size(special) - 1)(rng)];
  std::string t = formatted(rng);
  if (w >= 4) return t;
  const std::size_t at = std::uniform_int_distribution<std::size_t>(0, t.size() - 1)(rng);
  const char c = extra[std::uniform_int_distribution<std::size_t>(0, extra.size() - 1)(rng)];
  if (w == 1)
    t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), c);
  else if (w == 2 && t.size() > 1)
    t.erase(at, 1);
  else
    t[at] = c;
  return t;
}

}  // namespace

TEST_CASE("row numbers: same acceptance, errors and bits as the general parser on whole tokens", "[frame]") {
  std::mt19937_64 rng(20261214);
  Frame f;
  int accepted = 0, rejected = 0, non_finite = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int columns = trial % 3 == 0 ? 9 : 15;
    std::vector<std::string> tokens;
    std::string row;
    for (int c = 0; c < columns; ++c) {
      tokens.push_back(token(rng));
      row += (c ? (c % 4 == 0 ? "\t" : "  ") : "") + tokens.back();
    }
    const std::string text = "t = 5\nb = 10 10 10\n" + row + (trial % 2 ? "\r\n" : "\n");
    double ref[15];
    int bad = -1;
    for (int c = 0; c < columns && bad < 0; ++c)
      if (!reference_number(tokens[static_cast<std::size_t>(c)], ref[c])) bad = c;
    bool finite = true;
    for (int c = 0; c < 9 && bad < 0; ++c) finite = finite && std::isfinite(ref[c]);
    INFO("row: " << row);
    if (bad >= 0) {
      ++rejected;
      CHECK_THROWS_WITH(parse_frame(text, 1, {"n.dat", 1, 4}, f),
                        Catch::Contains("n.dat:3: frame 4:") && Catch::Contains("not a number in row 1"));
    } else if (!finite) {
      ++non_finite;
      CHECK_THROWS_WITH(parse_frame(text, 1, {"n.dat", 1, 4}, f), Catch::Contains("non-finite"));
    } else {
      ++accepted;
      REQUIRE_NOTHROW(parse_frame(text, 1, {"n.dat", 1, 4}, f));
      CHECK(f.columns == columns);
      const glm::dvec3 got[3] = {f.r[0], f.a1[0], f.a3[0]};
      for (int c = 0; c < 9; ++c)
        CHECK(std::bit_cast<std::uint64_t>(got[c / 3][c % 3]) == std::bit_cast<std::uint64_t>(ref[c]));
    }
  }
  // The mix must exercise every outcome.
  CHECK(accepted > 2000);
  CHECK(rejected > 1000);
  CHECK(non_finite > 10);
}

TEST_CASE("velocity columns are checked though not kept", "[frame]") {
  Frame f;
  const std::string pos = "1 2 3 1 0 0 0 0 1 ";
  const auto frame = [&](const std::string& vel) { return "t = 1\nb = 5 5 5\n" + pos + vel + "\n"; };
  for (const char* bad : {"0 0 x 0 0 0", "0 0 1..5 0 0 0", "0 0 0 0 0 1e", "0 0 0 --1 0 0", "0 0 0 0 0 1e+",
                          "0 0 0 0 0 0.5.", "0 0 0 0 0 -"})
    CHECK_THROWS_WITH(parse_frame(frame(bad), 1, {"v.dat", 20, 2}, f),
                      Catch::Contains("v.dat:22: frame 2: not a number in row 1"));
  CHECK_THROWS_WITH(parse_frame(frame("0 0 0 0 0 0 0"), 1, {"v.dat", 1, 0}, f),
                    Catch::Contains("more than 15"));
  CHECK_THROWS_WITH(parse_frame(frame("0 0 0 0 0"), 1, {"v.dat", 1, 0}, f), Catch::Contains("got 14"));
  // As before: velocities may be any number, non-finite included; only r, a1, a3 must be finite.
  REQUIRE_NOTHROW(parse_frame(frame("inf -nan 1. .5 +2 1e99"), 1, {"v.dat", 1, 0}, f));
  CHECK(f.columns == 15);
  CHECK(f.a3[0].z == 1.0);
  // Out of double's range: accepted exactly when the general parser accepts it.
  for (const char* huge : {"1e999", "-1e-999", "123456789012345678901234567890e300"}) {
    double v;
    const std::string text = frame(std::string("0 0 0 0 0 ") + huge);
    if (reference_number(huge, v))
      CHECK_NOTHROW(parse_frame(text, 1, {"v.dat", 1, 0}, f));
    else
      CHECK_THROWS_WITH(parse_frame(text, 1, {"v.dat", 1, 0}, f), Catch::Contains("not a number"));
  }
}
