// One scene pipeline (issue 18): `synopset render` and the REST image of the same frame, level and size
// decode to the same pixels (quality full, camera auto, pbc center), at every level and in the middle
// of the transitions that morph layouts into simulated positions.
#include <signal.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../net/temp_dir.hpp"
#include "run_synopset.hpp"
#include "serve_process.hpp"
#include "synopset/renderer/image.hpp"

using namespace synopset;
using namespace synopset::testing;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 480, kHeight = 270;
const double kLevels[] = {1.0, 2.0, 3.0, 4.0, 4.5, 5.0, 5.2, 5.5, 6.0, 7.0};

/// A dataset as the server discovers it and as the CLI is given it.
struct Case {
  std::string id;
  fs::path dir;
  std::string cli_files;  ///< topology, trajectory and the design / layout options, quoted
  std::size_t frame = 0;
};

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

/// Waits until the server says the dataset is ready.
bool wait_dataset_ready(unsigned short port, const std::string& id) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < end) {
    const auto r = http_get(port, "/api/datasets/" + id);
    if (r.status == 200 && nlohmann::json::parse(r.body).value("ready", false)) return true;
    std::this_thread::sleep_for(100ms);
  }
  return false;
}

long differing_pixels(const renderer::Image& a, const renderer::Image& b) {
  long n = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4)
    n += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2];
  return n;
}

long drawn_pixels(const renderer::Image& img) {
  long n = 0;
  const std::uint8_t* bg = img.pixel(0, 0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      n += p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2];
    }
  return n;
}

/// The REST image and the `synopset render` image of one frame at `level` (quality full, camera auto,
/// pbc center), both decoded.
std::pair<renderer::Image, renderer::Image> rest_and_cli(const Case& c, unsigned short port, double level,
                                                         const fs::path& tmp) {
  const std::string target = "/api/datasets/" + c.id + "/frames/" + std::to_string(c.frame) +
                             "/image?format=png&quality=full&pbc=center&width=" + std::to_string(kWidth) +
                             "&height=" + std::to_string(kHeight) + "&level=" + std::to_string(level);
  const auto rest = http_get(port, target);
  INFO(target << " -> " << rest.status << " " << rest.body.substr(0, 200));
  REQUIRE(rest.status == 200);
  const fs::path png = tmp / "cli.png";
  const auto cli = run_synopset("render " + c.cli_files + " --frame " + std::to_string(c.frame) +
                                    " --level " + std::to_string(level) + " --size " +
                                    std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                    " --quality full --camera auto --pbc center -o " + quoted(png),
                                tmp);
  INFO(cli.err);
  REQUIRE(cli.status == 0);
  return {renderer::decode_png({rest.body.begin(), rest.body.end()}),
          renderer::decode_png(std::vector<std::uint8_t>(
              std::istreambuf_iterator<char>(*std::make_unique<std::ifstream>(png, std::ios::binary)), {}))};
}

void check_parity(const Case& c, unsigned short port, const fs::path& tmp) {
  for (double level : kLevels) {
    INFO(c.id << " frame " << c.frame << " level " << level);
    const auto [a, b] = rest_and_cli(c, port, level, tmp);
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    CHECK(drawn_pixels(a) > 200);
    CHECK(differing_pixels(a, b) == 0);
  }
}

/// Drawn pixels of `img` farther than one pixel (8-neighbourhood) from every drawn pixel of `outline`
/// (same size).
long drawn_outside(const renderer::Image& img, const renderer::Image& outline) {
  const std::uint8_t* bg = outline.pixel(0, 0);
  auto drawn = [&](const renderer::Image& m, int x, int y) {
    const std::uint8_t* p = m.pixel(x, y);
    return p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2];
  };
  long n = 0;
  for (int y = 1; y + 1 < img.height; ++y)
    for (int x = 1; x + 1 < img.width; ++x) {
      if (!drawn(img, x, y)) continue;
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) near = drawn(outline, x + dx, y + dy);
      n += !near;
    }
  return n;
}

std::shared_ptr<void> serving(const std::vector<Case>& cases, const fs::path& tmp, unsigned short& port) {
  {
    ReservedPort free;
    port = free.port();
  }
  const auto log = tmp / "serve.log";
  std::vector<std::string> args = {"--port", std::to_string(port), "--cache-dir", (tmp / "cache").string()};
  for (const auto& c : cases) args.push_back(c.dir.string());
  const pid_t pid = spawn_serve(args, log);
  std::shared_ptr<void> stop(nullptr, [pid](void*) {
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
  });
  bool up = wait_healthy(port, std::chrono::seconds(60));
  for (const auto& c : cases) up = up && wait_dataset_ready(port, c.id);
  INFO(slurp(log));
  REQUIRE(up);
  return stop;
}

