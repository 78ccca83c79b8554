// Client -> server messages: JSON parsing with validation, and serialisation.
#include <algorithm>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

#include "field_reader.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::protocol {
namespace {

using nlohmann::json;

constexpr int kMaxPixels = kMaxImageSide;
constexpr std::size_t kMaxStrands = 1 << 20;

/// Throws ImageTooLarge for an area over kMaxImagePixels (each side is range-checked by the reader).
void check_area(int width, int height) {
  if (std::int64_t{width} * height > kMaxImagePixels)
    throw ImageTooLarge(std::to_string(width) + "x" + std::to_string(height) + " is over " +
                        std::to_string(kMaxImagePixels) + " pixels");
}

/// A comparison name or dataset id: 1..max characters of [A-Za-z0-9._-] (never a path).
std::string read_name(const std::string& what, const nlohmann::json& v, std::size_t max_length) {
  if (!v.is_string()) throw FieldError(what + ": expected a string");
  const auto s = v.get<std::string>();
  if (s.empty() || s.size() > max_length)
    throw FieldError(what + ": must be 1 to " + std::to_string(max_length) + " characters");
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
      throw FieldError(what + ": only [A-Za-z0-9._-] are allowed");
  return s;
}

/// `hello.compare` {name, datasets, index, clock?}: bounds in limits.json `compare`.
CompareJoin read_compare(const json& object) {
  if (!object.is_object()) throw FieldError("compare: expected an object {name, datasets, index}");
  const FieldReader r(object);
  CompareJoin c;
  const auto* name = r.find("name");
  if (!name) throw FieldError("compare.name: missing");
  c.name = read_name("compare.name", *name, limits::kMaxCompareNameLength);
  const json& ids = r.array("datasets", limits::kMaxCompareDatasets);
  if (ids.size() < limits::kMinCompareDatasets)
    throw FieldError("compare.datasets: name " + std::to_string(limits::kMinCompareDatasets) + " to " +
                     std::to_string(limits::kMaxCompareDatasets) + " datasets");
  for (const auto& id : ids) {
    c.datasets.push_back(read_name("compare.datasets", id, 256));
    if (std::count(c.datasets.begin(), c.datasets.end(), c.datasets.back()) > 1)
      throw FieldError("compare.datasets: '" + c.datasets.back() + "' is named twice");
  }
  c.index = r.integer("index", 0, static_cast<int>(c.datasets.size()) - 1);
  if (r.find("clock"))
    c.clock = r.choice("clock", {"step", "fraction"}) == "step" ? CompareClock::step : CompareClock::fraction;
  return c;
}

ClientMessage read_hello(FieldReader& r) {
  Hello m;
  m.width = r.integer("width", 1, kMaxPixels, m.width);
  m.height = r.integer("height", 1, kMaxPixels, m.height);
  m.quality = r.integer("quality", 1, 100, m.quality);
  if (r.find("palette"))
    m.palette =
        r.choice("palette", {"default", "cvd"}) == "cvd" ? ColourPalette::cvd : ColourPalette::standard;
  if (const auto* compare = r.find("compare")) m.compare = read_compare(*compare);
  check_area(m.width, m.height);
  return m;
}

ClientMessage read_level(FieldReader& r) {
  Level m;
  m.target = r.number("target", 1.0, 7.0);
  m.duration_ms = r.number("duration_ms", 0.0, 600000.0, 0.0);
  const std::string e = r.choice("easing", {"linear", "smooth"}, "smooth");
  m.easing = e == "linear" ? Easing::linear : Easing::smooth;
  return m;
}

ClientMessage read_camera(FieldReader& r) {
  Camera m;
  const std::string op = r.choice("op", {"orbit", "zoom", "pan", "reset"});
  m.op = op == "orbit"  ? CameraOp::orbit
         : op == "zoom" ? CameraOp::zoom
         : op == "pan"  ? CameraOp::pan
                        : CameraOp::reset;
  m.dx = r.number("dx", -1e6, 1e6, 0.0);
  m.dy = r.number("dy", -1e6, 1e6, 0.0);
  m.factor = r.number("factor", 1e-3, 1e3, 1.0);
  return m;
}

ClientMessage read_strand_order(FieldReader& r) {
  StrandOrder m;
  const json& order = r.array("order", kMaxStrands);
  for (const auto& v : order) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 1 || v.get<std::int64_t>() > 1 << 30)
      throw FieldError("order: strand ids must be integers >= 1");
    m.order.push_back(v.get<int>());
  }
  return m;
}

