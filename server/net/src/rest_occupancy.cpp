// Occupancy over any range (issue 22 item 4), from the SynopBond table's per-nucleotide store.
#include "rest_occupancy.hpp"

#include <sstream>

#include <nlohmann/json.hpp>

#include "rest_dataset.hpp"
#include "rest_export.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {
namespace {

using nlohmann::json;

HttpResponse not_computed(const analysis::SynopBondTable& t, std::size_t from, std::size_t to) {
  auto r = error_response(503, "not_computed",
                          "frames [" + std::to_string(from) + ", " + std::to_string(to) +
                              ") are not all in the SynopBond table yet (" + std::to_string(t.frames_done()) +
                              " of " + std::to_string(t.frames_total()) + " frames computed); ask again");
  r.headers.emplace_back("Retry-After", "1");
  return r;
}

json occupancy_meta(const Dataset& d, std::size_t from, std::size_t to) {
  return {{"dataset", d.id()},
          {"from", from},
          {"to", to},
          {"steps", {d.step(from), d.step(to - 1)}},
          {"model", std::string(analysis::to_string(d.settings().model))},
          {"units", "fraction of frames in [from, to)"}};
}

HttpResponse occupancy_answer(const Dataset& d, std::size_t from, std::size_t to, const std::string& format,
                              bool wrong_partner) {
  auto result = dataset_occupancy(d, from, to, wrong_partner);
  if (auto* bad = std::get_if<HttpResponse>(&result)) return *bad;
  const auto& o = std::get<analysis::Occupancy>(result);
  const json meta = occupancy_meta(d, from, to);
  std::ostringstream out;
  HttpResponse r;
  if (format == "oxview")  // only the overlay: oxView reads every key as one
    analysis::write_occupancy_overlay(o, out);
  else if (format == "csv")
    analysis::write_occupancy_csv(o, out);
  else
    analysis::write_occupancy_json(o, out, meta.dump());
  if (format == "csv") r.content_type = "text/csv";
  r.body = out.str();
  add_provenance_headers(r, meta);
  return r;
}

}  // namespace

std::optional<HttpResponse> occupancy_range(const Dataset& d, const std::map<std::string, std::string>& query,
                                            std::size_t& from, std::size_t& to) {
  from = 0;
  to = d.frame_count();
  std::string err;
  if (!parse_size(query, "from", from, err) || !parse_size(query, "to", to, err))
    return error_response(400, "bad_query", err);
  to = std::min(to, d.frame_count());
  if (from >= to)
    return error_response(400, "bad_range",
                          "the range [from, to) is empty: 'from' must be below 'to' and the " +
                              std::to_string(d.frame_count()) + " frames");
  return std::nullopt;
}

std::variant<HttpResponse, analysis::Occupancy> dataset_occupancy(const Dataset& d, std::size_t from,
                                                                  std::size_t to, bool wrong_partner) {
  const auto table = d.table();
  try {
    if (wrong_partner && to - from > kMaxOccupancyReadFrames)
      return error_response(400, "range_too_large",
                            "wrong_partner=true reads every frame of the range: at most " +
                                std::to_string(kMaxOccupancyReadFrames) + " frames");
    if (wrong_partner) {
      analysis::WrongPartners wrong(d.topology().size());
      auto o = analysis::occupancy_fractions(
          analysis::count_occupancy(table->store(), d.topology(), table->design(), table->settings(), from,
                                    to, *d.options().budget, &wrong));
      o.wrong_partner = wrong.most_frequent();
      return o;
    }
    if (to > table->frames_total()) return not_computed(*table, from, to);
    const auto counts = table->occupancy(from, to, kMaxOccupancyReadFrames);
    if (!counts) return not_computed(*table, from, to);
    return analysis::occupancy_fractions(*counts);
  } catch (const trajectory::ParseError& e) {
    return parse_failed(d, e);
  } catch (const std::out_of_range& e) {
    return error_response(404, "no_such_frame", e.what());  // the trajectory shrank meanwhile
  } catch (const std::exception& e) {
    return error_response(500, "internal", e.what());
  }
}

RequestOutcome occupancy(const std::shared_ptr<Dataset>& d, const std::map<std::string, std::string>& query) {
  std::size_t from = 0, to = 0;
  if (auto bad = occupancy_range(*d, query, from, to)) return *bad;
  const std::string format = query.count("format") ? query.at("format") : "json";
  if (format != "json" && format != "csv" && format != "oxview")
    return error_response(400, "bad_query", "'format' must be json, csv or oxview");
  const std::string wrong = query.count("wrong_partner") ? query.at("wrong_partner") : "false";
  if (wrong != "true" && wrong != "false")
    return error_response(400, "bad_query", "'wrong_partner' must be true or false");
  return BackgroundRequest{d->options().budget, [d, from, to, format, partner = wrong == "true"] {
                             return occupancy_answer(*d, from, to, format, partner);
                           }};
}

}  // namespace synopset::net
