#include "rest_video.hpp"

#include <nlohmann/json.hpp>

#include "video_jobs.hpp"

namespace synopset::net {
namespace {

using nlohmann::json;

HttpResponse method_not_allowed(const char* allow) {
  auto r = error_response(405, "method_not_allowed", std::string("use ") + allow);
  r.headers.emplace_back("Allow", allow);
  return r;
}

json progress_json(const VideoJobStatus& s) {
  json j = json::parse(protocol::to_json(protocol::ServerMessage{s.progress}));
  j.erase("type");
  if (!s.error.empty()) j["error"] = s.error;
  return j;
}

HttpResponse json_response(int status, const json& body) {
  HttpResponse r;
  r.status = status;
  r.body = body.dump();
  return r;
}

HttpResponse refused(const VideoRefusal& refusal) {
  auto r = error_response(refusal.status, refusal.code, refusal.message);
  if (refusal.status == 503) r.headers.emplace_back("Retry-After", "5");
  return r;
}

/// POST /api/datasets/{id}/videos: the owner is the WebSocket client named, else the peer's address.
HttpResponse create(const HttpRequest& req, const Target& t, const ApiContext& ctx) {
  auto d = ctx.datasets.find(t.segments[2]);
  if (!d) return error_response(404, "not_found", "no dataset '" + t.segments[2] + "'");
  if (!d->ready())
    return error_response(503, "not_ready", "dataset '" + d->id() + "' is still being indexed");
  VideoJobRequest vr;
  vr.dataset = d;
  vr.tour_json = req.body;
  if (auto it = t.query.find("format"); it != t.query.end()) vr.format = it->second;
  if (auto it = t.query.find("client"); it != t.query.end()) vr.client = it->second;
  vr.owner = vr.client.empty() ? "address " + req.peer : "client " + vr.client;
  auto out = ctx.videos->create(vr);
  if (auto* refusal = std::get_if<VideoRefusal>(&out)) return refused(*refusal);
  const std::string& id = std::get<std::string>(out);
  auto r = json_response(202, {{"job", id}, {"status", "/api/videos/" + id}});
  r.headers.emplace_back("Location", "/api/videos/" + id);
  return r;
}

HttpResponse file(const VideoJobStatus& s) {
  if (s.file.empty())
    return error_response(409, "not_done", "video job " + s.progress.job + " is " + s.progress.state);
  HttpResponse r;
  r.content_type = s.content_type;
  r.file = s.file;
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + s.download_name + "\"");
  return r;
}

/// /api/videos/{job} and /api/videos/{job}/file.
HttpResponse job_route(const HttpRequest& req, const Target& t, const ApiContext& ctx) {
  const std::string& id = t.segments[2];
  const bool file_path = t.segments.size() == 4;
  if (file_path && t.segments[3] != "file") return error_response(404, "not_found", "no such video endpoint");
  const bool read = req.method == "GET" || req.method == "HEAD";
  if (file_path && !read) return method_not_allowed("GET, HEAD");
  if (!read && req.method != "DELETE") return method_not_allowed("GET, HEAD, DELETE");
  const auto s = req.method == "DELETE" ? ctx.videos->cancel(id) : ctx.videos->status(id);
  if (!s) return error_response(404, "not_found", "no video job '" + id.substr(0, 64) + "' (or it expired)");
  return file_path ? file(*s) : json_response(200, progress_json(*s));
}

}  // namespace

std::optional<HttpResponse> video_request(const HttpRequest& req, const ApiContext& ctx) {
  const Target t = parse_target(req.target);
  const auto& seg = t.segments;
  const bool create_path = seg.size() == 4 && seg[0] == "api" && seg[1] == "datasets" && seg[3] == "videos";
  const bool job_path = (seg.size() == 3 || seg.size() == 4) && seg[0] == "api" && seg[1] == "videos";
  if (!create_path && !job_path) return std::nullopt;
  if (ctx.videos == nullptr) return error_response(404, "not_found", "this server makes no videos");
  if (job_path) return job_route(req, t, ctx);
  if (req.method != "POST") return method_not_allowed("POST");
  if (!valid_dataset_id(seg[2]))
    return error_response(400, "bad_dataset_id", "dataset ids are names of [A-Za-z0-9._-], never paths");
  return create(req, t, ctx);
}

}  // namespace synopset::net
