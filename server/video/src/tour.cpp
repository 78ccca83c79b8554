#include "synopset/video/tour.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "synopset/protocol/limits.hpp"

namespace synopset::video {
namespace {

using nlohmann::json;
namespace l = protocol::limits;

constexpr double kMaxFps = 120.0;
constexpr int kMaxCrf = 51;
constexpr std::size_t kMaxCaptionBytes = 500;
constexpr std::size_t kMaxSegments = 10000;
constexpr std::size_t kMaxCameraKeys = 10000;

[[noreturn]] void fail(const std::string& path, const std::string& message,
                       TourLimit limit = TourLimit::none) {
  throw TourError(path + ": " + message, limit);
}

/// The keys of `object` at `path` must be among `allowed`.
void check_keys(const json& object, const std::string& path, std::initializer_list<const char*> allowed) {
  if (!object.is_object()) fail(path.empty() ? "tour" : path, "must be an object");
  for (const auto& item : object.items()) {
    bool known = false;
    for (const char* k : allowed) known = known || item.key() == k;
    if (!known) fail((path.empty() ? "" : path + ".") + item.key(), "unknown key");
  }
}

std::string child(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

/// A number in [lo, hi] (or (lo, hi] when `open_lo`), or `fallback` when absent.
double number(const json& object, const std::string& path, const char* key, double fallback, double lo,
              double hi, bool open_lo = false) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string p = child(path, key);
  if (!it->is_number()) fail(p, "must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || (open_lo ? v <= lo : v < lo) || v > hi) {
    std::ostringstream range;
    range << "must be " << (open_lo ? "> " : ">= ") << lo << " and <= " << hi << ", got " << it->dump();
    fail(p, range.str());
  }
  return v;
}

/// A whole number in [lo, hi], or `fallback` when absent.
std::int64_t integer(const json& object, const std::string& path, const char* key, std::int64_t fallback,
                     std::int64_t lo, std::int64_t hi) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string p = child(path, key);
  if (!it->is_number_integer() &&
      !(it->is_number_float() && std::trunc(it->get<double>()) == it->get<double>()))
    fail(p, "must be a whole number, got " + it->dump());
  const double v = it->get<double>();
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
    fail(p, "must be >= " + std::to_string(lo) + " and <= " + std::to_string(hi) + ", got " + it->dump());
  return static_cast<std::int64_t>(v);
}

void require(const json& object, const std::string& path, const char* key) {
  if (!object.contains(key)) fail(child(path, key), "missing");
}

std::vector<CameraKey> parse_camera(const json& array, const std::string& path) {
  if (!array.is_array()) fail(path, "must be an array of keyframes {\"t\", \"yaw\", \"pitch\", \"zoom\"}");
  if (array.size() > kMaxCameraKeys) fail(path, "more than " + std::to_string(kMaxCameraKeys) + " keyframes");
  std::vector<CameraKey> keys;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    check_keys(array[i], p, {"t", "yaw", "pitch", "zoom"});
    require(array[i], p, "t");
    CameraKey k;
    k.t_s = number(array[i], p, "t", 0.0, 0.0, l::kMaxVideoDurationS);
    k.yaw_deg = number(array[i], p, "yaw", 0.0, -36000.0, 36000.0);
    k.pitch_deg = number(array[i], p, "pitch", 0.0, -89.0, 89.0);
    k.zoom = number(array[i], p, "zoom", 1.0, 0.01, 100.0);
    if (!keys.empty() && k.t_s <= keys.back().t_s)
      fail(p + ".t", "must be greater than the previous keyframe's");
    keys.push_back(k);
  }
  return keys;
}

/// from, to and how long: speed for a played range, duration_s for a held frame.
void parse_timing(const json& s, const std::string& path, Segment& seg) {
  constexpr std::int64_t kMaxFrame = std::int64_t{1} << 52;
  require(s, path, "from");
  seg.from = integer(s, path, "from", 0, 0, kMaxFrame);
  seg.to = integer(s, path, "to", seg.from, 0, kMaxFrame);
  if (seg.to < seg.from) fail(path + ".to", "must be >= from (" + std::to_string(seg.from) + ")");
  seg.speed = number(s, path, "speed", 0.0, 0.0, 1e9, true);
  seg.duration_s = number(s, path, "duration_s", 0.0, 0.0, l::kMaxVideoDurationS, true);
  if (seg.from != seg.to) {
    if (!s.contains("speed"))
      fail(path + ".speed", "missing (frames from..to play at speed frames per second)");
    if (s.contains("duration_s"))
      fail(path + ".duration_s",
           "only for a held frame (from == to); a played range lasts (to - from) / speed");
  } else if (!s.contains("duration_s")) {
    fail(path + ".duration_s", "missing (from == to holds one frame for duration_s seconds)");
  } else {
    seg.speed = 0.0;  // a held frame has no speed: any given is unused
  }
}

