// REST `compare`: parses the query, checks the datasets, and writes analysis::compare_runs as JSON or CSV.
#include "rest_compare.hpp"

#include <charconv>
#include <set>
#include <sstream>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "lockstep.hpp"
#include "rest_dataset.hpp"
#include "synopset/analysis/comparison.hpp"

namespace synopset::net {
namespace {

using nlohmann::json;
namespace an = synopset::analysis;

struct CompareQuery {
  std::vector<std::string> ids;
  an::CompareClock clock = an::CompareClock::step;
  std::size_t buckets = 100;
  bool csv = false;
};

std::variant<HttpResponse, std::vector<std::string>> parse_ids(const std::map<std::string, std::string>& q) {
  const auto it = q.find("datasets");
  const std::string list = it == q.end() ? "" : it->second;
  std::vector<std::string> ids;
  std::set<std::string> seen;
  for (std::size_t at = 0; !list.empty() && at <= list.size();) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    ids.push_back(list.substr(at, comma - at));
    at = comma + 1;
    if (!valid_dataset_id(ids.back()))
      return error_response(400, "bad_dataset_id", "dataset ids are names of [A-Za-z0-9._-], never paths");
    if (!seen.insert(ids.back()).second)
      return error_response(400, "bad_query", "dataset '" + ids.back() + "' is named twice in 'datasets'");
  }
  if (ids.size() < kMinCompared || ids.size() > kMaxCompared)
    return error_response(400, "bad_query",
                          "'datasets' must name " + std::to_string(kMinCompared) + " to " +
                              std::to_string(kMaxCompared) + " datasets, comma-separated: datasets=A,B");
  return ids;
}

std::variant<HttpResponse, CompareQuery> parse_query(const std::map<std::string, std::string>& q) {
  CompareQuery out;
  auto ids = parse_ids(q);
  if (auto* bad = std::get_if<HttpResponse>(&ids)) return *bad;
  out.ids = std::get<std::vector<std::string>>(std::move(ids));
  if (auto it = q.find("clock"); it != q.end()) {
    const auto clock = an::parse_compare_clock(it->second);
    if (!clock) return error_response(400, "bad_query", "'clock' must be step or fraction");
    out.clock = *clock;
  }
  std::string err;
  if (!parse_size(q, "buckets", out.buckets, err)) return error_response(400, "bad_query", err);
  if (out.buckets < 1 || out.buckets > kMaxCompareBuckets)
    return error_response(400, "bad_query",
                          "'buckets' must lie in [1, " + std::to_string(kMaxCompareBuckets) + "]");
  const std::string fmt = q.count("format") ? q.at("format") : "json";
  if (fmt != "json" && fmt != "csv") return error_response(400, "bad_query", "'format' must be json or csv");
  out.csv = fmt == "csv";
  return out;
}

// Null when the dataset's table is complete; else the error to answer.
std::optional<HttpResponse> table_unavailable(const Dataset& d, const an::SynopBondTable& t) {
  const auto p = t.progress();
  if (!p.error.empty()) return error_response(500, "bonds_failed", "dataset '" + d.id() + "': " + p.error);
  if (d.bonds_complete() && t.frames_done() > 0) return std::nullopt;
  auto r = error_response(503, "bonds_incomplete",
                          "dataset '" + d.id() + "': the SynopBond table has " + std::to_string(p.done) +
                              " of " + std::to_string(p.total) + " frames computed; retry");
  r.headers.emplace_back("Retry-After", "1");
  return r;
}

// Each dataset's complete table, or the error to answer (the first dataset's problem first).
std::variant<HttpResponse, std::vector<an::BondCounts>> load_runs(const DatasetRegistry& datasets,
                                                                  const std::vector<std::string>& ids) {
  std::vector<an::BondCounts> runs;
  for (const auto& id : ids) {
    const auto d = datasets.find(id);
    if (!d) return error_response(404, "not_found", "no dataset '" + id + "'");
    if (auto unavailable = dataset_unavailable(*d)) return *unavailable;
    const auto t = d->table();
    if (auto incomplete = table_unavailable(*d, *t)) return *incomplete;
    runs.push_back(t->snapshot());
    if (runs.back().strands != runs.front().strands)
      return error_response(
          400, "not_comparable",
          not_comparable_message(ids.front(), runs.front().strands, id, runs.back().strands));
  }
  return runs;
}

json or_null(const std::vector<double>& v) {
  return v.empty() ? json(nullptr) : json(v);
}

json bucket_json(const an::ComparisonBucket& b) {
  json frames = json::array(), bonded = json::array(), correct = json::array(), diff = json::array();
  for (const auto& r : b.runs) {
    frames.push_back(r.frames ? json{r.frame_from, r.frame_to} : json(nullptr));
    bonded.push_back(or_null(r.bonded));
    correct.push_back(or_null(r.correct));
  }
  for (const auto& d : b.diff) diff.push_back(or_null(d));
  return {{"clock_from", b.clock_from}, {"clock_to", b.clock_to}, {"frames", frames},
          {"bonded", bonded},           {"correct", correct},     {"diff", diff}};
}

json milestones_json(const an::Milestones& m) {
  json j = json::object();
  for (std::size_t k = 0; k < an::kMilestonePercents.size(); ++k)
    j[std::to_string(an::kMilestonePercents[k])] = m.steps[k] ? json(*m.steps[k]) : json(nullptr);
  return j;
}

HttpResponse comparison_json(const CompareQuery& q, const std::vector<an::BondCounts>& runs,
                             const an::Comparison& c) {
  json buckets = json::array(), milestones = json::object(), info = json::array();
  for (const auto& b : c.buckets) buckets.push_back(bucket_json(b));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    milestones[q.ids[r]] = milestones_json(c.milestones[r]);
    info.push_back({{"dataset", q.ids[r]},
                    {"frames", runs[r].frames()},
                    {"first_step", runs[r].steps.front()},
                    {"last_step", runs[r].steps.back()},
                    {"strand_lengths", runs[r].strand_lengths},
                    {"direction", std::string(an::to_string(c.milestones[r].direction))}});
  }
  HttpResponse r;
  r.body = json{{"datasets", q.ids},
                {"clock", std::string(an::to_string(c.clock))},
                {"clock_from", c.clock_from},
                {"clock_to", c.clock_to},
                {"runs", info},
                {"buckets", buckets},
                {"milestones", milestones}}
               .dump();
  return r;
}