ClientMessage read_screenshot(FieldReader& r) {
  Screenshot m;
  m.format = r.choice("format", {"png", "jpeg"}, "png") == "png" ? ImageFormat::png : ImageFormat::jpeg;
  m.width = r.integer("width", 0, kMaxPixels, 0);
  m.height = r.integer("height", 0, kMaxPixels, 0);
  check_area(m.width, m.height);
  return m;
}

ClientMessage read_pick(FieldReader& r) {
  Pick m;
  m.x = r.number("x", 0.0, kMaxPixels);
  m.y = r.number("y", 0.0, kMaxPixels);
  if (r.find("seq"))
    m.seq = static_cast<std::uint32_t>(r.integer64("seq", 0, std::numeric_limits<std::uint32_t>::max()));
  return m;
}

/// The integers of an optional array field `key`, each in [lo, hi].
std::vector<std::int64_t> integers(FieldReader& r, const char* key, std::int64_t lo, std::int64_t hi) {
  std::vector<std::int64_t> out;
  if (!r.find(key)) return out;
  const json& list = r.array(key, limits::kMaxSelectItems);
  out.reserve(list.size());
  for (const auto& v : list) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi ||
        (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)))
      throw FieldError(std::string(key) + ": expected integers in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    out.push_back(v.get<std::int64_t>());
  }
  return out;
}

ClientMessage read_select(FieldReader& r) {
  Select m;
  const std::string mode = r.choice("mode", {"set", "add", "remove"}, "set");
  m.mode = mode == "add" ? SelectMode::add : mode == "remove" ? SelectMode::remove : SelectMode::set;
  for (const auto id : integers(r, "strands", 1, std::int64_t{1} << 30))
    m.strands.push_back(static_cast<int>(id));
  m.nucleotides = integers(r, "nucleotides", 0, std::numeric_limits<std::int32_t>::max());
  if (m.strands.size() + m.nucleotides.size() > limits::kMaxSelectItems)
    throw FieldError("more than " + std::to_string(limits::kMaxSelectItems) +
                     " strands and nucleotides in one select");
  return m;
}

ClientMessage read_filter(FieldReader& r) {
  return Filter{read_status_names(r.array("statuses", 16), "statuses", 16)};
}

const char* select_mode_name(SelectMode mode) {
  return mode == SelectMode::add ? "add" : mode == SelectMode::remove ? "remove" : "set";
}

ClientMessage read_by_type(const std::string& type, FieldReader& r) {
  if (type == "hello") return read_hello(r);
  if (type == "play") return Play{r.boolean("between_events", false)};
  if (type == "pause") return Pause{};
  if (type == "seek") return Seek{r.integer64("frame", 0, std::int64_t{1} << 40)};
  if (type == "step") return Step{r.integer64("delta", -(std::int64_t{1} << 40), std::int64_t{1} << 40, 1)};
  if (type == "speed") return Speed{r.number("frames_per_second", 0.1, 1e9)};
  if (type == "level") return read_level(r);
  if (type == "camera") return read_camera(r);
  if (type == "auto_camera") return AutoCamera{r.boolean("enabled")};
  if (type == "auto_level") return AutoLevel{r.boolean("enabled")};
  if (type == "follow") return Follow{r.boolean("enabled")};
  if (type == "resize") {
    const Resize m{r.integer("width", 1, kMaxPixels), r.integer("height", 1, kMaxPixels)};
    check_area(m.width, m.height);
    return m;
  }
  if (type == "quality") return Quality{r.integer("jpeg", 1, 100)};
  if (type == "strand_order") return read_strand_order(r);
  if (type == "screenshot") return read_screenshot(r);
  if (type == "take_control") return TakeControl{};
  if (type == "give_control") return GiveControl{r.string("to", 256)};
  if (type == "ack")
    return Ack{static_cast<std::uint32_t>(r.integer64("seq", 0, std::numeric_limits<std::uint32_t>::max()))};
  if (type == "pick") return read_pick(r);
  if (type == "select") return read_select(r);
  if (type == "filter") return read_filter(r);
  throw UnknownType("unknown message type '" + type.substr(0, 64) + "'");
}

