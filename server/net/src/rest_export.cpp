// Exports for other tools (issue 24): oxView's files, `.oxview` JSON and overlays, with provenance.
#include "rest_export.hpp"

#include <fstream>
#include <sstream>
#include <variant>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "rest_dataset.hpp"
#include "synopset/analysis/occupancy.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/structure/frame_structure.hpp"
#include "synopset/structure/writers.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {
namespace {

using nlohmann::json;

constexpr const char* kUnits = "oxDNA simulation units (length 0.8518 nm)";

json frame_meta(const Dataset& d, std::size_t frame) {
  return {{"dataset", d.id()},
          {"frame", frame},
          {"step", d.step(frame)},
          {"model", std::string(analysis::to_string(d.settings().model))},
          {"units", kUnits}};
}

/// meta's fields as `X-Synopset-Key` headers (strings as they are, numbers and arrays as JSON).
void add_provenance_headers(HttpResponse& r, const json& meta) {
  for (const auto& [key, value] : meta.items()) {
    std::string name = "X-Synopset-" + key;
    name[11] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[11])));
    r.headers.emplace_back(name, value.is_string() ? value.get<std::string>() : value.dump());
  }
}

HttpResponse json_export(json body, const json& meta) {
  HttpResponse r;
  body["meta"] = meta;
  r.body = body.dump();
  add_provenance_headers(r, meta);
  return r;
}

HttpResponse attachment(std::string body, const std::string& filename, const json& meta) {
  HttpResponse r;
  r.content_type = "text/plain; charset=utf-8";
  r.body = std::move(body);
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + filename + "\"");
  add_provenance_headers(r, meta);
  return r;
}

HttpResponse parse_failed(const Dataset& d, const trajectory::ParseError& e) {
  spdlog::warn("dataset {}: {}", d.id(), e.what());
  return error_response(500, "parse_error", public_error(e.what()));
}

json vec(const glm::dvec3& v) {
  return json::array({v.x, v.y, v.z});
}

std::string monomer_type(char letter) {
  return letter == '?' ? std::string("X") : std::string(1, letter);
}

json oxview_strands(const Dataset& d, const trajectory::Frame& f, const analysis::FrameBonds& b,
                    bool by_status) {
  const auto& top = d.topology();
  std::vector<std::int32_t> partner;
  analysis::lowest_energy_partners_into(top.size(), b.pairs, partner);
  const auto& strand_list = d.source()->scene_template().strands;  // identity colours, as drawn
  const auto palette = d.options().palette;
  json strands = json::array();
  for (std::size_t s = 0; s < top.strand_count(); ++s) {
    const auto& st = top.strands[s];
    const auto strand_rgb = renderer::to_rgb24(strand_list[s].colour);
    bool rna = false;
    json monomers = json::array();
    for (const std::int32_t i : st.five_to_three) {
      const auto u = static_cast<std::size_t>(i);
      rna = rna || top.base_letter[u] == 'U';
      const auto rgb = by_status ? renderer::to_rgb24(renderer::status_colour(
                                       static_cast<renderer::Status>(b.status[u]), palette))
                                 : strand_rgb;
      monomers.push_back({{"id", i},
                          {"type", monomer_type(top.base_letter[u])},
                          {"class", "DNA"},
                          {"p", vec(f.r[u])},
                          {"a1", vec(f.a1[u])},
                          {"a3", vec(f.a3[u])},
                          {"n3", top.n3[u]},
                          {"n5", top.n5[u]},
                          {"bp", partner[u]},
                          {"color", rgb}});
    }
    if (rna)
      for (auto& m : monomers) m["class"] = "RNA";
    strands.push_back({{"id", st.id},
                       {"class", "NucleicAcidStrand"},
                       {"end5", st.five_to_three.front()},
                       {"end3", st.five_to_three.back()},
                       {"monomers", monomers}});
  }
  return strands;
}

/// The frames [from, to) of an occupancy query (default: all), at most kMaxOccupancyFrames; else the
/// error answer.
std::optional<HttpResponse> occupancy_range(const Dataset& d, const std::map<std::string, std::string>& query,
                                            std::size_t& from, std::size_t& to) {
  from = 0;
  to = d.frame_count();
  std::string err;
  if (!parse_size(query, "from", from, err) || !parse_size(query, "to", to, err))
    return error_response(400, "bad_query", err);
  to = std::min(to, d.frame_count());
  if (from >= to) return error_response(400, "bad_query", "'from' must be below 'to' (and the frame count)");
  if (to - from > kMaxOccupancyFrames)
    return error_response(400, "range_too_large",
                          "at most " + std::to_string(kMaxOccupancyFrames) + " frames per occupancy request");
  return std::nullopt;
}

/// The parts of a structure query (format, bfactor, from/to, strands) as a request; else the error answer.
std::variant<HttpResponse, structure::StructureRequest> structure_request(
    const Dataset& d, std::size_t frame, const std::map<std::string, std::string>& query,
    structure::Format& format) {
  const auto fmt = structure::parse_format(query.count("format") ? query.at("format") : "pdb");
  if (!fmt) return error_response(400, "bad_query", "'format' must be pdb or cif");
  format = *fmt;
  structure::StructureRequest r;
  r.frame = frame;
  r.dataset = d.id();
  const std::string bfactor = query.count("bfactor") ? query.at("bfactor") : "status";
  if (bfactor != "status" && bfactor != "occupancy")
    return error_response(400, "bad_query", "'bfactor' must be status or occupancy");
  if (bfactor == "occupancy") {
    r.bfactor = structure::BFactor::occupancy;
    if (auto bad = occupancy_range(d, query, r.from, r.to)) return *bad;
  } else if (query.count("from") || query.count("to")) {
    return error_response(400, "bad_query", "'from' and 'to' go with bfactor=occupancy");
  }
  if (auto it = query.find("strands"); it != query.end()) {
    try {
      r.strands = structure::parse_strand_list(it->second, d.topology());
    } catch (const std::invalid_argument& e) {
      return error_response(400, "bad_query", e.what());
    }
  }
  return r;
}