Segment parse_segment(const json& s, const std::string& path) {
  check_keys(s, path, {"from", "to", "speed", "duration_s", "level", "to_level", "camera", "caption"});
  Segment seg;
  parse_timing(s, path, seg);
  require(s, path, "level");
  seg.level = number(s, path, "level", 1.0, 1.0, 7.0);
  seg.to_level = number(s, path, "to_level", seg.level, 1.0, 7.0);
  if (const auto it = s.find("camera"); it != s.end()) seg.camera = parse_camera(*it, path + ".camera");
  if (const auto it = s.find("caption"); it != s.end()) {
    if (!it->is_string()) fail(path + ".caption", "must be a string");
    seg.caption = it->get<std::string>();
    if (seg.caption.size() > kMaxCaptionBytes)
      fail(path + ".caption", "longer than " + std::to_string(kMaxCaptionBytes) + " bytes");
  }
  return seg;
}

/// A frame side in [16, max]; a number above max is a TourLimit::frame_size error.
int frame_side(const json& j, const char* key, int fallback, int max) {
  try {
    return static_cast<int>(integer(j, "", key, fallback, 16, max));
  } catch (const TourError& e) {
    const auto& v = j.at(key);
    const bool over = v.is_number() && v.get<double>() > max;
    throw TourError(e.what(), over ? TourLimit::frame_size : TourLimit::none);
  }
}

void parse_frame_format(const json& j, Tour& tour) {
  tour.width = frame_side(j, "width", tour.width, l::kMaxVideoWidth);
  tour.height = frame_side(j, "height", tour.height, l::kMaxVideoHeight);
  if (tour.width % 2 != 0) fail("width", "must be even (4:2:0 video), got " + std::to_string(tour.width));
  if (tour.height % 2 != 0) fail("height", "must be even (4:2:0 video), got " + std::to_string(tour.height));
  tour.fps = number(j, "", "fps", tour.fps, 0.0, kMaxFps, true);
  tour.quality = static_cast<int>(integer(j, "", "quality", tour.quality, 0, kMaxCrf));
  if (const auto it = j.find("auto_camera"); it != j.end()) {
    if (!it->is_boolean()) fail("auto_camera", "must be true or false");
    tour.auto_camera = it->get<bool>();
  }
}

}  // namespace

double Segment::seconds() const {
  return from == to ? duration_s : static_cast<double>(to - from) / speed;
}

Tour parse_tour(std::string_view json_text) {
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& e) {
    const std::string what = e.what();
    const auto colon = what.find("] ");  // drop nlohmann's "[json.exception.parse_error.101] "
    throw TourError("tour: not JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
  }
  check_keys(j, "", {"width", "height", "fps", "quality", "auto_camera", "segments"});
  Tour tour;
  parse_frame_format(j, tour);
  require(j, "", "segments");
  const json& segments = j.at("segments");
  if (!segments.is_array() || segments.empty()) fail("segments", "must be a non-empty array");
  if (segments.size() > kMaxSegments) fail("segments", "more than " + std::to_string(kMaxSegments));
  double total_s = 0.0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    tour.segments.push_back(parse_segment(segments[i], "segments[" + std::to_string(i) + "]"));
    total_s += tour.segments.back().seconds();
    if (total_s > l::kMaxVideoDurationS)
      fail("segments[" + std::to_string(i) + "]",
           "the video would last more than " + std::to_string(int(l::kMaxVideoDurationS)) + " s",
           TourLimit::duration);
  }
  return tour;
}

Tour read_tour(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw TourError(file.string() + ": cannot read the tour file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parse_tour(text.str());
  } catch (const TourError& e) {
    throw TourError(file.string() + ": " + e.what(), e.limit());
  }
}

std::string to_json(const Tour& tour) {
  json segments = json::array();
  for (const Segment& s : tour.segments) {
    json seg = {{"from", s.from}, {"to", s.to}, {"level", s.level}, {"to_level", s.to_level}};
    if (s.from != s.to)
      seg["speed"] = s.speed;
    else
      seg["duration_s"] = s.duration_s;
    if (!s.camera.empty()) {
      json keys = json::array();
      for (const CameraKey& k : s.camera)
        keys.push_back({{"t", k.t_s}, {"yaw", k.yaw_deg}, {"pitch", k.pitch_deg}, {"zoom", k.zoom}});
      seg["camera"] = keys;
    }
    if (!s.caption.empty()) seg["caption"] = s.caption;
    segments.push_back(seg);
  }
  const json j = {{"width", tour.width},     {"height", tour.height},           {"fps", tour.fps},
                  {"quality", tour.quality}, {"auto_camera", tour.auto_camera}, {"segments", segments}};
  return j.dump(2);
}

}  // namespace synopset::video
