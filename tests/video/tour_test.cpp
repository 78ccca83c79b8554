// The tour JSON (issue 23): what it means, its defaults, and clear errors naming the JSON path.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "synopset/protocol/limits.hpp"
#include "synopset/video/tour.hpp"

using namespace synopset::video;

namespace {

/// A tour of one played segment with `extra` JSON members in the segment.
std::string one_segment(const std::string& extra) {
  return R"({"segments": [{"from": 0, "to": 10, "speed": 5, "level": 2)" + extra + "}]}";
}

std::string error_of(const std::string& json) {
  try {
    parse_tour(json);
  } catch (const TourError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a tour's values are read as written and the rest are the defaults", "[video]") {
  const Tour t = parse_tour(R"({"width": 320, "height": 180, "fps": 25, "quality": 30, "segments": [
      {"from": 2, "to": 12, "speed": 4, "level": 3, "to_level": 5.5, "caption": "melting",
       "camera": [{"t": 0, "yaw": 10}, {"t": 2, "pitch": -20, "zoom": 2}]},
      {"from": 12, "duration_s": 1.5, "level": 6}]})");
  CHECK(t.width == 320);
  CHECK(t.height == 180);
  CHECK(t.fps == 25.0);
  CHECK(t.quality == 30);
  REQUIRE(t.segments.size() == 2);
  const Segment& a = t.segments[0];
  CHECK(a.from == 2);
  CHECK(a.to == 12);
  CHECK(a.speed == 4.0);
  CHECK(a.level == 3.0);
  CHECK(a.to_level == 5.5);
  CHECK(a.caption == "melting");
  CHECK(a.seconds() == 2.5);
  REQUIRE(a.camera.size() == 2);
  CHECK(a.camera[0] == CameraKey{0.0, 10.0, 0.0, 1.0});
  CHECK(a.camera[1] == CameraKey{2.0, 0.0, -20.0, 2.0});
  const Segment& b = t.segments[1];
  CHECK(b.to == 12);  // `to` defaults to `from`: a held frame
  CHECK(b.duration_s == 1.5);
  CHECK(b.seconds() == 1.5);
  CHECK(b.to_level == 6.0);  // `to_level` defaults to `level`
  CHECK(b.camera.empty());   // the automatic camera
  CHECK(b.caption.empty());
  const Tour d = parse_tour(R"({"segments": [{"from": 0, "duration_s": 1, "level": 1}]})");
  CHECK(d.width == 1280);
  CHECK(d.height == 720);
  CHECK(d.fps == 30.0);
  CHECK(d.quality == 23);
  CHECK(d.auto_camera);
  CHECK_FALSE(parse_tour(R"({"auto_camera": false, "segments": [{"from": 0, "duration_s": 1, "level": 1}]})")
                  .auto_camera);
}

TEST_CASE("to_json gives a tour that parses back to the same tour", "[video]") {
  const Tour t = parse_tour(R"({"width": 640, "height": 360, "fps": 24, "auto_camera": false, "segments": [
      {"from": 0, "to": 9, "speed": 3, "level": 1, "to_level": 4, "caption": "é ü ✓",
       "camera": [{"t": 0.5, "yaw": -30, "pitch": 10, "zoom": 0.5}]},
      {"from": 9, "duration_s": 2, "level": 4, "speed": 7}]})");
  CHECK(t.segments[1].speed == 0.0);  // unused by a held frame
  CHECK(parse_tour(to_json(t)) == t);
}