/// A real oxDNA run (committed, trimmed): four circular strands, a pairs design, generated layouts.
Case tetrahedron(std::size_t frame) {
  const fs::path tetra = fs::path(SYNOPSET_TRIMMED_RUNS) / "tetrahedron-25C";
  return {"tetrahedron-25C", tetra,
          quoted(tetra / "tetra.top") + " " + quoted(tetra / "trajectory.dat") + " --design " +
              quoted(tetra / "designed_pairs.txt"),
          frame};
}

}  // namespace

TEST_CASE("synopset render and REST images decode to the same pixels at levels 1 to 7 and mid-transition",
          "[app][gl][scene]") {
  TempDir tmp;
  const Case real = tetrahedron(5);
  // A demo dataset: a design pairs file and both layout files.
  const fs::path demo_dir = tmp.path() / "tiny";
  write_tiny_demo(demo_dir);
  const Case demo{"tiny", demo_dir,
                  quoted(demo_dir / demo::kTopologyFile) + " " + quoted(demo_dir / demo::kTrajectoryFile) +
                      " --design " + quoted(demo_dir / demo::kPairsFile) + " --layout2d " +
                      quoted(demo_dir / demo::kLayout2dFile) + " --layout3d " +
                      quoted(demo_dir / demo::kLayout3dFile),
                  12};
  // The same directory given to render as DATASET_DIR: found as the server finds it (the same files).
  const Case demo_as_dir{"tiny", demo_dir, quoted(demo_dir), 12};
  unsigned short port = 0;
  const auto server = serving({real, demo}, tmp.path(), port);
  check_parity(real, port, tmp.path());
  check_parity(demo, port, tmp.path());
  check_parity(demo_as_dir, port, tmp.path());
}

TEST_CASE("at level 5.2 the nucleotides appear inside the snakes in synopset render and REST images",
          "[app][gl][scene]") {
  // Paper, Precise Snakes > All-NT: both layers are smoothed with one shrinking window, so the
  // nucleotides grow out of the snakes where the snakes are. The trimmed tetrahedron has 8 frames: the
  // radius-10 window of level 5.2 and the radius-12 window of level 5 both span all of them, so the
  // snakes of 5.2 are those of 5 and the level-5 image is their silhouette. Before issue 19 the
  // nucleotides were drawn raw beside the snakes.
  TempDir tmp;
  const Case real = tetrahedron(4);
  unsigned short port = 0;
  const auto server = serving({real}, tmp.path(), port);
  const auto [rest5, cli5] = rest_and_cli(real, port, 5.0, tmp.path());
  const auto [rest52, cli52] = rest_and_cli(real, port, 5.2, tmp.path());
  auto check_inside = [](const char* who, const renderer::Image& img, const renderer::Image& snakes) {
    const long drawn = drawn_pixels(img), outside = drawn_outside(img, snakes);
    INFO(who << ": " << outside << " of " << drawn << " drawn pixels outside the snakes' silhouette");
    CHECK(drawn_pixels(snakes) > 2000);
    CHECK(double(outside) <= 0.01 * double(drawn));
  };
  check_inside("REST", rest52, rest5);
  check_inside("CLI", cli52, cli5);
}

TEST_CASE("synopset render of a dataset directory draws what the files it holds draw", "[app][gl][scene]") {
  TempDir tmp;
  const fs::path tetra = fs::path(SYNOPSET_TRIMMED_RUNS) / "tetrahedron-25C";
  const auto render = [&](const std::string& inputs, const std::string& name) {
    const fs::path png = tmp.path() / name;
    const auto r = run_synopset("render " + inputs + " --frame 3 --level 6 --size 320x180 -o " + quoted(png),
                                tmp.path());
    INFO(r.err);
    REQUIRE(r.status == 0);
    std::ifstream in(png, std::ios::binary);
    return renderer::decode_png(std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {}));
  };
  const auto dir = render(quoted(tetra), "dir.png");
  const auto files = render(quoted(tetra / "tetra.top") + " " + quoted(tetra / "trajectory.dat") +
                                " --design " + quoted(tetra / "designed_pairs.txt"),
                            "files.png");
  CHECK(drawn_pixels(dir) > 200);
  CHECK(differing_pixels(dir, files) == 0);
  const auto r = run_synopset("render " + quoted(tmp.path()) + " --frame 0 --level 1 -o x.png", tmp.path());
  CHECK(r.status == 1);  // a directory without a dataset is refused, naming it
  CHECK_THAT(r.err, Catch::Contains(tmp.path().string()));
}
