// Server -> client JSON messages: serialisation, and parsing for clients, tests and benchmarks.
#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "field_reader.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::protocol {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxFrame = std::int64_t{1} << 50;
constexpr std::size_t kMaxItems = 1 << 24;

constexpr const char* kStages[] = {"index", "bonds", "video"};
constexpr std::initializer_list<const char*> kVideoStates = {"queued", "rendering", "done", "failed",
                                                             "cancelled"};

json selection_json(const SelectionState& s) {
  json runs = json::array();
  for (const auto& r : s.nucleotides) runs.push_back({r.from, r.to});
  return {{"count", s.count}, {"strands", s.strands}, {"nucleotides", runs}};
}

struct ServerJson {
  json operator()(const State& m) const {
    json j = {{"playing", m.playing},
              {"frame", m.frame},
              {"step", m.step},
              {"frames", m.frames},
              {"frames_estimated", m.frames_estimated},
              {"indexing", m.indexing},
              {"pending_seek", m.pending_seek ? json(*m.pending_seek) : json(nullptr)},
              {"speed", m.speed},
              {"level", m.level},
              {"auto_camera", m.auto_camera},
              {"camera", {{"yaw", m.camera.yaw}, {"pitch", m.camera.pitch}, {"zoom", m.camera.zoom}}},
              {"auto_level", m.auto_level},
              {"follow", m.follow},
              {"between_events", m.between_events},
              {"selection", selection_json(m.selection)},
              {"filter", m.filter},
              {"role", m.role == Role::control ? "control" : "watch"},
              {"session", m.session},
              {"controller", m.controller},
              {"client", m.client},
              {"dataset", m.dataset}};
    if (m.compare) j["compare"] = compare_json(*m.compare);  // only in a comparison
    return j;
  }
  static json compare_json(const CompareState& c) {
    return {{"name", c.name},
            {"index", c.index},
            {"datasets", c.datasets},
            {"clock", compare_clock_name(c.clock)},
            {"master_frame", c.master_frame},
            {"master_step", c.master_step}};
  }
  json operator()(const SynopBond& m) const {
    json ranges = json::array();
    for (const auto& [from, to] : m.frame_ranges) ranges.push_back({from, to});
    return {{"frames_total", m.frames_total},
            {"columns", m.columns},
            {"col_from", m.col_from},
            {"col_to", m.col_to},
            {"frame_ranges", ranges},
            {"strand_lengths", m.strand_lengths},
            {"bonded", m.bonded}};
  }
  json operator()(const Progress& m) const {
    json j = {{"stage", kStages[static_cast<int>(m.stage)]},
              {"done", m.done},
              {"total", m.total},
              {"per_second", m.per_second},
              {"eta_s", m.eta_s}};
    if (m.stage != Stage::video) return j;
    j["job"] = m.job;
    j["state"] = m.state;
    return j;
  }
  json operator()(const Events& m) const {
    json list = json::array();
    for (const auto& e : m.events)
      list.push_back({{"frame", e.frame}, {"kind", e.kind}, {"strand", e.strand}, {"text", e.text}});
    return {{"events", list}};
  }
  json operator()(const Palette& m) const {
    return {{"name", palette_name(m.name)}, {"status", m.status}, {"base", m.base}, {"element", m.element}};
  }
  json operator()(const Error& m) const { return {{"code", m.code}, {"message", m.message}}; }
  json operator()(const Picked& m) const {
    auto or_null = [](const auto& v) { return v ? json(*v) : json(nullptr); };
    return {{"x", m.x},
            {"y", m.y},
            {"seq", m.seq},
            {"frame", m.frame},
            {"step", m.step},
            {"nucleotide", or_null(m.nucleotide)},
            {"strand", or_null(m.strand)},
            {"base", or_null(m.base)},
            {"from_5p", or_null(m.from_5p)},
            {"status", or_null(m.status)},
            {"partner", or_null(m.partner)},
            {"design_partner", or_null(m.design_partner)},
            {"e_hb", or_null(m.e_hb)}};
  }
  json operator()(const Counts& m) const {
    return {{"frame", m.frame},
            {"correct", m.correct},
            {"single", m.single},
            {"unbonded", m.unbonded},
            {"incorrect", m.incorrect}};
  }
};