json structure_meta(const Dataset& d, const structure::StructureRequest& r) {
  json meta = frame_meta(d, r.frame);
  meta["units"] = structure::kDisplayFrameUnits;
  if (r.bfactor == structure::BFactor::status) {
    meta["bfactor"] = structure::kStatusBFactors;
  } else {
    meta["bfactor"] = "occupancy";
    meta["from"] = r.from;
    meta["to"] = r.to;
  }
  return meta;
}

}  // namespace

HttpResponse topology_file(const Dataset& d) {
  std::ifstream in(d.files().topology, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return error_response(500, "unreadable", "the topology file cannot be read");
  json meta = {{"dataset", d.id()}, {"model", std::string(analysis::to_string(d.settings().model))}};
  return attachment(text.str(), d.files().topology.filename().string(), meta);
}

HttpResponse frame_conf(const Dataset& d, std::size_t frame) {
  if (auto missing = frame_missing(d, frame)) return *missing;
  std::string text;
  try {
    d.store()->read_frame_text(frame, text);
  } catch (const trajectory::ParseError& e) {
    return parse_failed(d, e);
  }
  return attachment(std::move(text), d.id() + "-frame" + std::to_string(frame) + ".dat",
                    frame_meta(d, frame));
}

HttpResponse frame_oxview(const Dataset& d, std::size_t frame,
                          const std::map<std::string, std::string>& query) {
  if (auto missing = frame_missing(d, frame)) return *missing;
  const std::string colour = query.count("color") ? query.at("color") : "strand";
  if (colour != "strand" && colour != "status")
    return error_response(400, "bad_query", "'color' must be strand or status");
  trajectory::Frame f;
  analysis::FrameBonds b;
  try {
    d.store()->read_frame(frame, f);
    b = analysis::analyse_frame(d.topology(), d.design(), f, static_cast<std::int64_t>(frame), d.settings());
  } catch (const trajectory::ParseError& e) {
    return parse_failed(d, e);
  }
  json system = {{"id", 0}, {"strands", oxview_strands(d, f, b, colour == "status")}};
  auto r = json_export({{"box", vec(f.box)}, {"systems", json::array({system})}}, frame_meta(d, frame));
  r.headers.emplace_back("Content-Disposition",
                         "attachment; filename=\"" + d.id() + "-frame" + std::to_string(frame) + ".oxview\"");
  return r;
}

HttpResponse frame_status(const Dataset& d, std::size_t frame) {
  if (auto missing = frame_missing(d, frame)) return *missing;
  analysis::FrameBonds b;
  try {
    b = d.frame_bonds(frame);
  } catch (const trajectory::ParseError& e) {
    return parse_failed(d, e);
  }
  json codes = json::array();
  for (const auto s : b.status) codes.push_back(analysis::synopframe_code(s));
  return json_export({{"status", codes}}, frame_meta(d, frame));
}

HttpResponse occupancy(const Dataset& d, const std::map<std::string, std::string>& query) {
  std::size_t from = 0, to = 0;
  if (auto bad = occupancy_range(d, query, from, to)) return *bad;
  analysis::Occupancy occ;
  try {
    occ = analysis::occupancy(*d.store(), d.topology(), d.design(), d.settings(), from, to);
  } catch (const trajectory::ParseError& e) {
    return parse_failed(d, e);
  }
  json meta = {{"dataset", d.id()},
               {"from", from},
               {"to", to},
               {"steps", {d.step(from), d.step(to - 1)}},
               {"model", std::string(analysis::to_string(d.settings().model))},
               {"units", "fraction of frames in [from, to)"}};
  return json_export({{"from", from}, {"to", to}, {"occupancy", occ.correct}, {"bonded", occ.bonded}}, meta);
}

HttpResponse frame_structure(const Dataset& d, std::size_t frame,
                             const std::map<std::string, std::string>& query) {
  if (auto missing = frame_missing(d, frame)) return *missing;
  structure::Format format = structure::Format::pdb;
  auto request = structure_request(d, frame, query, format);
  if (auto* bad = std::get_if<HttpResponse>(&request)) return *bad;
  const auto& r = std::get<structure::StructureRequest>(request);
  std::string text;
  try {
    text = structure::write_structure(structure::frame_structure(d.source(), r), format);
  } catch (const trajectory::ParseError& e) {
    return parse_failed(d, e);
  } catch (const structure::FormatLimitError& e) {
    return error_response(400, "too_large_for_pdb", e.what());
  } catch (const std::invalid_argument& e) {
    return error_response(400, "bad_query", e.what());
  } catch (const std::out_of_range& e) {
    return error_response(404, "no_such_frame", e.what());  // the trajectory shrank meanwhile
  }
  return attachment(std::move(text),
                    d.id() + "-frame" + std::to_string(frame) + "." + structure::to_string(format),
                    structure_meta(d, r));
}

}  // namespace synopset::net
