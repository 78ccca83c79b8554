// The FFmpeg encoder (issue 23): a file that decodes back with the codec, size, frame count, duration
// and pixels it was given. No GL: the frames are made here.
#include <catch2/catch.hpp>

#include <filesystem>

#include "video_decode.hpp"
#include "video_encoder.hpp"

using namespace synopset;
using namespace synopset::video;
namespace fs = std::filesystem;

namespace {

/// A smooth picture that moves with `k` (bottom-up RGBA), easy to tell frames apart.
renderer::Image picture(int w, int h, int k) {
  renderer::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(std::size_t(4) * w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.rgba.data() + 4 * (std::size_t(y) * w + x);
      p[0] = static_cast<std::uint8_t>(40 + 3 * ((x + 2 * k) % 60));
      p[1] = static_cast<std::uint8_t>(40 + 3 * (y % 60));
      p[2] = static_cast<std::uint8_t>(y < h / 2 ? 200 : 60);  // bottom-up: the lower half is bright
      p[3] = 255;
    }
  return img;
}

fs::path temp_file(const std::string& name) {
  const auto dir = fs::temp_directory_path() / "synopset_encoder_test";
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("the output's extension picks H.264 in MP4 or VP9 in WebM", "[video]") {
  CHECK(codec_for_path("a/b.mp4") == Codec::h264);
  CHECK(codec_for_path("B.MP4") == Codec::h264);
  CHECK(codec_for_path("c.webm") == Codec::vp9);
  CHECK_THROWS_WITH(codec_for_path("d.avi"), Catch::Contains("must end in .mp4 (H.264) or .webm (VP9)"));
}

TEST_CASE("an encoded video decodes back with its codec and size and frame count and duration and pixels",
          "[video]") {
  constexpr int kW = 96, kH = 64, kFrames = 24;
  constexpr double kFps = 12.0;
  for (const auto& [name, codec] : {std::pair{"clip.mp4", "h264"}, std::pair{"clip.webm", "vp9"}}) {
    INFO(name);
    const fs::path file = temp_file(name);
    {
      VideoEncoder enc(file, kW, kH, kFps, 18);
      for (int k = 0; k < kFrames; ++k) enc.write(picture(kW, kH, k));
      CHECK(enc.frames() == kFrames);
      enc.finish();
    }
    const auto v = testing::decode_video(file);
    CHECK(v.codec == codec);
    CHECK(v.width == kW);
    CHECK(v.height == kH);
    CHECK(v.fps == Approx(kFps));
    CHECK(v.duration_s == Approx(kFrames / kFps).margin(1.0 / kFps));
    REQUIRE(v.frames.size() == kFrames);
    for (int k = 0; k < kFrames; ++k) {
      INFO("frame " << k);
      CHECK(testing::psnr(v.frames[k], picture(kW, kH, k)) >= 30.0);  // also: right order, not flipped
    }
    CHECK(testing::psnr(v.frames[0], picture(kW, kH, 7)) < testing::psnr(v.frames[0], picture(kW, kH, 0)));
    fs::remove(file);
  }
}

TEST_CASE("a frame of the wrong size and an unwritable file are refused with the file's name", "[video]") {
  const fs::path file = temp_file("size.mp4");
  VideoEncoder enc(file, 64, 48, 10.0, 23);
  CHECK_THROWS_WITH(enc.write(picture(32, 48, 0)), Catch::Contains("a 32x48 image for a 64x48 video"));
  CHECK_THROWS_WITH(VideoEncoder("/nonexistent-dir/x.mp4", 64, 48, 10.0, 23),
                    Catch::StartsWith("/nonexistent-dir/x.mp4: cannot open for writing"));
}