TEST_CASE("a bad tour names the JSON path of what is wrong", "[video]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[1, 2]", "tour: must be an object"},
      {"{\"segments\": [", "tour: not JSON: "},
      {"{}", "segments: missing"},
      {R"({"segments": []})", "segments: must be a non-empty array"},
      {R"({"width": 1922, "segments": []})", "width: must be >= 16 and <= 1920, got 1922"},
      {R"({"height": 1200, "segments": []})", "height: must be >= 16 and <= 1080"},
      {R"({"width": 321, "segments": []})", "width: must be even"},
      {R"({"width": "wide", "segments": []})", "width: must be a whole number"},
      {R"({"fps": 0, "segments": []})", "fps: must be > 0"},
      {R"({"quality": 52, "segments": []})", "quality: must be >= 0 and <= 51"},
      {R"({"colour": 1, "segments": []})", "colour: unknown key"},
      {R"({"auto_camera": 1, "segments": []})", "auto_camera: must be true or false"},
      {one_segment(R"(, "spead": 3)"), "segments[0].spead: unknown key"},
      {R"({"segments": [{"to": 3, "speed": 1, "level": 1}]})", "segments[0].from: missing"},
      {R"({"segments": [{"from": 3, "to": 1, "speed": 1, "level": 1}]})",
       "segments[0].to: must be >= from (3)"},
      {R"({"segments": [{"from": -1, "to": 1, "speed": 1, "level": 1}]})", "segments[0].from: must be >= 0"},
      {R"({"segments": [{"from": 1.5, "to": 3, "speed": 1, "level": 1}]})",
       "segments[0].from: must be a whole number"},
      {R"({"segments": [{"from": 0, "to": 4, "level": 1}]})", "segments[0].speed: missing"},
      {R"({"segments": [{"from": 0, "duration_s": 1, "level": 1}, {"from": 0, "to": 4, "speed": 0, "level": 1}]})",
       "segments[1].speed: must be > 0"},
      {R"({"segments": [{"from": 0, "to": 4, "speed": 1, "duration_s": 2, "level": 1}]})",
       "segments[0].duration_s: only for a held frame"},
      {R"({"segments": [{"from": 4, "level": 1}]})", "segments[0].duration_s: missing"},
      {R"({"segments": [{"from": 4, "duration_s": 0, "level": 1}]})", "segments[0].duration_s: must be > 0"},
      {R"({"segments": [{"from": 0, "to": 4, "speed": 1}]})", "segments[0].level: missing"},
      {one_segment(R"(, "to_level": 8)"), "segments[0].to_level: must be >= 1 and <= 7"},
      {one_segment(R"(, "caption": 5)"), "segments[0].caption: must be a string"},
      {one_segment(R"(, "camera": {"t": 0})"), "segments[0].camera: must be an array"},
      {one_segment(R"(, "camera": [{"yaw": 3}])"), "segments[0].camera[0].t: missing"},
      {one_segment(R"(, "camera": [{"t": 0, "pitch": 90}])"), "segments[0].camera[0].pitch: must be >= -89"},
      {one_segment(R"(, "camera": [{"t": 0, "zoom": 0}])"), "segments[0].camera[0].zoom: must be >= 0.01"},
      {one_segment(R"(, "camera": [{"t": 1}, {"t": 1}])"), "segments[0].camera[1].t: must be greater than"},
      {one_segment(R"(, "camera": [{"t": 0, "roll": 1}])"), "segments[0].camera[0].roll: unknown key"},
  };
  for (const auto& [json, expected] : cases) {
    INFO(json);
    CHECK_THAT(error_of(json), Catch::StartsWith(expected));
  }
}

TEST_CASE("a tour longer than 10 minutes of video is refused at the segment that passes it", "[video]") {
  namespace l = synopset::protocol::limits;
  CHECK(l::kMaxVideoDurationS == 600.0);
  // 400 s + 200 s is the limit exactly; one more held second is over it.
  CHECK_NOTHROW(parse_tour(R"({"segments": [{"from": 0, "to": 400, "speed": 1, "level": 1},
                                            {"from": 0, "duration_s": 200, "level": 1}]})"));
  CHECK_THAT(error_of(R"({"segments": [{"from": 0, "to": 400, "speed": 1, "level": 1},
                                       {"from": 0, "duration_s": 200, "level": 1},
                                       {"from": 0, "duration_s": 1, "level": 1}]})"),
             Catch::StartsWith("segments[2]: the video would last more than 600 s"));
  CHECK_THAT(error_of(R"({"segments": [{"from": 0, "to": 1000000, "speed": 1e-9, "level": 1}]})"),
             Catch::StartsWith("segments[0]: the video would last more than 600 s"));
}

TEST_CASE("a tour over a video limit says which limit, other errors say none", "[video]") {
  const auto limit_of = [](const std::string& json) {
    try {
      parse_tour(json);
    } catch (const TourError& e) {
      return e.limit();
    }
    FAIL("no error for " << json);
    return TourLimit::none;
  };
  CHECK(limit_of(R"({"width": 1922, "segments": []})") == TourLimit::frame_size);
  CHECK(limit_of(R"({"height": 1082, "segments": []})") == TourLimit::frame_size);
  CHECK(limit_of(R"({"width": 8, "segments": []})") == TourLimit::none);
  CHECK(limit_of(R"({"width": 321, "segments": []})") == TourLimit::none);
  CHECK(limit_of(R"({"segments": [{"from": 0, "to": 400, "speed": 1, "level": 1},
                                  {"from": 0, "duration_s": 300, "level": 1}]})") == TourLimit::duration);
  CHECK(limit_of(one_segment(R"(, "speed": -1)")) == TourLimit::none);
}

TEST_CASE("read_tour names the file before the JSON path and the example tour parses", "[video]") {
  const auto dir = std::filesystem::temp_directory_path() / "synopset_tour_test";
  std::filesystem::create_directories(dir);
  const auto bad = dir / "bad.json";
  std::ofstream(bad) << one_segment(R"(, "speed": -1)");
  try {
    read_tour(bad);
    FAIL("no error");
  } catch (const TourError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith(bad.string() + ": "));
    CHECK_THAT(e.what(), Catch::Contains("segments[0]"));
  }
  CHECK_THROWS_WITH(read_tour(dir / "absent.json"), Catch::Contains("cannot read the tour file"));
  std::filesystem::remove_all(dir);
  const Tour example = read_tour(std::filesystem::path(SYNOPSET_SOURCE_DIR) / "examples" / "tour.json");
  CHECK(example.width == 1280);
  CHECK(example.segments.size() == 4);
}
