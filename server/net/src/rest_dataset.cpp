// REST endpoints below /api/datasets/{id} (SPEC §5). Pure functions of a dataset and a query.
#include "rest_dataset.hpp"

#include <charconv>
#include <sstream>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "synopset/analysis/synopbond_rows.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "wire_events.hpp"

namespace synopset::net {
namespace {

using nlohmann::json;

HttpResponse json_response(const json& j) {
  HttpResponse r;
  r.body = j.dump();
  return r;
}

json progress_json(const DatasetProgress& p) {
  const char* phase = p.phase == DatasetProgress::Phase::ready    ? "ready"
                      : p.phase == DatasetProgress::Phase::failed ? "failed"
                      : p.phase == DatasetProgress::Phase::gone   ? "gone"
                                                                  : "indexing";
  json j = {
      {"phase", phase},
      {"index",
       {{"fraction", p.index_fraction}, {"bytes_per_second", p.index_per_second}, {"eta_s", p.index_eta_s}}},
      {"bonds",
       {{"done", p.bonds.done},
        {"total", p.bonds.total},
        {"fraction", p.bonds.fraction},
        {"per_second", p.bonds.frames_per_second},
        {"eta_s", p.bonds.eta_s},
        {"complete", p.bonds.complete}}}};
  if (!p.error.empty()) j["error"] = p.error;
  if (!p.warning.empty()) j["warning"] = p.warning;
  if (!p.bonds.error.empty()) j["bonds"]["error"] = p.bonds.error;
  return j;
}

}  // namespace

bool parse_size(const std::map<std::string, std::string>& query, const char* key, std::size_t& out,
                std::string& error) {
  auto it = query.find(key);
  if (it == query.end() || it->second.empty()) return true;
  const auto& s = it->second;
  std::uint64_t v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || ptr != s.data() + s.size()) {
    error = std::string("'") + key + "' must be a non-negative integer";
    return false;
  }
  out = static_cast<std::size_t>(v);
  return true;
}

std::optional<HttpResponse> dataset_unavailable(const Dataset& d) {
  if (d.ready()) return std::nullopt;
  const auto p = d.progress();
  if (p.phase == DatasetProgress::Phase::failed) return error_response(500, "dataset_failed", p.error);
  auto r = error_response(503, "not_ready", "dataset '" + d.id() + "' is still being indexed");
  r.headers.emplace_back("Retry-After", "1");
  return r;
}

std::optional<HttpResponse> frame_missing(const Dataset& d, std::size_t frame) {
  const std::size_t frames = d.frame_count();
  if (frame < frames) return std::nullopt;
  const auto p = d.progress();
  if (p.indexing) {
    auto r = error_response(
        503, "frame_not_indexed",
        "frame " + std::to_string(frame) + " is not indexed yet (" + std::to_string(frames) + " of about " +
            std::to_string(std::max(frames, p.frames_expected)) + " frames indexed); retry");
    r.headers.emplace_back("Retry-After", "1");
    return r;
  }
  return error_response(
      404, "no_such_frame",
      "frame " + std::to_string(frame) + " is beyond the last frame (" + std::to_string(frames) + " frames)");
}

json dataset_summary(const Dataset& d) {
  json j = {{"id", d.id()},
            {"name", d.files().name},
            {"ready", d.ready()},
            {"progress", progress_json(d.progress())}};
  if (d.ready()) {
    j["frames"] = d.frame_count();
    j["nucleotides"] = d.topology().size();
    j["strands"] = d.topology().strand_count();
  }
  return j;
}

