// The colour system (colours.hpp): CIEDE2000, palettes, generated strand colours, packing.
#include "synopset/renderer/colours.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/glm.hpp>

#include "synopset/renderer/draw_list.hpp"

namespace synopset::renderer {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) {
  return deg * kPi / 180.0;
}
double deg(double r) {
  return r * 180.0 / kPi;
}

double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double lab_f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

// Hue angle in degrees [0, 360); 0 for a neutral colour.
double hue(double b, double a) {
  if (a == 0.0 && b == 0.0) return 0.0;
  const double h = deg(std::atan2(b, a));
  return h < 0.0 ? h + 360.0 : h;
}

// Status palettes as bytes: the standard one is today's (0.16, 0.63, 0.24), (0.66, 0.89, 0.55),
// (0.62, 0.62, 0.62), (0.86, 0.13, 0.13) rounded to 8 bits; the colour-blind-safe one is Okabe-Ito's.
constexpr std::uint32_t kStandard[4] = {0x29a13d, 0xa8e38c, 0x9e9e9e, 0xdb2121};
constexpr std::uint32_t kCvd[4] = {0x009e73, 0x99d8c9, 0x9e9e9e, 0xd55e00};

std::size_t sequential_slot(Status s) {
  switch (s) {
    case Status::correct:
      return 0;
    case Status::single:
      return 1;
    case Status::unbonded:
      return 2;
    case Status::incorrect:
    case Status::single_bonded:
      return 3;
  }
  return 2;
}

/// Lab of the reserved colours, computed once.
const std::vector<Lab>& reserved_labs() {
  static const std::vector<Lab> labs = [] {
    std::vector<Lab> out;
    for (glm::vec3 c : reserved_colours()) out.push_back(srgb_to_lab(c));
    return out;
  }();
  return labs;
}

double min_delta_e(const Lab& x, const std::vector<Lab>& set) {
  double d = std::numeric_limits<double>::infinity();
  for (const Lab& y : set) d = std::min(d, ciede2000(x, y));
  return d;
}

// Candidate identity colours: an sRGB grid (steps of 0x11), mid lightness, some chroma, away from
// every reserved colour.
struct Candidate {
  glm::vec3 rgb;
  Lab lab;
};
std::vector<Candidate> candidates() {
  constexpr int kSteps = 15;
  std::vector<Candidate> out;
  for (int r = 0; r <= kSteps; ++r)
    for (int g = 0; g <= kSteps; ++g)
      for (int b = 0; b <= kSteps; ++b) {
        const glm::vec3 rgb = glm::vec3(float(r), float(g), float(b)) / float(kSteps);
        const Lab lab = srgb_to_lab(rgb);
        if (lab.l < 35.0 || lab.l > 85.0 || std::hypot(lab.a, lab.b) < 20.0) continue;
        if (min_delta_e(lab, reserved_labs()) < kMinDeltaEFromReserved) continue;
        out.push_back({rgb, lab});
      }
  return out;
}

// Farthest-point selection: each pick is the candidate farthest from the reserved colours and all
// earlier picks, so any two picks differ by at least the last pick's distance.
std::vector<Candidate> farthest_points(std::vector<Candidate> pool, std::size_t count) {
  std::vector<double> dist(pool.size());
  for (std::size_t i = 0; i < pool.size(); ++i) dist[i] = min_delta_e(pool[i].lab, reserved_labs());
  std::vector<Candidate> picks;
  while (picks.size() < count && !pool.empty()) {
    const auto best = std::size_t(std::max_element(dist.begin(), dist.end()) - dist.begin());
    picks.push_back(pool[best]);
    for (std::size_t i = 0; i < pool.size(); ++i)
      dist[i] = std::min(dist[i], ciede2000(pool[i].lab, pool[best].lab));
  }
  return picks;
}

