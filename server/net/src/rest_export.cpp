// Exports for other tools (issue 24): oxView's files, `.oxview` JSON and overlays, with provenance.
#include "rest_export.hpp"

#include <fstream>
#include <sstream>
#include <variant>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "rest_dataset.hpp"
#include "rest_occupancy.hpp"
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

}  // namespace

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

namespace {

HttpResponse attachment(std::string body, const std::string& filename, const json& meta) {
  HttpResponse r;
  r.content_type = "text/plain; charset=utf-8";
  r.body = std::move(body);
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + filename + "\"");
  add_provenance_headers(r, meta);
  return r;
}

}  // namespace

HttpResponse parse_failed(const Dataset& d, const trajectory::ParseError& e) {
  spdlog::warn("dataset {}: {}", d.id(), e.what());
  return error_response(500, "parse_error", public_error(e.what()));
}

namespace {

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

namespace {

/// The structure of a checked request (occupancy B-factors already in it when asked for).
HttpResponse structure_answer(const Dataset& d, const structure::StructureRequest& r,
                              structure::Format format) {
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
                    d.id() + "-frame" + std::to_string(r.frame) + "." + structure::to_string(format),
                    structure_meta(d, r));
}

}  // namespace

RequestOutcome frame_structure(const std::shared_ptr<Dataset>& d, std::size_t frame,
                               const std::map<std::string, std::string>& query) {
  if (auto missing = frame_missing(*d, frame)) return *missing;
  structure::Format format = structure::Format::pdb;
  auto request = structure_request(*d, frame, query, format);
  if (auto* bad = std::get_if<HttpResponse>(&request)) return *bad;
  auto r = std::get<structure::StructureRequest>(request);
  if (r.bfactor != structure::BFactor::occupancy) return structure_answer(*d, r, format);
  // The occupancy comes from the SynopBond table, on the background workers.
  return BackgroundRequest{d->options().budget, [d, r, format]() mutable {
                             auto occ = dataset_occupancy(*d, r.from, r.to, false);
                             if (auto* bad = std::get_if<HttpResponse>(&occ)) return *bad;
                             r.occupancy = std::get<analysis::Occupancy>(occ).correct;
                             return structure_answer(*d, r, format);
                           }};
}

}  // namespace synopset::net