HttpResponse dataset_metadata(const Dataset& d, const std::vector<std::string>& cors_origins) {
  json j = dataset_summary(d);
  j["cors_origins"] = cors_origins;
  auto name = [](const std::filesystem::path& p) {
    return p.empty() ? json(nullptr) : json(p.filename().string());
  };
  j["files"] = {{"topology", name(d.files().topology)},
                {"trajectory", name(d.files().trajectory)},
                {"design", name(d.files().design)},
                {"layout2d", name(d.files().layout2d)},
                {"layout3d", name(d.files().layout3d)}};
  if (d.ready()) {
    const std::size_t n = d.frame_count();
    j["strand_lengths"] = d.strand_lengths();
    j["first_step"] = d.step(0);
    j["last_step"] = d.step(n - 1);
    j["design_source"] = d.design_source();
    j["model"] = std::string(analysis::to_string(d.settings().model));
    j["columns"] = d.store()->columns();
  }
  return json_response(j);
}

HttpResponse dataset_strands(const Dataset& d) {
  const auto& top = d.topology();
  const auto designed = d.design().designed_per_strand(top);
  const auto& strands = d.source()->scene_template().strands;  // identity colours, as drawn
  json list = json::array();
  for (std::size_t s = 0; s < top.strand_count(); ++s) {
    const auto& st = top.strands[s];
    list.push_back({{"id", st.id},
                    {"length", st.nucleotides.size()},
                    {"circular", st.circular},
                    {"sequence", top.sequence_5to3(s)},
                    {"designed", designed[s]},
                    {"colour", renderer::to_hex(strands[s].colour)},
                    {"nucleotides_5to3", st.five_to_three}});
  }
  return json_response({{"strands", list}});
}

HttpResponse frame_bonds(const Dataset& d, std::size_t frame) {
  if (auto missing = frame_missing(d, frame)) return *missing;
  analysis::FrameBonds b;
  try {
    b = d.frame_bonds(frame);
  } catch (const trajectory::ParseError& e) {
    spdlog::warn("dataset {}: {}", d.id(), e.what());
    return error_response(500, "parse_error", public_error(e.what()));
  }
  json pairs = json::array();
  for (const auto& p : b.pairs) pairs.push_back({p.i, p.j});
  json status = json::array();
  for (auto s : b.status) status.push_back(std::string(analysis::to_string(s)));
  json strands = json::array();
  for (std::size_t s = 0; s < b.strands.bonded.size(); ++s)
    strands.push_back({{"bonded", b.strands.bonded[s]}, {"correct", b.strands.correct[s]}});
  return json_response(
      {{"frame", b.frame}, {"step", b.step}, {"pairs", pairs}, {"status", status}, {"strands", strands}});
}

namespace {

HttpResponse synopbond_rows(const analysis::SynopBondTable& t, bool complete, std::size_t from,
                            std::size_t to, bool csv) {
  std::ostringstream out;
  HttpResponse r;
  if (csv) {
    analysis::write_synopbond_csv(t, from, to, out);
    r.content_type = "text/csv";
  } else {
    json lengths = t.strand_lengths();
    std::string head = json{
        {"strands", t.strand_count()},
        {"strand_lengths", lengths},
        {"design_source", t.design().source},
        {"from", from},
        {"to", to},
        {"stride", 1},
        {"complete", complete},
        {"frames_done",
         t.frames_done()}}.dump();
    head.pop_back();  // the closing brace: the rows follow, streamed by the one writer
    out << head << ",\"frames\":";
    analysis::write_synopbond_json_rows(t, from, to, out);
    out << "}";
  }
  r.body = out.str();
  return r;
}

/// Per strand, mean bonded less mean correct: nucleotides bonded, not to their design partner.
std::vector<double> mean_incorrect(const analysis::BondBucket& b) {
  std::vector<double> out(b.mean_bonded.size());
  for (std::size_t s = 0; s < out.size(); ++s) out[s] = b.mean_bonded[s] - b.mean_correct[s];
  return out;
}

HttpResponse synopbond_buckets(const analysis::SynopBondTable& t, bool complete, std::size_t from,
                               std::size_t to, std::size_t stride, bool csv) {
  const auto buckets = t.range(from, to, stride);
  HttpResponse r;
  if (csv) {
    std::ostringstream out;
    out << "frame_from,frame_to";
    for (std::size_t s = 1; s <= t.strand_count(); ++s) out << ",s" << s;
    out << "\n";
    for (const auto& b : buckets) {
      if (b.frames_counted == 0) continue;
      out << b.frame_from << "," << b.frame_to + 1;
      for (double m : b.mean_bonded) out << "," << m;
      out << "\n";
    }
    r.content_type = "text/csv";
    r.body = out.str();
    return r;
  }
  json rows = json::array();
  for (const auto& b : buckets) {
    if (b.frames_counted == 0) continue;
    rows.push_back({{"frame_from", b.frame_from},
                    {"frame_to", b.frame_to + 1},
                    {"frames_counted", b.frames_counted},
                    {"mean", b.mean_bonded},
                    {"min", b.min_bonded},
                    {"max", b.max_bonded},
                    {"mean_correct", b.mean_correct},
                    {"mean_incorrect", mean_incorrect(b)}});
  }
  json lengths = t.strand_lengths();
  r.body = json{
      {"strands", t.strand_count()},
      {"strand_lengths", lengths},
      {"design_source", t.design().source},
      {"from", from},
      {"to", to},
      {"stride", stride},
      {"complete", complete},
      {"buckets",
       rows}}.dump();
  return r;
}

}  // namespace

