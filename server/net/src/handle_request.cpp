#include "synopset/net/handle_request.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "rest_compare.hpp"
#include "rest_dataset.hpp"
#include "rest_export.hpp"
#include "rest_occupancy.hpp"
#include "rest_pair.hpp"
#include "rest_video.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::net {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;

constexpr std::size_t kMaxStaticFileBytes = 16 << 20;

const char* mime_type(const fs::path& p) {
  const auto ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".wasm") return "application/wasm";
  return "application/octet-stream";
}

HttpResponse not_found(const std::string& what) {
  return error_response(404, "not_found", what);
}

std::variant<HttpResponse, ImageRequest> image_request(const std::shared_ptr<Dataset>& d, std::size_t frame,
                                                       const std::map<std::string, std::string>& q) {
  ImageRequest r;
  r.dataset = d;
  r.frame = frame;
  std::size_t w = 1280, h = 720;
  std::string err;
  if (!parse_size(q, "width", w, err) || !parse_size(q, "height", h, err))
    return error_response(400, "bad_query", err);
  using protocol::kMaxImagePixels, protocol::kMaxImageSide;
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    return error_response(400, "bad_query",
                          "width and height must lie in [1, " + std::to_string(kMaxImageSide) + "]");
  if (!protocol::image_size_allowed(std::int64_t(w), std::int64_t(h)))
    return error_response(400, "image_too_large",
                          std::to_string(w) + "x" + std::to_string(h) + " is over " +
                              std::to_string(kMaxImagePixels) + " pixels");
  r.width = static_cast<int>(w);
  r.height = static_cast<int>(h);
  if (auto it = q.find("level"); it != q.end()) {
    char* end = nullptr;
    const double level = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !(level >= 1.0 && level <= 7.0))
      return error_response(400, "bad_query", "'level' must be a number in [1, 7]");
    r.level = level;
  }
  const std::string fmt = q.count("format") ? q.at("format") : "jpeg";
  if (fmt != "jpeg" && fmt != "png") return error_response(400, "bad_query", "'format' must be jpeg or png");
  r.png = fmt == "png";
  if (auto it = q.find("quality"); it != q.end()) {
    if (it->second != "interactive" && it->second != "full")
      return error_response(400, "bad_query", "'quality' must be interactive or full");
    r.quality = it->second == "full" ? renderer::Quality::full : renderer::Quality::interactive;
  }
  if (auto it = q.find("pbc"); it != q.end()) {
    const auto pbc = analysis::parse_pbc_mode(it->second);
    if (!pbc) return error_response(400, "bad_query", "'pbc' must be center, box or none");
    r.pbc = *pbc;
  }
  if (auto missing = frame_missing(*d, frame)) return *missing;
  return r;
}

RequestOutcome dataset_route(const Target& t, const ApiContext& ctx) {
  const auto& seg = t.segments;  // api datasets {id} ...
  auto d = ctx.datasets.find(seg[2]);
  if (!d) return not_found("no dataset '" + seg[2] + "'");
  if (seg.size() == 3) return dataset_metadata(*d, ctx.cors_origins);
  if (auto unavailable = dataset_unavailable(*d)) return *unavailable;
  const std::string& what = seg[3];
  if (seg.size() == 4) {
    if (what == "strands") return dataset_strands(*d);
    if (what == "synopbond") return synopbond(*d, t.query);
    if (what == "stats") return stats(*d, t.query);
    if (what == "events") return events(*d);
    if (what == "topology") return topology_file(*d);
    if (what == "occupancy") return occupancy(d, t.query);
  }
  if (seg.size() == 6 && what == "frames") {
    std::size_t frame = 0;
    std::string err;
    if (!parse_size({{"frame", seg[4]}}, "frame", frame, err))
      return error_response(400, "bad_frame", "frame index must be a non-negative integer");
    if (seg[5] == "bonds") return frame_bonds(*d, frame);
    if (seg[5] == "image") {
      auto r = image_request(d, frame, t.query);
      if (auto* ir = std::get_if<ImageRequest>(&r)) return std::move(*ir);
      return std::get<HttpResponse>(std::move(r));
    }
    if (seg[5] == "conf") return frame_conf(*d, frame);
    if (seg[5] == "oxview") return frame_oxview(*d, frame, t.query);
    if (seg[5] == "status") return frame_status(*d, frame);
    if (seg[5] == "structure") return frame_structure(d, frame, t.query);
    if (seg[5] == "pair") return frame_pair(*d, frame, t.query);
  }
  return not_found("no endpoint " + t.segments.back() + " for datasets");
}

HttpResponse health(const ApiContext& ctx) {
  const double up = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
  std::size_t ready = 0;
  for (const auto& d : ctx.datasets.all()) ready += d->ready();
  HttpResponse r;
  r.body = json{{"status", "ok"}, {"datasets", ctx.datasets.all().size()}, {"ready", ready}, {"uptime_s", up}}
               .dump();
  return r;
}