constexpr const char* kServerTypes[] = {"state",   "synopbond", "progress", "events",
                                        "palette", "error",     "counts",   "picked"};
static_assert(std::size(kServerTypes) == std::variant_size_v<ServerMessage>);

CompareState read_compare_state(const json& object) {
  if (!object.is_object()) throw FieldError("compare: expected an object or null");
  const FieldReader r(object);
  CompareState c;
  c.name = r.string("name", 256);
  const json& ids = r.array("datasets", 64);
  for (const auto& id : ids) {
    if (!id.is_string()) throw FieldError("compare.datasets: expected strings");
    c.datasets.push_back(id.get<std::string>());
  }
  c.index = r.integer("index", 0, std::max(0, static_cast<int>(c.datasets.size()) - 1));
  c.clock = r.choice("clock", {"step", "fraction"}) == "step" ? CompareClock::step : CompareClock::fraction;
  c.master_frame = r.integer64("master_frame", 0, kMaxFrame);
  c.master_step = r.integer64("master_step", std::numeric_limits<std::int64_t>::min() / 2, kMaxFrame * 1024);
  return c;
}

/// `state.selection`: canonical runs (ascending, disjoint, not touching), at most kMaxSelectionRanges,
/// whose lengths add up to `count`.
SelectionState read_selection(const json& object) {
  if (!object.is_object()) throw FieldError("selection: expected an object {count, strands, nucleotides}");
  const FieldReader r(object);
  SelectionState s;
  s.count = r.integer64("count", 0, kMaxFrame);
  for (const auto& id : r.array("strands", kMaxItems)) {
    if (!id.is_number_integer() || id.get<std::int64_t>() < 1 || id.get<std::int64_t>() > 1 << 30)
      throw FieldError("selection.strands: expected strand ids");
    s.strands.push_back(id.get<int>());
  }
  std::int64_t total = 0, end = -1;
  for (const auto& run : r.array("nucleotides", limits::kMaxSelectionRanges)) {
    if (!run.is_array() || run.size() != 2 || !run[0].is_number_integer() || !run[1].is_number_integer())
      throw FieldError("selection.nucleotides: expected [from, to] runs");
    const NucleotideRange n{run[0].get<std::int64_t>(), run[1].get<std::int64_t>()};
    if (n.from <= end || n.to <= n.from || n.to > kMaxFrame)
      throw FieldError("selection.nucleotides: runs must be ascending, disjoint and not empty");
    s.nucleotides.push_back(n);
    total += n.to - n.from;
    end = n.to;
  }
  if (total != s.count) throw FieldError("selection: count disagrees with the runs");
  return s;
}

State read_state(FieldReader& r) {
  State m;
  m.playing = r.boolean("playing");
  m.frame = r.integer64("frame", 0, kMaxFrame);
  m.step = r.integer64("step", std::numeric_limits<std::int64_t>::min() / 2, kMaxFrame * 1024);
  m.frames = r.integer64("frames", 0, kMaxFrame);
  m.frames_estimated = r.integer64("frames_estimated", 0, kMaxFrame);
  m.indexing = r.boolean("indexing");
  if (r.find("pending_seek")) m.pending_seek = r.integer64("pending_seek", 0, kMaxFrame);
  m.speed = r.number("speed", 0.0, 1e12);
  m.level = r.number("level", 1.0, 7.0);
  m.auto_camera = r.boolean("auto_camera");
  if (const auto* camera = r.find("camera")) {
    if (!camera->is_object()) throw FieldError("camera: expected an object {yaw, pitch, zoom}");
    const FieldReader c(*camera);
    m.camera = {c.number("yaw", -1e6, 1e6), c.number("pitch", -90.0, 90.0), c.number("zoom", 0.0, 1e6)};
  }
  m.auto_level = r.boolean("auto_level");
  m.follow = r.boolean("follow");
  m.between_events = r.boolean("between_events", false);
  if (const auto* selection = r.find("selection")) m.selection = read_selection(*selection);
  if (const auto* filter = r.find("filter")) m.filter = read_status_names(*filter, "filter", 16);
  m.role = r.choice("role", {"control", "watch"}) == "control" ? Role::control : Role::watch;
  m.session = r.string("session", 256);
  m.controller = r.string("controller", 256);
  m.client = r.string("client", 256, "");
  m.dataset = r.string("dataset", 256, "");
  if (const auto* compare = r.find("compare")) m.compare = read_compare_state(*compare);
  return m;
}

