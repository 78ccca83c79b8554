#pragma once
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <variant>

#include "synopset/analysis/display.hpp"
#include "synopset/net/dataset_registry.hpp"
#include "synopset/net/http_types.hpp"
#include "synopset/net/metrics.hpp"
#include "synopset/net/server_config.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::net {

class VideoJobs;

/// What a request handler needs; all of it outlives the handler call.
struct ApiContext {
  const DatasetRegistry& datasets;
  const Metrics& metrics;
  std::filesystem::path web_root;  ///< static files come only from here (web-client/)
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::string limits = limits_json(ServerConfig{});  ///< the body of /api/limits: the effective bounds
  /// Origins whose pages may read REST answers (`serve --cors-origin`; "*": any); others get no
  /// Access-Control-Allow-Origin, and their preflight is refused.
  std::vector<std::string> cors_origins = {};
  /// The server's video jobs (`/api/datasets/{id}/videos`, `/api/videos/...`); null: none (404).
  VideoJobs* videos = nullptr;
};

/// A request for `/api/datasets/{id}/frames/{n}/image`: the HTTP layer renders it on the render thread.
struct ImageRequest {
  std::shared_ptr<Dataset> dataset;
  std::size_t frame = 0;
  double level = 4.0;
  int width = 1280;
  int height = 720;
  bool png = false;
  int jpeg_quality = 90;
  renderer::Quality quality = renderer::Quality::full;  ///< `quality=interactive|full`
  analysis::PbcMode pbc = analysis::PbcMode::center;    ///< `pbc=center|box|none`, as `render --pbc`
};

/// A request whose answer is too much work for the I/O thread (e.g. `/occupancy`): the HTTP layer runs
/// `work` as one task on `budget` (the dataset's background workers, shared with its loading and
/// SynopBond table) and sends what it returns. `work` never throws; it may run after the connection
/// closed and keeps what it reads alive itself.
struct BackgroundRequest {
  std::shared_ptr<parallel::ThreadBudget> budget;
  std::function<HttpResponse()> work;
};

/// What handle_request answers: a response, an image to render, or work for the background workers.
using RequestOutcome = std::variant<HttpResponse, ImageRequest, BackgroundRequest>;

/// Answers one HTTP request: REST (SPEC §5), /metrics, or a static file from the web root, and CORS
/// preflights (OPTIONS) for GET from `cors_origins`. Pure apart from reading datasets and files and
/// creating, reading and cancelling video jobs; never throws (errors become JSON with a status code).
RequestOutcome handle_request(const HttpRequest& request, const ApiContext& context);

/// A static file below `web_root` for the decoded path segments ("" or a directory: index.html).
/// Only regular files inside the root are served (symlinks leaving it are refused).
HttpResponse serve_static(const std::filesystem::path& web_root, const std::vector<std::string>& segments);

}  // namespace synopset::net
