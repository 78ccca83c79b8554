// What a person sees: a 768-nt frame with exactly 2 misbonded nucleotides shows about that much red
// (the incorrect colour) and no more, at every level, in REST images and in `synopset render`.
// Before the one colour system, the server's strand 4 and the CLI's adenine were red as well.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include "server_fixture.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/image.hpp"
#include "test_data.hpp"

using namespace synopset;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 960, kHeight = 540;
constexpr double kMisbonded = 2.0, kNucleotides = 768.0;

/// Rewrites the demo's design as the pairs of its most bonded frame, less one pair: those two
/// nucleotides are bonded without a design partner (drawn as incorrect), every other one as designed.
/// Returns the frame.
std::size_t write_two_misbond_design(const fs::path& dir) {
  const auto top = trajectory::read_topology(dir / demo::kTopologyFile);
  trajectory::StoreOptions so;
  so.use_cache = false;
  auto store = trajectory::TrajectoryStore::open(dir / demo::kTrajectoryFile, top.size(), so);
  analysis::PairFinder finder(top, {});
  std::vector<analysis::Pair> pairs, best_pairs;
  std::size_t best = 0;
  trajectory::Frame f;
  for (std::size_t k = 0; k < store->frame_count(); ++k) {
    store->read_frame(k, f);
    finder.find_into(f, pairs);
    if (pairs.size() > best_pairs.size()) best_pairs = pairs, best = k;
  }
  std::vector<std::int32_t> partner;
  analysis::lowest_energy_partners_into(top.size(), best_pairs, partner);
  std::vector<analysis::Pair> design;
  for (std::size_t i = 0; i < partner.size(); ++i)
    if (partner[i] > std::int32_t(i) && partner[std::size_t(partner[i])] == std::int32_t(i))
      design.push_back({std::int32_t(i), partner[i]});
  REQUIRE(design.size() > 100);
  design.erase(design.begin() + std::ptrdiff_t(design.size() / 2));  // a pair in the middle
  std::ofstream out(dir / demo::kPairsFile, std::ios::trunc);
  for (const auto& p : design) out << p.i << " " << p.j << "\n";
  out.close();
  // The design has the two misbonded nucleotides the test is about, and no others.
  const auto d = analysis::load_design(dir / demo::kPairsFile, top);
  const auto status = analysis::compute_status(top, d, best_pairs);
  REQUIRE(status.size() == std::size_t(kNucleotides));
  const auto red = std::count_if(status.begin(), status.end(), [](analysis::Status s) {
    return s == analysis::Status::incorrect || s == analysis::Status::single_bonded;
  });
  REQUIRE(red == std::ptrdiff_t(kMisbonded));
  return best;
}

struct RedCount {
  long red = 0, drawn = 0;
  double fraction() const { return drawn > 0 ? double(red) / double(drawn) : 0.0; }
};

/// Pixels a person reads as `incorrect`: the status colour's hue (within 10 degrees) and at least 0.6 of
/// its chroma per lightness. Shading scales linear RGB, which keeps both, so a shaded red still counts;
/// the old palettes' reds (#e15759, adenine's (0.91, 0.30, 0.24)) count too.
RedCount count_status_pixels(const renderer::Image& img, glm::vec3 status) {
  const renderer::Lab ref = renderer::srgb_to_lab(status);
  const double ref_hue = std::atan2(ref.b, ref.a), ref_ratio = std::hypot(ref.a, ref.b) / (ref.l + 16.0);
  const std::uint8_t* bg = img.pixel(0, 0);
  RedCount c;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]) continue;
      ++c.drawn;
      const renderer::Lab lab = renderer::srgb_to_lab(glm::dvec3(p[0], p[1], p[2]) / 255.0);
      const double chroma = std::hypot(lab.a, lab.b);
      double dh = std::abs(std::atan2(lab.b, lab.a) - ref_hue);
      dh = std::min(dh, 2.0 * M_PI - dh);
      if (chroma > 5.0 && dh <= 10.0 * M_PI / 180.0 && chroma / (lab.l + 16.0) >= 0.6 * ref_ratio) ++c.red;
    }
  return c;
}

/// Levels 1-4 draw the structure flat in front of the camera: both misbonded nucleotides show. From
/// level 5 on they may be behind others; there the red only must not be more than theirs.
void check_red(const renderer::Image& img, float level, glm::vec3 incorrect) {
  const RedCount c = count_status_pixels(img, incorrect);
  INFO("level " << level << ": " << c.red << " red of " << c.drawn << " drawn pixels");
  REQUIRE(c.drawn > 1000);
  const double expected = kMisbonded / kNucleotides;
  CHECK(c.fraction() <= 3.0 * expected);
  if (level < 4.5f) CHECK(c.red > 0);
  // The bar: red is the last 2/768 of its length (at least 2 full-height columns, square end).
  if (level == 1.0f) CHECK(c.fraction() >= 0.25 * expected);
}