HttpResponse dataset_list(const ApiContext& ctx) {
  json list = json::array();
  for (const auto& d : ctx.datasets.all()) list.push_back(dataset_summary(*d));
  HttpResponse r;
  r.body = json{{"datasets", list}}.dump();
  return r;
}

}  // namespace

HttpResponse serve_static(const fs::path& web_root, const std::vector<std::string>& segments) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(web_root, ec);
  if (ec || !fs::is_directory(root)) return not_found("no web client here");
  fs::path p = root;
  for (const auto& s : segments) p /= s;
  if (fs::is_directory(p, ec)) p /= "index.html";
  const fs::path real = fs::weakly_canonical(p, ec);
  // After resolving symlinks the file must still lie inside the root.
  const auto rel = real.lexically_relative(root);
  if (ec || rel.empty() || *rel.begin() == ".." || !fs::is_regular_file(real, ec))
    return not_found("no such file");
  if (fs::file_size(real, ec) > kMaxStaticFileBytes)
    return error_response(403, "forbidden", "file too large");
  std::ifstream in(real, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  HttpResponse r;
  r.content_type = mime_type(real);
  r.body = ss.str();
  r.headers.emplace_back("Cache-Control", "no-cache");
  return r;
}

namespace {

bool cors_allowed(const std::string& origin, const ApiContext& ctx) {
  if (origin.empty()) return false;
  for (const auto& o : ctx.cors_origins)
    if (o == origin || o == "*") return true;
  return false;
}

// A CORS preflight: only listed origins, only for reading.
HttpResponse preflight(const HttpRequest& req, const ApiContext& ctx) {
  if (!cors_allowed(req.origin, ctx))
    return error_response(403, "bad_origin",
                          "origin '" + req.origin.substr(0, 100) +
                              "' may not read this server's REST API; start it with --cors-origin ORIGIN");
  HttpResponse r;
  r.status = 204;
  r.content_type.clear();
  r.headers.emplace_back("Access-Control-Allow-Methods", "GET, HEAD");
  r.headers.emplace_back("Access-Control-Max-Age", "600");
  return r;
}

RequestOutcome route(const HttpRequest& req, const ApiContext& ctx) {
  try {
    if (req.method == "OPTIONS") return preflight(req, ctx);
    if (auto video = video_request(req, ctx)) return *video;
    if (req.method != "GET" && req.method != "HEAD") {
      auto r = error_response(405, "method_not_allowed", "only GET is supported");
      r.headers.emplace_back("Allow", "GET, HEAD, OPTIONS");
      return r;
    }
    const Target t = parse_target(req.target);
    if (!t.ok) return error_response(400, "bad_path", t.error);
    const auto& seg = t.segments;
    if (!seg.empty() && seg[0] == "metrics" && seg.size() == 1) {
      HttpResponse r;
      r.content_type = "text/plain; version=0.0.4";
      r.body = ctx.metrics.prometheus_text(ctx.datasets);
      return r;
    }
    if (seg.empty() || seg[0] != "api") return serve_static(ctx.web_root, seg);
    if (seg.size() == 2 && seg[1] == "health") return health(ctx);
    if (seg.size() == 2 && seg[1] == "limits") {
      HttpResponse r;
      r.body = ctx.limits;
      return r;
    }
    if (seg.size() == 2 && seg[1] == "datasets") return dataset_list(ctx);
    if (seg.size() == 2 && seg[1] == "compare") return compare(ctx.datasets, t.query);
    if (seg.size() >= 3 && seg[1] == "datasets") {
      if (!valid_dataset_id(seg[2]))
        return error_response(400, "bad_dataset_id", "dataset ids are names of [A-Za-z0-9._-], never paths");
      return dataset_route(t, ctx);
    }
    return not_found("no API endpoint " + req.target.substr(0, 200));
  } catch (const std::exception& e) {
    return error_response(500, "internal", e.what());
  }
}

}  // namespace

RequestOutcome handle_request(const HttpRequest& req, const ApiContext& ctx) {
  auto out = route(req, ctx);
  if (ctx.cors_origins.empty() || std::holds_alternative<ImageRequest>(out)) return out;
  std::vector<std::pair<std::string, std::string>> cors = {{"Vary", "Origin"}};
  if (cors_allowed(req.origin, ctx)) {
    cors.emplace_back("Access-Control-Allow-Origin", req.origin);
    cors.emplace_back("Access-Control-Expose-Headers",
                      "Content-Disposition, X-Synopset-Dataset, X-Synopset-Frame, X-Synopset-Step, "
                      "X-Synopset-Model, X-Synopset-Units, X-Synopset-From, X-Synopset-To, X-Synopset-Steps");
  }
  if (auto* r = std::get_if<HttpResponse>(&out)) {
    r->headers.insert(r->headers.end(), cors.begin(), cors.end());
  } else if (auto* b = std::get_if<BackgroundRequest>(&out)) {
    b->work = [work = std::move(b->work), cors] {
      HttpResponse r = work();
      r.headers.insert(r.headers.end(), cors.begin(), cors.end());
      return r;
    };
  }
  return out;
}

}  // namespace synopset::net