const char* easing_name(Easing e) {
  return e == Easing::linear ? "linear" : "smooth";
}
const char* op_name(CameraOp op) {
  switch (op) {
    case CameraOp::orbit:
      return "orbit";
    case CameraOp::zoom:
      return "zoom";
    case CameraOp::pan:
      return "pan";
    case CameraOp::reset:
      return "reset";
  }
  return "orbit";
}

struct ClientJson {
  json operator()(const Hello& m) const {
    json j = {{"width", m.width}, {"height", m.height}, {"quality", m.quality}};
    if (m.palette) j["palette"] = palette_name(*m.palette);
    if (m.compare) {
      j["compare"] = {
          {"name", m.compare->name}, {"datasets", m.compare->datasets}, {"index", m.compare->index}};
      if (m.compare->clock) j["compare"]["clock"] = compare_clock_name(*m.compare->clock);
    }
    return j;
  }
  json operator()(const Play& m) const {
    return m.between_events ? json{{"between_events", true}} : json::object();
  }
  json operator()(const Pause&) const { return json::object(); }
  json operator()(const Seek& m) const { return {{"frame", m.frame}}; }
  json operator()(const Step& m) const { return {{"delta", m.delta}}; }
  json operator()(const Speed& m) const { return {{"frames_per_second", m.frames_per_second}}; }
  json operator()(const Level& m) const {
    return {{"target", m.target}, {"duration_ms", m.duration_ms}, {"easing", easing_name(m.easing)}};
  }
  json operator()(const Camera& m) const {
    return {{"op", op_name(m.op)}, {"dx", m.dx}, {"dy", m.dy}, {"factor", m.factor}};
  }
  json operator()(const AutoCamera& m) const { return {{"enabled", m.enabled}}; }
  json operator()(const AutoLevel& m) const { return {{"enabled", m.enabled}}; }
  json operator()(const Follow& m) const { return {{"enabled", m.enabled}}; }
  json operator()(const Resize& m) const { return {{"width", m.width}, {"height", m.height}}; }
  json operator()(const Quality& m) const { return {{"jpeg", m.jpeg}}; }
  json operator()(const StrandOrder& m) const { return {{"order", m.order}}; }
  json operator()(const Screenshot& m) const {
    return {
        {"format", m.format == ImageFormat::png ? "png" : "jpeg"}, {"width", m.width}, {"height", m.height}};
  }
  json operator()(const TakeControl&) const { return json::object(); }
  json operator()(const GiveControl& m) const { return {{"to", m.to}}; }
  json operator()(const Ack& m) const { return {{"seq", m.seq}}; }
  json operator()(const Pick& m) const {
    json j = {{"x", m.x}, {"y", m.y}};
    if (m.seq) j["seq"] = *m.seq;
    return j;
  }
  json operator()(const Select& m) const {
    return {{"strands", m.strands}, {"nucleotides", m.nucleotides}, {"mode", select_mode_name(m.mode)}};
  }
  json operator()(const Filter& m) const { return {{"statuses", m.statuses}}; }
};

constexpr const char* kClientTypes[] = {
    "hello",      "play",         "pause",        "seek",   "step",   "speed",   "level",
    "camera",     "auto_camera",  "auto_level",   "follow", "resize", "quality", "strand_order",
    "screenshot", "take_control", "give_control", "ack",    "pick",   "select",  "filter"};
static_assert(std::size(kClientTypes) == std::variant_size_v<ClientMessage>);

}  // namespace

const char* palette_name(ColourPalette palette) {
  return palette == ColourPalette::cvd ? "cvd" : "default";
}

const char* compare_clock_name(CompareClock clock) {
  return clock == CompareClock::fraction ? "fraction" : "step";
}

ParseResult<ClientMessage> parse_client_message(std::string_view text) {
  return parse_with<ClientMessage>(text, read_by_type);
}

const char* type_name(const ClientMessage& message) {
  return kClientTypes[message.index()];
}

std::string to_json(const ClientMessage& message) {
  json j = std::visit(ClientJson{}, message);
  j["type"] = type_name(message);
  return j.dump();
}

}  // namespace synopset::protocol
