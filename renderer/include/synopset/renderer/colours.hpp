#pragma once
// The only place colours are chosen (SPEC §8): status colours of both palettes, strand identity
// colours, base-type and element colours, and the colour difference (CIEDE2000) that keeps them apart.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// CIELAB coordinates (D65 white).
struct Lab {
  double l = 0.0, a = 0.0, b = 0.0;
};

/// OKLab coordinates (Ottosson 2020): L in [0, 1], a and b about [-0.4, 0.4].
struct OkLab {
  double l = 0.0, a = 0.0, b = 0.0;
};
/// sRGB in [0, 1] (gamma-encoded) -> OKLab, and back (clamped to [0, 1]). Transitions blend colours in
/// OKLab (the shaders' oklab.glsl is the same arithmetic).
OkLab srgb_to_oklab(glm::dvec3 srgb);
glm::dvec3 oklab_to_srgb(const OkLab& lab);
/// The colour a fraction t of the way from x to y (x at t = 0, y at t = 1), interpolated in OKLab's
/// polar form: lightness and chroma linearly, hue along the shorter arc (a grey end takes the other
/// end's hue), so the way between two colours is never muddier than its ends.
glm::vec3 mix_oklab(glm::vec3 x, glm::vec3 y, float t);
/// OKLab chroma sqrt(a^2 + b^2) of an sRGB colour: how far from grey it is.
double oklab_chroma(glm::vec3 srgb);

/// sRGB in [0, 1] (gamma-encoded, as in "#rrggbb") -> linear -> XYZ (D65) -> CIELAB.
Lab srgb_to_lab(glm::dvec3 srgb);
/// CIEDE2000 colour difference (Sharma, Wu, Dalal 2005; kL = kC = kH = 1).
double ciede2000(const Lab& x, const Lab& y);
/// CIEDE2000 between two sRGB colours in [0, 1].
double delta_e(glm::vec3 x, glm::vec3 y);

/// Least CIEDE2000 between an identity, base or element colour and any reserved colour.
constexpr double kMinDeltaEFromReserved = 20.0;
/// Least CIEDE2000 between the identity colours of strands k and k + 1.
constexpr double kMinDeltaENeighbours = 15.0;
/// Least CIEDE2000 between any two of the first kDistinctStrands identity colours.
constexpr double kMinDeltaEDistinct = 10.0;
constexpr std::size_t kDistinctStrands = 24;

/// 0xRRGGBB -> sRGB in [0, 1].
glm::vec3 from_rgb24(std::uint32_t rgb);
/// sRGB in [0, 1] (clamped, rounded) -> 0xRRGGBB.
std::uint32_t to_rgb24(glm::vec3 srgb);
/// "#rrggbb" (lower case).
std::string to_hex(glm::vec3 srgb);

/// "default" -> standard, "cvd" -> cvd; empty for anything else.
std::optional<Palette> parse_palette(std::string_view name);
/// "default" or "cvd".
const char* palette_name(Palette palette);

/// A nucleotide status's colour: standard (green, light green, grey, red) or the colour-blind-safe
/// palette (#009E73, #99D8C9, #9E9E9E, #D55E00). single_bonded is drawn as incorrect.
glm::vec3 status_colour(Status status, Palette palette);
/// The four status colours in the order of the sequential bar: correct, single, unbonded, incorrect.
std::array<glm::vec3, 4> sequential_colours(Palette palette);

/// Fading (issue 22: what lies outside the selection or the status filter): the share of the way to
/// the background a faded colour goes in OKLab lightness, and in chroma (a, b). Chroma goes further
/// so that a faded status colour keeps its hue but reads as no status colour (a faded green is not the
/// light green of `single`).
constexpr float kFadeLightness = 0.7f;
constexpr float kFadeChroma = 0.85f;
/// Least CIEDE2000 between a faded status, identity, base or element colour and any status colour.
constexpr double kMinDeltaEFadedFromStatus = 10.0;
/// `colour` faded toward `background` (kFadeLightness, kFadeChroma in OKLab): nearer the background,
/// hue kept.
glm::vec3 faded_colour(glm::vec3 colour, glm::vec3 background);

/// The renderer's default clear colour (Scene::background) and the web page's backgrounds (body and
/// view, web-client/css/app.css).
constexpr std::uint32_t kRendererBackground = 0xffffff;
constexpr std::array<std::uint32_t, 2> kPageBackgrounds{0x0f131a, 0x0b0e13};

/// Colours nothing else may come near (kMinDeltaEFromReserved): the status colours of both
/// palettes and the backgrounds.
const std::vector<glm::vec3>& reserved_colours();
/// Least CIEDE2000 from `colour` to any reserved colour.
double delta_e_from_reserved(glm::vec3 colour);
/// Least CIEDE2000 from `colour` to any status colour of either palette.
double delta_e_from_statuses(glm::vec3 colour);

/// Identity colour of the strand at 0-based position `index`, for any index: a sequence generated
/// once (farthest-point selection in CIEDE2000 over an sRGB grid, away from every reserved colour),
/// repeating with a period of at least kDistinctStrands. Thread-safe.
glm::vec3 strand_colour(std::size_t index);
/// Base-type colour (All-NT close to the camera).
glm::vec3 base_colour(Base base);
/// Element colour of an atom (Atomistic): C, N, O, P, H, anything else.
glm::vec3 element_colour(char element);

/// A strand's identity colour: the topology's `color=` (0xRRGGBB) unless it lies within
/// kMinDeltaEFromReserved of a status colour of either palette (then `replaced` and
/// strand_colour(index)); strand_colour(index) when there is none.
struct StrandColourChoice {
  glm::vec3 colour{0.5f};
  bool replaced = false;
};
StrandColourChoice choose_strand_colour(std::optional<std::uint32_t> requested, std::size_t index);

}  // namespace synopset::renderer