void put_number(std::ostream& out, double v) {
  char buf[32];
  out.write(buf, std::to_chars(buf, buf + sizeof buf, v).ptr - buf);  // shortest text that reads back as v
}

// One line per bucket, run and strand; empty cells where the run has no frames in the bucket.
HttpResponse comparison_csv(const CompareQuery& q, std::size_t strands, const an::Comparison& c) {
  std::ostringstream out;
  out << "bucket,clock_from,clock_to,dataset,frame_from,frame_to,strand,bonded,correct,diff\n";
  for (std::size_t k = 0; k < c.buckets.size(); ++k) {
    const auto& b = c.buckets[k];
    for (std::size_t r = 0; r < b.runs.size(); ++r) {
      const auto& run = b.runs[r];
      const std::vector<double>* diff = r > 0 && !b.diff[r - 1].empty() ? &b.diff[r - 1] : nullptr;
      for (std::size_t s = 0; s < strands; ++s) {
        out << k << ",";
        put_number(out, b.clock_from);
        out << ",";
        put_number(out, b.clock_to);
        out << "," << q.ids[r] << ",";
        if (run.frames) {
          out << run.frame_from << "," << run.frame_to << "," << s + 1 << ",";
          put_number(out, run.bonded[s]);
          out << ",";
          put_number(out, run.correct[s]);
        } else {
          out << ",," << s + 1 << ",,";
        }
        out << ",";
        if (diff) put_number(out, (*diff)[s]);
        out << "\n";
      }
    }
  }
  HttpResponse r;
  r.content_type = "text/csv";
  r.body = out.str();
  return r;
}

}  // namespace

HttpResponse compare(const DatasetRegistry& datasets, const std::map<std::string, std::string>& query) {
  auto parsed = parse_query(query);
  if (auto* bad = std::get_if<HttpResponse>(&parsed)) return *bad;
  const auto& q = std::get<CompareQuery>(parsed);
  auto loaded = load_runs(datasets, q.ids);
  if (auto* bad = std::get_if<HttpResponse>(&loaded)) return *bad;
  const auto& runs = std::get<std::vector<an::BondCounts>>(loaded);
  std::vector<const an::BondCounts*> pointers;
  for (const auto& r : runs) pointers.push_back(&r);
  const auto c = an::compare_runs(pointers, q.clock, q.buckets);
  return q.csv ? comparison_csv(q, runs.front().strands, c) : comparison_json(q, runs, c);
}

}  // namespace synopset::net