std::vector<double> read_fractions(const json& row) {
  if (!row.is_array()) throw FieldError("bonded: expected arrays of fractions");
  std::vector<double> out;
  for (const auto& x : row) {
    if (!x.is_number()) throw FieldError("bonded: expected numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

SynopBond read_synopbond(FieldReader& r) {
  SynopBond m;
  m.frames_total = r.integer64("frames_total", 0, kMaxFrame);
  m.columns = r.integer("columns", 0, 1 << 20);
  m.col_from = r.integer("col_from", 0, 1 << 20);
  m.col_to = r.integer("col_to", 0, 1 << 20);
  for (const auto& pr : r.array("frame_ranges", kMaxItems)) {
    if (!pr.is_array() || pr.size() != 2 || !pr[0].is_number_integer() || !pr[1].is_number_integer())
      throw FieldError("frame_ranges: expected [from, to] pairs");
    m.frame_ranges.emplace_back(pr[0].get<std::int64_t>(), pr[1].get<std::int64_t>());
  }
  for (const auto& n : r.array("strand_lengths", kMaxItems)) {
    if (!n.is_number_integer()) throw FieldError("strand_lengths: expected integers");
    m.strand_lengths.push_back(n.get<int>());
  }
  for (const auto& row : r.array("bonded", kMaxItems)) m.bonded.push_back(read_fractions(row));
  if (m.col_to < m.col_from || m.frame_ranges.size() != static_cast<std::size_t>(m.col_to - m.col_from) ||
      m.bonded.size() != m.frame_ranges.size())
    throw FieldError("col_from/col_to disagree with frame_ranges/bonded");
  return m;
}

Progress read_progress(FieldReader& r) {
  Progress m;
  const std::string stage = r.choice("stage", {"index", "bonds", "video"});
  m.stage = stage == "index" ? Stage::index : stage == "bonds" ? Stage::bonds : Stage::video;
  m.done = r.number("done", 0, 1e18);
  m.total = r.number("total", 0, 1e18);
  m.per_second = r.number("per_second", 0, 1e18, 0.0);
  m.eta_s = r.number("eta_s", 0, 1e18, 0.0);
  if (m.stage != Stage::video) return m;
  m.job = r.string("job", 64);
  m.state = r.choice("state", kVideoStates);
  return m;
}

Events read_events(FieldReader& r) {
  Events m;
  for (const auto& e : r.array("events", kMaxItems)) {
    if (!e.is_object()) throw FieldError("events: expected objects");
    FieldReader er(e);
    m.events.push_back({er.integer64("frame", 0, kMaxFrame), er.string("kind", 64),
                        er.integer("strand", 0, 1 << 30, 0), er.string("text", 4096, "")});
  }
  return m;
}

bool is_hex_colour(const std::string& s) {
  if (s.size() != 7 || s[0] != '#') return false;
  for (std::size_t i = 1; i < 7; ++i)
    if (!std::isxdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// An object with exactly these keys, each a "#rrggbb" string.
std::map<std::string, std::string> read_colours(FieldReader& r, const char* key,
                                                std::initializer_list<const char*> keys) {
  const auto* v = r.find(key);
  if (!v || !v->is_object() || v->size() != keys.size())
    throw FieldError(std::string(key) + ": expected an object with " + std::to_string(keys.size()) +
                     " colours");
  std::map<std::string, std::string> out;
  for (const char* k : keys) {
    auto it = v->find(k);
    if (it == v->end() || !it->is_string() || !is_hex_colour(it->get<std::string>()))
      throw FieldError(std::string(key) + "." + k + ": expected \"#rrggbb\"");
    out[k] = it->get<std::string>();
  }
  return out;
}

Palette read_palette(FieldReader& r) {
  Palette m;
  m.name = r.choice("name", {"default", "cvd"}) == "cvd" ? ColourPalette::cvd : ColourPalette::standard;
  m.status = read_colours(r, "status", {"correct", "single", "unbonded", "incorrect"});
  m.base = read_colours(r, "base", {"A", "C", "G", "T", "other"});
  m.element = read_colours(r, "element", {"C", "N", "O", "P", "H", "other"});
  return m;
}

Counts read_counts(FieldReader& r) {
  Counts m;
  m.frame = r.integer64("frame", 0, kMaxFrame);
  m.correct = r.integer64("correct", 0, kMaxFrame);
  m.single = r.integer64("single", 0, kMaxFrame);
  m.unbonded = r.integer64("unbonded", 0, kMaxFrame);
  m.incorrect = r.integer64("incorrect", 0, kMaxFrame);
  return m;
}

/// An optional index field: null or absent is nullopt.
std::optional<std::int64_t> index_or_null(FieldReader& r, const char* key) {
  if (!r.find(key)) return std::nullopt;
  return r.integer64(key, 0, kMaxFrame);
}

Picked read_picked(FieldReader& r) {
  Picked m;
  m.x = r.number("x", 0.0, 1e9);
  m.y = r.number("y", 0.0, 1e9);
  m.seq = static_cast<std::uint32_t>(r.integer64("seq", 0, std::numeric_limits<std::uint32_t>::max()));
  m.frame = r.integer64("frame", 0, kMaxFrame);
  m.step = r.integer64("step", std::numeric_limits<std::int64_t>::min() / 2, kMaxFrame * 1024);
  m.nucleotide = index_or_null(r, "nucleotide");
  m.strand = index_or_null(r, "strand");
  if (r.find("base")) m.base = r.string("base", 64);
  m.from_5p = index_or_null(r, "from_5p");
  if (r.find("status"))
    m.status = r.choice("status", {"correct", "incorrect", "unbonded", "single", "single_bonded"});
  m.partner = index_or_null(r, "partner");
  m.design_partner = index_or_null(r, "design_partner");
  if (r.find("e_hb")) m.e_hb = r.number("e_hb", -1e6, 1e6);
  return m;
}

ServerMessage read_by_type(const std::string& type, FieldReader& r) {
  if (type == "state") return read_state(r);
  if (type == "synopbond") return read_synopbond(r);
  if (type == "progress") return read_progress(r);
  if (type == "events") return read_events(r);
  if (type == "palette") return read_palette(r);
  if (type == "error") return Error{r.string("code", 64), r.string("message", 1 << 16, "")};
  if (type == "counts") return read_counts(r);
  if (type == "picked") return read_picked(r);
  throw UnknownType("unknown message type '" + type.substr(0, 64) + "'");
}

}  // namespace

ParseResult<ServerMessage> parse_server_message(std::string_view text) {
  return parse_with<ServerMessage>(text, read_by_type);
}

const char* type_name(const ServerMessage& message) {
  return kServerTypes[message.index()];
}

std::string to_json(const ServerMessage& message) {
  json j = std::visit(ServerJson{}, message);
  j["type"] = type_name(message);
  return j.dump();
}

}  // namespace synopset::protocol
