// The colour system (colours.hpp): CIEDE2000 against Sharma et al.'s published pairs, and the
// distances every generated or fixed colour keeps from the status colours and backgrounds.
#include <fstream>
#include <regex>
#include <sstream>

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "synopset/renderer/colours.hpp"

using namespace synopset::renderer;

namespace {

struct SharmaPair {
  Lab x, y;
  double delta_e;
};

// Sharma, Wu, Dalal (2005), "The CIEDE2000 color-difference formula", Table 1 (pairs 1, 2, 7, 13,
// 15, 17, 19-22, 24, 25, 34): hue wrap-around, the mean-hue branches, neutral colours, dark colours.
const SharmaPair kSharma[] = {
    {{50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485}, 2.0425},
    {{50.0, 3.1571, -77.2803}, {50.0, 0.0, -82.7485}, 2.8615},
    {{50.0, 0.0, 0.0}, {50.0, -1.0, 2.0}, 2.3669},
    {{50.0, 2.49, -0.001}, {50.0, -2.49, 0.0009}, 7.1792},
    {{50.0, 2.49, -0.001}, {50.0, -2.49, 0.0011}, 7.2195},
    {{50.0, -0.001, 2.49}, {50.0, 0.0009, -2.49}, 4.8045},
    {{50.0, 2.5, 0.0}, {50.0, 0.0, -2.5}, 4.3065},
    {{50.0, 2.5, 0.0}, {73.0, 25.0, -18.0}, 27.1492},
    {{50.0, 2.5, 0.0}, {61.0, -5.0, 29.0}, 22.8977},
    {{50.0, 2.5, 0.0}, {56.0, -27.0, -3.0}, 31.9030},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

std::vector<glm::vec3> all_status_colours() {
  std::vector<glm::vec3> out;
  for (Palette p : {Palette::standard, Palette::cvd})
    for (Status s : {Status::correct, Status::single, Status::unbonded, Status::incorrect})
      out.push_back(status_colour(s, p));
  return out;
}

std::vector<glm::vec3> backgrounds() {
  std::vector<glm::vec3> out{from_rgb24(kRendererBackground), Scene{}.background};
  for (std::uint32_t bg : kPageBackgrounds) out.push_back(from_rgb24(bg));
  return out;
}

double min_distance(glm::vec3 c, const std::vector<glm::vec3>& set) {
  double d = 1e9;
  for (glm::vec3 r : set) d = std::min(d, delta_e(c, r));
  return d;
}

}  // namespace

TEST_CASE("CIEDE2000 matches Sharma et al.'s test pairs to 1e-4", "[colours]") {
  for (const auto& p : kSharma) {
    INFO(p.x.l << " " << p.x.a << " " << p.x.b << " vs " << p.y.l << " " << p.y.a << " " << p.y.b);
    CHECK(std::abs(ciede2000(p.x, p.y) - p.delta_e) < 1e-4);
    CHECK(std::abs(ciede2000(p.y, p.x) - p.delta_e) < 1e-4);  // symmetric
  }
  CHECK(ciede2000({40.0, 10.0, -20.0}, {40.0, 10.0, -20.0}) == 0.0);
}

TEST_CASE("sRGB converts to CIELAB with the D65 white", "[colours]") {
  const Lab white = srgb_to_lab({1.0, 1.0, 1.0});
  CHECK(white.l == Approx(100.0).margin(1e-6));
  // The matrix's 7 digits leave neutral colours a few 1e-5 off the axis.
  CHECK(white.a == Approx(0.0).margin(1e-4));
  CHECK(white.b == Approx(0.0).margin(1e-4));
  const Lab black = srgb_to_lab({0.0, 0.0, 0.0});
  CHECK(black.l == Approx(0.0).margin(1e-9));
  // Mid grey #777777: linear 0.1845, L* = 116 * 0.1845^(1/3) - 16.
  const Lab grey = srgb_to_lab(glm::dvec3(119.0 / 255.0));
  CHECK(grey.l == Approx(116.0 * std::cbrt(std::pow((119.0 / 255.0 + 0.055) / 1.055, 2.4)) - 16.0));
  CHECK(std::abs(grey.a) < 1e-4);
}

TEST_CASE("sRGB converts to OKLab as Ottosson's reference values, and back", "[colours]") {
  // Reference values from Ottosson's "A perceptual color space for image processing" (2020).
  struct Ref {
    glm::dvec3 srgb;
    double l, a, b;
  };
  const Ref refs[] = {{{1, 1, 1}, 1.0, 0.0, 0.0},
                      {{1, 0, 0}, 0.627955, 0.224863, 0.125846},
                      {{0, 1, 0}, 0.866440, -0.233888, 0.179498},
                      {{0, 0, 1}, 0.452014, -0.032457, -0.311528},
                      {{0, 0, 0}, 0.0, 0.0, 0.0}};
  for (const Ref& r : refs) {
    const OkLab c = srgb_to_oklab(r.srgb);
    INFO(r.srgb.r << " " << r.srgb.g << " " << r.srgb.b << " -> " << c.l << " " << c.a << " " << c.b);
    CHECK(c.l == Approx(r.l).margin(1e-5));
    CHECK(c.a == Approx(r.a).margin(1e-5));
    CHECK(c.b == Approx(r.b).margin(1e-5));
    const glm::dvec3 back = oklab_to_srgb(c);
    CHECK(glm::length(back - r.srgb) < 1e-6);
  }
  // Mixing: the ends exactly, the middle of red and green keeps more chroma than RGB's olive.
  const glm::vec3 red(0.86f, 0.13f, 0.13f), green(0.16f, 0.63f, 0.24f);
  CHECK(mix_oklab(red, green, 0.0f) == red);
  CHECK(mix_oklab(red, green, 1.0f) == green);
  CHECK(oklab_chroma(mix_oklab(red, green, 0.5f)) > oklab_chroma(0.5f * (red + green)));
  const OkLab x = srgb_to_oklab(glm::dvec3(red)), y = srgb_to_oklab(glm::dvec3(green));
  const glm::vec3 purple(0.56f, 0.19f, 0.88f), grey(0.62f);
  for (float t : {0.25f, 0.5f, 0.75f}) {
    const glm::vec3 m = mix_oklab(red, green, t);
    const OkLab lab = srgb_to_oklab(glm::dvec3(m));
    CHECK(lab.l == Approx(x.l + (y.l - x.l) * t).margin(2e-3));  // lightness linear (float in and out)
    // Never muddier than the ends: chroma runs linearly between theirs, unless that leaves sRGB, where
    // the colour sits on the gamut's boundary (a channel at 0 or 1) with its lightness kept.
    for (const glm::vec3& from : {red, purple}) {
      const glm::vec3 mc = mix_oklab(from, green, t);
      const double linear_chroma = oklab_chroma(from) + (oklab_chroma(green) - oklab_chroma(from)) * t;
      const float lo = std::min({mc.r, mc.g, mc.b}), hi = std::max({mc.r, mc.g, mc.b});
      const bool on_boundary = lo < 2e-3f || hi > 1.0f - 2e-3f;
      INFO("t " << t << " chroma " << oklab_chroma(mc) << " linear " << linear_chroma);
      CHECK((oklab_chroma(mc) >= linear_chroma - 2e-3 || on_boundary));
      if (t == 0.5f) CHECK(oklab_chroma(mc) > 1.3 * oklab_chroma(0.5f * (from + green)));  // RGB: muddy
    }
    // Towards grey the hue stays and only the chroma shrinks.
    const OkLab towards_grey = srgb_to_oklab(glm::dvec3(mix_oklab(red, grey, t)));
    CHECK(std::atan2(towards_grey.b, towards_grey.a) == Approx(std::atan2(x.b, x.a)).margin(0.02));
  }
}

TEST_CASE("status palettes: today's colours and the exact colour-blind-safe values", "[colours]") {
  CHECK(to_hex(status_colour(Status::correct, Palette::cvd)) == "#009e73");
  CHECK(to_hex(status_colour(Status::single, Palette::cvd)) == "#99d8c9");
  CHECK(to_hex(status_colour(Status::unbonded, Palette::cvd)) == "#9e9e9e");
  CHECK(to_hex(status_colour(Status::incorrect, Palette::cvd)) == "#d55e00");
  CHECK(to_hex(status_colour(Status::single_bonded, Palette::cvd)) == "#d55e00");
  // The default palette keeps the bytes drawn before: (0.16, 0.63, 0.24) etc.
  CHECK(to_rgb24(status_colour(Status::correct, Palette::standard)) == to_rgb24({0.16f, 0.63f, 0.24f}));
  CHECK(to_rgb24(status_colour(Status::single, Palette::standard)) == to_rgb24({0.66f, 0.89f, 0.55f}));
  CHECK(to_rgb24(status_colour(Status::unbonded, Palette::standard)) == to_rgb24({0.62f, 0.62f, 0.62f}));
  CHECK(to_rgb24(status_colour(Status::incorrect, Palette::standard)) == to_rgb24({0.86f, 0.13f, 0.13f}));
  CHECK(parse_palette("default") == Palette::standard);
  CHECK(parse_palette("cvd") == Palette::cvd);
  CHECK_FALSE(parse_palette("CVD"));
  CHECK(std::string(palette_name(Palette::cvd)) == "cvd");
  CHECK(std::string(palette_name(Palette::standard)) == "default");
  CHECK(from_rgb24(0x3366ee) == glm::vec3(0x33, 0x66, 0xee) / 255.0f);
}

TEST_CASE("the reserved colours are both palettes' statuses and the page's and renderer's backgrounds",
          "[colours]") {
  std::vector<glm::vec3> expected = all_status_colours();
  for (glm::vec3 bg : backgrounds()) expected.push_back(bg);
  for (glm::vec3 c : expected) CHECK(delta_e_from_reserved(c) == 0.0);
  // The page backgrounds are those of web-client/css/app.css (body `--bg` and the image's `.view`).
  std::ifstream in(std::string(SYNOPSET_SOURCE_DIR) + "/web-client/css/app.css");
  REQUIRE(in);
  std::stringstream css;
  css << in.rdbuf();
  const std::string text = css.str();
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(R"(--bg:\s*#([0-9a-fA-F]{6}))")));
  CHECK(std::stoul(m[1].str(), nullptr, 16) == kPageBackgrounds[0]);
  REQUIRE(std::regex_search(text, m, std::regex(R"(\.view \{[^}]*background:\s*#([0-9a-fA-F]{6}))")));
  CHECK(std::stoul(m[1].str(), nullptr, 16) == kPageBackgrounds[1]);
}

