// `synopset video` (issue 23) as a user runs it: the file decodes back (libavformat) with the codec, size,
// frame count and duration the tour asks for, and its frames at whole simulation frames are the images
// `synopset render` draws of the same frame and level.
#include <catch2/catch.hpp>

#include <fstream>

#include "../net/temp_dir.hpp"
#include "run_synopset.hpp"
#include "synopset/renderer/image.hpp"
#include "video_decode.hpp"

using namespace synopset;
using namespace synopset::testing;
namespace fs = std::filesystem;

namespace {

const fs::path kTetra = fs::path(SYNOPSET_TRIMMED_RUNS) / "tetrahedron-25C";  // 8 frames, 240 nt

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

fs::path write_tour(const fs::path& dir, const std::string& json) {
  const fs::path file = dir / "tour.json";
  std::ofstream(file) << json;
  return file;
}

renderer::Image read_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return renderer::decode_png(std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {}));
}

}  // namespace

TEST_CASE("synopset video writes MP4 and WebM files with the tour's codec and size and frames and duration",
          "[app][gl][video]") {
  TempDir tmp;
  // Two segments: frames [0, 6) at 3 frames/s (2 s) while the level goes 4 -> 5 (the transition plays),
  // then frame 6 held for 1 s while it goes 5 -> 6, captioned. 10 frames/s: 30 frames, 3 s.
  const fs::path tour = write_tour(tmp.path(), R"({"width": 320, "height": 180, "fps": 10, "quality": 28,
      "segments": [{"from": 0, "to": 6, "speed": 3, "level": 4, "to_level": 5},
                   {"from": 6, "duration_s": 1, "level": 5, "to_level": 6, "caption": "held at frame 6"}]})");
  for (const auto& [name, codec] : {std::pair{"tour.mp4", "h264"}, std::pair{"tour.webm", "vp9"}}) {
    INFO(name);
    const fs::path out = tmp.path() / name;
    const auto r = run_synopset("video " + quoted(kTetra) + " --tour " + quoted(tour) + " -o " + quoted(out),
                                tmp.path());
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("30/30 frames"));  // the progress bar's last line
    const DecodedVideo v = decode_video(out);
    CHECK(v.codec == codec);
    CHECK(v.width == 320);
    CHECK(v.height == 180);
    CHECK(v.frames.size() == 30);
    CHECK(v.fps == Approx(10.0));
    CHECK(v.duration_s == Approx(3.0).margin(0.1));
    // The picture changes: the transition plays and the held frame's caption shows.
    CHECK(psnr(v.frames.front(), v.frames.back()) < 30.0);
  }
}

TEST_CASE(
    "video frames at whole simulation frames match synopset render of the frame and level (PSNR >= 30 dB)",
    "[app][gl][video]") {
  TempDir tmp;
  // One simulation frame per video frame (speed == fps): every video frame is at a whole frame time. PSNR of
  // the luma: 4:2:0 halves the colour resolution, so the thin coloured lines of a 320x180 frame keep about
  // 28 dB over RGB at any CRF (12 or 23 alike).
  const fs::path tour =
      write_tour(tmp.path(), R"({"width": 320, "height": 180, "fps": 5, "quality": 12, "auto_camera": false,
      "segments": [{"from": 0, "to": 6, "speed": 5, "level": 6},
                   {"from": 2, "duration_s": 0.4, "level": 3}]})");
  const fs::path out = tmp.path() / "match.mp4";
  const auto r =
      run_synopset("video " + quoted(kTetra) + " --tour " + quoted(tour) + " -o " + quoted(out), tmp.path());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const DecodedVideo v = decode_video(out);
  REQUIRE(v.frames.size() == 8);
  const auto render = [&](int frame, double level) {
    const fs::path png = tmp.path() / "render.png";
    const auto rr = run_synopset(
        "render " + quoted(kTetra / "tetra.top") + " " + quoted(kTetra / "trajectory.dat") + " --design " +
            quoted(kTetra / "designed_pairs.txt") + " --frame " + std::to_string(frame) + " --level " +
            std::to_string(level) + " --size 320x180 --camera fixed -o " + quoted(png),
        tmp.path());
    INFO(rr.err);
    REQUIRE(rr.status == 0);
    return read_png(png);
  };
  const renderer::Image f0 = render(0, 6.0), f5 = render(5, 6.0), f3 = render(3, 6.0), s2 = render(2, 3.0);
  const std::pair<const renderer::Image*, const renderer::Image*> pairs[] = {
      {&v.frames[0], &f0}, {&v.frames[5], &f5}, {&v.frames[3], &f3}, {&v.frames[6], &s2}};
  for (const auto& [video_frame, rendered] : pairs) {
    INFO("RGB PSNR " << psnr(*video_frame, *rendered) << " dB");
    CHECK(psnr_luma(*video_frame, *rendered) >= 30.0);
  }
  CHECK(psnr_luma(v.frames[0], f5) < psnr_luma(v.frames[0], f0));
}

TEST_CASE("synopset video refuses a bad tour or a tour beyond the trajectory or a wrong extension clearly",
          "[app][video]") {
  TempDir tmp;
  const auto run = [&](const std::string& json, const std::string& out_name) {
    const fs::path tour = write_tour(tmp.path(), json);
    return run_synopset(
        "video " + quoted(kTetra) + " --tour " + quoted(tour) + " -o " + quoted(tmp.path() / out_name),
        tmp.path());
  };
  auto r = run(R"({"segments": [{"from": 0, "to": 4, "speed": 0, "level": 1}]})", "a.mp4");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("tour.json: segments[0].speed: must be > 0"));
  r = run(R"({"width": 3840, "height": 2160, "segments": [{"from": 0, "duration_s": 1, "level": 1}]})",
          "a.mp4");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("width: must be >= 16 and <= 1920"));
  r = run(R"({"segments": [{"from": 0, "to": 9, "speed": 1, "level": 1}]})", "a.mp4");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("segments[0].to: 9 is beyond the trajectory's 8 frames"));
  r = run(R"({"segments": [{"from": 0, "duration_s": 1, "level": 1}]})", "a.avi");
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("must end in .mp4 (H.264) or .webm (VP9)"));
  CHECK_FALSE(fs::exists(tmp.path() / "a.mp4"));  // nothing half-written is left
  // A refused tour leaves a file already at the output path alone.
  std::ofstream(tmp.path() / "keep.mp4") << "old";
  r = run(R"({"segments": [{"from": 0, "to": 9, "speed": 1, "level": 1}]})", "keep.mp4");
  CHECK(r.status == 1);
  std::ifstream kept(tmp.path() / "keep.mp4");
  std::string text;
  kept >> text;
  CHECK(text == "old");
}
