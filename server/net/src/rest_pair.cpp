// `GET .../frames/{n}/pair?i&j`: one pair's E_HB and its factors, from the analysis code that decides
// pairing (analysis::hb_terms), so that what it shows is what the pair search decided.
#include "rest_pair.hpp"

#include <optional>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "rest_dataset.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {
namespace {

using nlohmann::json;

// Reads nucleotide index `key` (required, below n) into out; an error response otherwise.
std::optional<HttpResponse> read_index(const std::map<std::string, std::string>& query, const char* key,
                                       std::size_t n, std::int32_t& out) {
  std::size_t v = 0;
  std::string err;
  if (!query.count(key) || query.at(key).empty())
    return error_response(400, "bad_query", std::string("'") + key + "' (a nucleotide index) is required");
  if (!parse_size(query, key, v, err)) return error_response(400, "bad_query", err);
  if (v >= n)
    return error_response(400, "bad_query",
                          std::string("'") + key + "' = " + std::to_string(v) +
                              " is out of range: it must be below " + std::to_string(n) +
                              " (the dataset's nucleotides are 0 to " + std::to_string(n - 1) + ")");
  out = static_cast<std::int32_t>(v);
  return std::nullopt;
}

std::string exclusion_reason(const trajectory::Topology& top, std::int32_t i, std::int32_t j,
                             analysis::PairExclusion why) {
  if (why == analysis::PairExclusion::backbone_neighbours)
    return "nucleotides " + std::to_string(i) + " and " + std::to_string(j) +
           " are backbone neighbours: oxDNA has no hydrogen-bonding term between them";
  return "bases " + base_name(top, i) + " (" + std::to_string(i) + ") and " + base_name(top, j) + " (" +
         std::to_string(j) +
         ") are not Watson-Crick complementary: only A-T and G-C pair (base types adding up to 3)";
}

json terms_json(const analysis::HbTerms& t) {
  static const char* const kNames[6] = {"theta1", "theta2", "theta3", "theta4", "theta7", "theta8"};
  json j = {{"r_hb", t.r_hb}, {"f1", t.f1}};
  for (int k = 0; k < 6; ++k) {
    j[kNames[k]] = t.theta[k];
    j[std::string("f4_") + kNames[k]] = t.f4[k];
  }
  return j;
}

}  // namespace

std::string base_name(const trajectory::Topology& top, std::int32_t i) {
  const char letter = top.base_letter[static_cast<std::size_t>(i)];
  return letter == '?' ? "type " + std::to_string(top.base_type[static_cast<std::size_t>(i)])
                       : std::string(1, letter);
}

HttpResponse frame_pair(const Dataset& d, std::size_t frame,
                        const std::map<std::string, std::string>& query) {
  const auto& top = d.topology();
  std::int32_t i = 0, j = 0;
  if (auto bad = read_index(query, "i", top.size(), i)) return *bad;
  if (auto bad = read_index(query, "j", top.size(), j)) return *bad;
  if (i == j) return error_response(400, "bad_pair", "'i' and 'j' must be two different nucleotides");
  if (auto missing = frame_missing(d, frame)) return *missing;
  trajectory::Frame f;
  try {
    d.store()->read_frame(frame, f);
  } catch (const trajectory::ParseError& e) {
    spdlog::warn("dataset {}: {}", d.id(), e.what());
    return error_response(500, "parse_error", public_error(e.what()));
  }
  const auto settings = d.settings();
  json body = {{"frame", frame},
               {"step", f.step},
               {"i", i},
               {"j", j},
               {"model", std::string(analysis::to_string(settings.model))},
               {"threshold", analysis::kHbCut}};
  const auto why = analysis::hb_exclusion(top, i, j);
  if (why != analysis::PairExclusion::none) {
    body["e_hb"] = 0.0;
    body["bonded"] = false;
    body["terms"] = nullptr;
    body["reason"] = exclusion_reason(top, i, j, why);
  } else {
    const analysis::HbTerms t = analysis::hb_terms(top, f, i, j, settings);
    body["e_hb"] = t.energy;
    body["bonded"] = t.energy < analysis::kHbCut;
    body["terms"] = terms_json(t);
  }
  HttpResponse r;
  r.body = body.dump();
  return r;
}

}  // namespace synopset::net