// Orders the picks as a cycle in which neighbours (the last and the first included) differ by at
// least kMinDeltaENeighbours: each next colour is the earliest remaining pick far enough from the
// current one (the farthest one when none is).
std::vector<glm::vec3> neighbour_order(std::vector<Candidate> picks) {
  std::vector<glm::vec3> out{picks.front().rgb};
  Lab last = picks.front().lab;
  const Lab first = last;
  picks.erase(picks.begin());
  while (!picks.empty()) {
    const bool closing = picks.size() == 1;
    auto it = std::find_if(picks.begin(), picks.end(), [&](const Candidate& c) {
      return ciede2000(c.lab, last) >= kMinDeltaENeighbours &&
             (!closing || ciede2000(c.lab, first) >= kMinDeltaENeighbours);
    });
    if (it == picks.end())
      it = std::max_element(picks.begin(), picks.end(), [&](const Candidate& x, const Candidate& y) {
        return ciede2000(x.lab, last) < ciede2000(y.lab, last);
      });
    out.push_back(it->rgb);
    last = it->lab;
    picks.erase(it);
  }
  return out;
}

/// Period of the identity sequence: more than kDistinctStrands, so the first 24 are all different.
constexpr std::size_t kIdentityPeriod = 32;

const std::vector<glm::vec3>& identity_sequence() {
  static const std::vector<glm::vec3> seq = neighbour_order(farthest_points(candidates(), kIdentityPeriod));
  return seq;
}

}  // namespace

OkLab srgb_to_oklab(glm::dvec3 srgb) {
  const double r = srgb_to_linear(srgb.r), g = srgb_to_linear(srgb.g), b = srgb_to_linear(srgb.b);
  const double l = std::cbrt(0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b);
  const double m = std::cbrt(0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b);
  const double s = std::cbrt(0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b);
  return {0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
          1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
          0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s};
}

namespace {

glm::dvec3 oklab_to_linear(const OkLab& lab) {
  const double l = std::pow(lab.l + 0.3963377774 * lab.a + 0.2158037573 * lab.b, 3.0);
  const double m = std::pow(lab.l - 0.1055613458 * lab.a - 0.0638541728 * lab.b, 3.0);
  const double s = std::pow(lab.l - 0.0894841775 * lab.a - 1.2914855480 * lab.b, 3.0);
  return {4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
          -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
          -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s};
}

bool in_gamut(const glm::dvec3& linear) {
  constexpr double e = 1e-6;
  return linear.r >= -e && linear.g >= -e && linear.b >= -e && linear.r <= 1 + e && linear.g <= 1 + e &&
         linear.b <= 1 + e;
}

}  // namespace

glm::dvec3 oklab_to_srgb(const OkLab& lab) {
  const glm::dvec3 c = oklab_to_linear(lab);
  return {linear_to_srgb(c.r), linear_to_srgb(c.g), linear_to_srgb(c.b)};
}

glm::vec3 mix_oklab(glm::vec3 x, glm::vec3 y, float t) {
  if (t <= 0.0f) return x;
  if (t >= 1.0f) return y;
  const OkLab p = srgb_to_oklab(glm::dvec3(x)), q = srgb_to_oklab(glm::dvec3(y));
  const double u = t, cp = std::hypot(p.a, p.b), cq = std::hypot(q.a, q.b);
  constexpr double kGrey = 1e-4;
  double hp = std::atan2(p.b, p.a), hq = std::atan2(q.b, q.a);
  if (cp < kGrey) hp = hq;
  if (cq < kGrey) hq = hp;
  double dh = std::remainder(hq - hp, 2.0 * kPi);
  const double l = p.l + (q.l - p.l) * u, h = hp + dh * u;
  double c = cp + (cq - cp) * u;
  // Outside sRGB (a bright hue between two others): the most chroma that fits, same lightness and hue.
  if (!in_gamut(oklab_to_linear({l, c * std::cos(h), c * std::sin(h)}))) {
    double lo = 0.0, hi = c;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (in_gamut(oklab_to_linear({l, mid * std::cos(h), mid * std::sin(h)})) ? lo : hi) = mid;
    }
    c = lo;
  }
  return glm::vec3(oklab_to_srgb({l, c * std::cos(h), c * std::sin(h)}));
}