HttpResponse synopbond(const Dataset& d, const std::map<std::string, std::string>& query) {
  auto t = d.table();
  std::size_t from = 0, to = d.frame_count(), stride = 1;
  std::string err;
  if (!parse_size(query, "from", from, err) || !parse_size(query, "to", to, err) ||
      !parse_size(query, "stride", stride, err))
    return error_response(400, "bad_query", err);
  to = std::min(to, d.frame_count());
  if (stride == 0) return error_response(400, "bad_query", "'stride' must be >= 1");
  if (from > to) return error_response(400, "bad_query", "'from' must not exceed 'to'");
  const auto fmt = query.count("format") ? query.at("format") : "json";
  if (fmt != "json" && fmt != "csv") return error_response(400, "bad_query", "'format' must be json or csv");
  if (stride == 1) return synopbond_rows(*t, d.bonds_complete(), from, to, fmt == "csv");
  return synopbond_buckets(*t, d.bonds_complete(), from, to, stride, fmt == "csv");
}

HttpResponse stats(const Dataset& d, const std::map<std::string, std::string>& query) {
  auto t = d.table();
  std::size_t from = 0, to = d.frame_count();
  std::string err;
  if (!parse_size(query, "from", from, err) || !parse_size(query, "to", to, err))
    return error_response(400, "bad_query", err);
  to = std::min(to, d.frame_count());
  if (from > to) return error_response(400, "bad_query", "'from' must not exceed 'to'");
  const auto st = t->stats(from, to);
  json list = json::array();
  for (std::size_t s = 0; s < st.size(); ++s) {
    list.push_back({{"id", d.topology().strands[s].id},
                    {"mean_fraction", st[s].mean_fraction},
                    {"min_fraction", st[s].min_fraction},
                    {"max_fraction", st[s].max_fraction},
                    {"mean_correct_fraction", st[s].mean_correct_fraction},
                    {"first_fully_detached",
                     st[s].first_fully_detached < 0 ? json(nullptr) : json(st[s].first_fully_detached)},
                    {"frames_counted", st[s].frames_counted}});
  }
  return json_response({{"from", from}, {"to", to}, {"complete", d.bonds_complete()}, {"strands", list}});
}

json events_json(const Dataset& d) {
  const auto events = d.events();
  const auto wire = wire_events(events, d.topology());
  json list = json::array();
  // The WebSocket message's fields, and the kind-specific value (REST only).
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = wire.events[i];
    list.push_back({{"frame", e.frame},
                    {"kind", e.kind},
                    {"strand", e.strand},
                    {"value", events[i].value},
                    {"text", e.text}});
  }
  return list;
}

HttpResponse events(const Dataset& d) {
  auto t = d.table();
  return json_response(
      {{"complete", d.bonds_complete()}, {"frames_done", t->frames_done()}, {"events", events_json(d)}});
}

}  // namespace synopset::net