renderer::Image read_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  return renderer::decode_png({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
}

const float kLevels[] = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f};

bool reads_as(glm::vec3 colour, glm::vec3 status, float shade) {
  renderer::Image img;
  img.width = 2;
  img.height = 1;
  const glm::vec3 shaded = renderer::from_rgb24(renderer::to_rgb24(colour * shade));
  img.rgba = {255, 255, 255, 255, 0, 0, 0, 255};  // the first pixel is the background
  for (int c = 0; c < 3; ++c) img.rgba[4 + std::size_t(c)] = std::uint8_t(shaded[c] * 255.0f + 0.5f);
  return count_status_pixels(img, status).red == 1;
}

}  // namespace

TEST_CASE("the red-pixel count sees the old palettes' reds and none of the new colours", "[net][colours]") {
  using renderer::Palette;
  const glm::vec3 red = renderer::status_colour(renderer::Status::incorrect, Palette::standard);
  for (float shade : {1.0f, 0.7f}) {
    CHECK(reads_as(red, red, shade));
    CHECK(reads_as(renderer::from_rgb24(0xe15759), red, shade));  // the server's old strand 4
    CHECK(reads_as({0.91f, 0.30f, 0.24f}, red, shade));           // the old adenine
    for (std::size_t s = 0; s < 32; ++s) CHECK_FALSE(reads_as(renderer::strand_colour(s), red, shade));
    for (auto b : {renderer::Base::A, renderer::Base::C, renderer::Base::G, renderer::Base::T})
      CHECK_FALSE(reads_as(renderer::base_colour(b), red, shade));
    for (char e : {'C', 'N', 'O', 'P', 'H'}) CHECK_FALSE(reads_as(renderer::element_colour(e), red, shade));
    for (auto st : {renderer::Status::correct, renderer::Status::single, renderer::Status::unbonded})
      CHECK_FALSE(reads_as(renderer::status_colour(st, Palette::standard), red, shade));
  }
}

TEST_CASE("REST images of a frame with 2 misbonded nucleotides of 768 show that much red",
          "[net][gl][colours]") {
  std::size_t frame = 0;
  testing::ServerFixture f(30, {}, [&](const fs::path& dir) { frame = write_two_misbond_design(dir); });
  REQUIRE(f.dataset->wait_ready(std::chrono::seconds(120)));
  const glm::vec3 red = renderer::status_colour(renderer::Status::incorrect, renderer::Palette::standard);
  for (float level : kLevels) {
    const std::string target = "/api/datasets/" + f.dataset->id() + "/frames/" + std::to_string(frame) +
                               "/image?format=png&width=" + std::to_string(kWidth) +
                               "&height=" + std::to_string(kHeight) + "&level=" + std::to_string(level);
    const auto r = testing::http_get(f.port(), target);
    INFO(target << " -> " << r.status << " " << r.body.substr(0, 200));
    REQUIRE(r.status == 200);
    check_red(renderer::decode_png({r.body.begin(), r.body.end()}), level, red);
  }
}

TEST_CASE(
    "synopset render of a frame with 2 misbonded nucleotides of 768 shows that much red, in both palettes",
    "[net][gl][colours]") {
  testing::TempDir tmp;
  const fs::path dir = tmp.path() / "demo";
  demo::DemoOptions o;
  o.nucleotides = 768;
  o.frames = 30;
  o.seed = 1;
  demo::write_demo(dir, o);
  const std::size_t frame = write_two_misbond_design(dir);
  for (const char* palette : {"default", "cvd"}) {
    const glm::vec3 red =
        renderer::status_colour(renderer::Status::incorrect, *renderer::parse_palette(palette));
    for (float level : kLevels) {
      const fs::path png = tmp.path() / "out.png";
      const std::string cmd =
          std::string(SYNOPSET_BINARY) + " render " + (dir / demo::kTopologyFile).string() + " " +
          (dir / demo::kTrajectoryFile).string() + " --frame " + std::to_string(frame) + " --level " +
          std::to_string(level) + " --design " + (dir / demo::kPairsFile).string() + " --layout2d " +
          (dir / demo::kLayout2dFile).string() + " --layout3d " + (dir / demo::kLayout3dFile).string() +
          " --model oxdna2 --palette " + palette + " --size " + std::to_string(kWidth) + "x" +
          std::to_string(kHeight) + " --cache-dir " + (tmp.path() / "cache").string() + " -o " +
          png.string() + " 2>/dev/null";
      INFO(cmd);
      REQUIRE(std::system(cmd.c_str()) == 0);
      INFO("palette " << palette);
      check_red(read_png(png), level, red);
    }
  }
}