glm::vec3 faded_colour(glm::vec3 colour, glm::vec3 background) {
  const OkLab p = srgb_to_oklab(glm::dvec3(colour)), q = srgb_to_oklab(glm::dvec3(background));
  // a and b scale toward the background's together: the hue stays (exactly so over a grey background).
  return glm::vec3(oklab_to_srgb({p.l + (q.l - p.l) * kFadeLightness, p.a + (q.a - p.a) * kFadeChroma,
                                  p.b + (q.b - p.b) * kFadeChroma}));
}

double oklab_chroma(glm::vec3 srgb) {
  const OkLab c = srgb_to_oklab(glm::dvec3(srgb));
  return std::hypot(c.a, c.b);
}

Lab srgb_to_lab(glm::dvec3 srgb) {
  const double r = srgb_to_linear(srgb.r), g = srgb_to_linear(srgb.g), b = srgb_to_linear(srgb.b);
  const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double fx = lab_f(x / 0.95047), fy = lab_f(y / 1.0), fz = lab_f(z / 1.08883);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

double ciede2000(const Lab& x, const Lab& y) {
  const double c_mean = (std::hypot(x.a, x.b) + std::hypot(y.a, y.b)) / 2.0;
  const double c7 = std::pow(c_mean, 7.0), k7 = std::pow(25.0, 7.0);
  const double g = 0.5 * (1.0 - std::sqrt(c7 / (c7 + k7)));
  const double a1 = (1.0 + g) * x.a, a2 = (1.0 + g) * y.a;
  const double c1 = std::hypot(a1, x.b), c2 = std::hypot(a2, y.b);
  const double h1 = hue(x.b, a1), h2 = hue(y.b, a2);
  double dh = 0.0;
  if (c1 * c2 != 0.0) {
    dh = h2 - h1;
    if (dh > 180.0) dh -= 360.0;
    if (dh < -180.0) dh += 360.0;
  }
  const double dl = y.l - x.l, dc = c2 - c1;
  const double dhh = 2.0 * std::sqrt(c1 * c2) * std::sin(rad(dh) / 2.0);
  const double l_mean = (x.l + y.l) / 2.0, cp_mean = (c1 + c2) / 2.0;
  double h_mean = h1 + h2;
  if (c1 * c2 != 0.0) {
    if (std::abs(h1 - h2) <= 180.0)
      h_mean = (h1 + h2) / 2.0;
    else
      h_mean = h1 + h2 < 360.0 ? (h1 + h2 + 360.0) / 2.0 : (h1 + h2 - 360.0) / 2.0;
  }
  const double t = 1.0 - 0.17 * std::cos(rad(h_mean - 30.0)) + 0.24 * std::cos(rad(2.0 * h_mean)) +
                   0.32 * std::cos(rad(3.0 * h_mean + 6.0)) - 0.20 * std::cos(rad(4.0 * h_mean - 63.0));
  const double d_theta = 30.0 * std::exp(-std::pow((h_mean - 275.0) / 25.0, 2.0));
  const double cp7 = std::pow(cp_mean, 7.0);
  const double rc = 2.0 * std::sqrt(cp7 / (cp7 + k7));
  const double l50 = (l_mean - 50.0) * (l_mean - 50.0);
  const double sl = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double sc = 1.0 + 0.045 * cp_mean, sh = 1.0 + 0.015 * cp_mean * t;
  const double rt = -std::sin(rad(2.0 * d_theta)) * rc;
  const double tl = dl / sl, tc = dc / sc, th = dhh / sh;
  return std::sqrt(tl * tl + tc * tc + th * th + rt * tc * th);
}

double delta_e(glm::vec3 x, glm::vec3 y) {
  return ciede2000(srgb_to_lab(x), srgb_to_lab(y));
}

glm::vec3 from_rgb24(std::uint32_t rgb) {
  return glm::vec3(float((rgb >> 16) & 0xff), float((rgb >> 8) & 0xff), float(rgb & 0xff)) / 255.0f;
}

std::uint32_t to_rgb24(glm::vec3 srgb) {
  const auto byte = [](float v) { return std::uint32_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return (byte(srgb.r) << 16) | (byte(srgb.g) << 8) | byte(srgb.b);
}

std::string to_hex(glm::vec3 srgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%06x", unsigned(to_rgb24(srgb)));
  return buf;
}

std::optional<Palette> parse_palette(std::string_view name) {
  if (name == "default") return Palette::standard;
  if (name == "cvd") return Palette::cvd;
  return std::nullopt;
}

const char* palette_name(Palette palette) {
  return palette == Palette::cvd ? "cvd" : "default";
}

glm::vec3 status_colour(Status status, Palette palette) {
  return from_rgb24((palette == Palette::cvd ? kCvd : kStandard)[sequential_slot(status)]);
}

std::array<glm::vec3, 4> sequential_colours(Palette palette) {
  return {status_colour(Status::correct, palette), status_colour(Status::single, palette),
          status_colour(Status::unbonded, palette), status_colour(Status::incorrect, palette)};
}

const std::vector<glm::vec3>& reserved_colours() {
  static const std::vector<glm::vec3> colours = [] {
    std::vector<glm::vec3> out;
    for (Palette p : {Palette::standard, Palette::cvd})
      for (glm::vec3 c : sequential_colours(p)) out.push_back(c);
    out.push_back(from_rgb24(kRendererBackground));
    for (std::uint32_t bg : kPageBackgrounds) out.push_back(from_rgb24(bg));
    return out;
  }();
  return colours;
}

double delta_e_from_reserved(glm::vec3 colour) {
  return min_delta_e(srgb_to_lab(colour), reserved_labs());
}

double delta_e_from_statuses(glm::vec3 colour) {
  const Lab lab = srgb_to_lab(colour);
  double d = std::numeric_limits<double>::infinity();
  for (Palette p : {Palette::standard, Palette::cvd})
    for (glm::vec3 c : sequential_colours(p)) d = std::min(d, ciede2000(lab, srgb_to_lab(c)));
  return d;
}

glm::vec3 strand_colour(std::size_t index) {
  const auto& seq = identity_sequence();
  return seq[index % seq.size()];
}

glm::vec3 base_colour(Base base) {
  switch (base) {
    case Base::A:
      return from_rgb24(0x3366ee);
    case Base::C:
      return from_rgb24(0x11aadd);
    case Base::G:
      return from_rgb24(0xee1188);
    case Base::T:
      return from_rgb24(0xffbb00);
    case Base::other:
      break;
  }
  return from_rgb24(0x775533);
}

glm::vec3 element_colour(char element) {
  switch (element) {
    case 'C':
      return from_rgb24(0x445566);
    case 'N':
      return from_rgb24(0x5577ff);
    case 'O':
      return from_rgb24(0xee22aa);
    case 'P':
      return from_rgb24(0xffaa00);
    case 'H':
      return from_rgb24(0xccbbee);
    default:
      return from_rgb24(0x886600);
  }
}

StrandColourChoice choose_strand_colour(std::optional<std::uint32_t> requested, std::size_t index) {
  if (requested) {
    const glm::vec3 c = from_rgb24(*requested);
    if (delta_e_from_statuses(c) >= kMinDeltaEFromReserved) return {c, false};
    return {strand_colour(index), true};
  }
  return {strand_colour(index), false};
}

Rgba8 pack_rgba(glm::vec3 rgb, float alpha) {
  const auto byte = [](float v) { return Rgba8(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return byte(rgb.r) | (byte(rgb.g) << 8) | (byte(rgb.b) << 16) | (byte(alpha) << 24);
}

glm::vec4 unpack_rgba(Rgba8 c) {
  return glm::vec4(float(c & 0xff), float((c >> 8) & 0xff), float((c >> 16) & 0xff), float(c >> 24)) / 255.0f;
}

}  // namespace synopset::renderer