TEST_CASE("strand colours keep their distances for any number of strands", "[colours]") {
  const auto statuses = all_status_colours();
  const auto bgs = backgrounds();
  for (std::size_t n : {1, 13, 24, 300, 1585}) {
    INFO(n << " strands");
    std::vector<glm::vec3> c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = strand_colour(i);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("strand " << i << " " << to_hex(c[i]));
      CHECK(min_distance(c[i], statuses) >= kMinDeltaEFromReserved);
      CHECK(min_distance(c[i], bgs) >= kMinDeltaEFromReserved);
      if (i + 1 < n) CHECK(delta_e(c[i], c[i + 1]) >= kMinDeltaENeighbours);
    }
    for (std::size_t i = 0; i < std::min(n, kDistinctStrands); ++i)
      for (std::size_t j = i + 1; j < std::min(n, kDistinctStrands); ++j) {
        INFO(i << " vs " << j);
        CHECK(delta_e(c[i], c[j]) >= kMinDeltaEDistinct);
      }
  }
}

TEST_CASE("base-type and element colours stay away from statuses and backgrounds", "[colours]") {
  const auto statuses = all_status_colours();
  const auto bgs = backgrounds();
  const Base bases[] = {Base::A, Base::C, Base::G, Base::T, Base::other};
  for (Base b : bases) {
    INFO("base " << int(b) << " " << to_hex(base_colour(b)));
    CHECK(min_distance(base_colour(b), statuses) >= kMinDeltaEFromReserved);
    CHECK(min_distance(base_colour(b), bgs) >= kMinDeltaEFromReserved);
    for (Base o : bases)
      if (o != b) CHECK(delta_e(base_colour(b), base_colour(o)) >= kMinDeltaEFromReserved);
  }
  const char elements[] = {'C', 'N', 'O', 'P', 'H', 'S'};
  for (char e : elements) {
    INFO("element " << e << " " << to_hex(element_colour(e)));
    CHECK(min_distance(element_colour(e), statuses) >= kMinDeltaEFromReserved);
    CHECK(min_distance(element_colour(e), bgs) >= kMinDeltaEFromReserved);
    for (char o : elements)
      if (o != e) CHECK(delta_e(element_colour(e), element_colour(o)) >= kMinDeltaENeighbours);
  }
  // Before: A was (0.91, 0.30, 0.24), within a few units of the incorrect red.
  CHECK(delta_e({0.91f, 0.30f, 0.24f}, status_colour(Status::incorrect, Palette::standard)) <
        kMinDeltaEFromReserved);
}

TEST_CASE("a topology colour is kept unless it could pass for a status", "[colours]") {
  const auto kept = choose_strand_colour(0x3355aa, 3);
  CHECK_FALSE(kept.replaced);
  CHECK(to_rgb24(kept.colour) == 0x3355aa);
  // The server's old Tableau palette gave strand 4 #e15759, which reads as incorrect.
  const auto red = choose_strand_colour(0xe15759, 3);
  CHECK(red.replaced);
  CHECK(red.colour == strand_colour(3));
  for (glm::vec3 s : all_status_colours()) CHECK(choose_strand_colour(to_rgb24(s), 7).replaced);
  const auto none = choose_strand_colour(std::nullopt, 5);
  CHECK_FALSE(none.replaced);
  CHECK(none.colour == strand_colour(5));
}
