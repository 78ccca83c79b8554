// `synopset serve [DATASET_DIR...]` (SPEC §5): datasets (or the bundled demo) over HTTP + WebSocket.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/server.hpp"
#include "synopset/renderer/colours.hpp"

namespace synopset::app {
namespace {
namespace fs = std::filesystem;

struct ServeArgs {
  std::vector<std::string> datasets;
  std::string config_file;
  std::string log_level = "info";
  std::string model;
  std::string palette = "default";
  net::ServerConfig server;
  std::string web_root;
  bool allow_outside_paths = false;
  CommonOptions common;
  CLI::App* cmd = nullptr;
};

/// Applies `--config FILE` keys (named like the long flags, '-' or '_') that were not given as flags.
void apply_config(ServeArgs& a) {
  std::ifstream in(a.config_file);
  if (!in) throw std::runtime_error(a.config_file + ": cannot read");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(a.config_file + ":1: not a JSON object");
  for (const auto& [raw_key, v] : j.items()) {
    std::string key = raw_key;
    for (auto& c : key) c = c == '_' ? '-' : c;
    auto* opt = a.cmd->get_option_no_throw("--" + key);
    if (key == "datasets") opt = a.cmd->get_option_no_throw("datasets");
    if (!opt) throw std::runtime_error(a.config_file + ": unknown key '" + raw_key + "'");
    if (opt->count() > 0) continue;  // flags win
    std::vector<std::string> values;
    if (v.is_array()) {
      for (const auto& x : v) values.push_back(x.is_string() ? x.get<std::string>() : x.dump());
    } else {
      values.push_back(v.is_string() ? v.get<std::string>() : v.dump());
    }
    opt->clear();
    for (const auto& s : values) opt->add_result(s);
    opt->run_callback();
  }
}

fs::path bundled_demo(const fs::path& cache_dir) {
  // SPEC §5: fixed parameters, made once into the cache directory.
  const fs::path dir = cache_dir / "demo";  // the same place scripts/serve-demo.sh uses
  if (fs::is_regular_file(dir / demo::kManifestFile)) return dir;
  spdlog::info("making the bundled demo (768 nt, 2,000 frames, seed 1) in {}", dir.string());
  demo::DemoOptions o;
  o.nucleotides = 768;
  o.frames = 2000;
  o.seed = 1;
  demo::write_demo(dir, o);
  return dir;
}

int run_serve(ServeArgs& a) {
  try {
    if (!a.config_file.empty()) apply_config(a);
    spdlog::set_level(spdlog::level::from_str(a.log_level));
    const fs::path cache_dir = a.common.cache_dir.empty() ? trajectory::TrajectoryStore::user_cache_dir()
                                                          : fs::path(a.common.cache_dir);
    net::DatasetOptions dopt;
    dopt.cache_dir = a.common.cache_dir;
    // One budget for all datasets' background work; below the render and network threads in priority.
    dopt.budget = std::make_shared<parallel::ThreadBudget>(a.common.threads, parallel::kBackgroundNice);
    dopt.model = a.model;
    const auto palette = renderer::parse_palette(a.palette);
    if (!palette) throw std::runtime_error("--palette must be default or cvd, got '" + a.palette + "'");
    dopt.palette = *palette;
    dopt.allow_outside_paths = a.allow_outside_paths;
    std::vector<fs::path> dirs(a.datasets.begin(), a.datasets.end());
    if (dirs.empty()) dirs.push_back(bundled_demo(cache_dir));
    net::DatasetRegistry registry;
    for (const auto& d : dirs) registry.add(net::open_dataset(d, dopt));  // a bad one: failed, not fatal
    a.server.web_root = a.web_root.empty() ? fs::path(SYNOPSET_WEB_ROOT) : fs::path(a.web_root);
    net::RenderService render;
    registry.start_all();
    net::Server server(a.server, registry, render);
    server.catch_signals();  // a SIGTERM as soon as the port answers must stop it cleanly
    server.start();
    for (const auto& d : registry.all())
      std::cout << "synopset: serving dataset '" << d->id() << "' at http://" << a.server.host << ":"
                << server.port() << "/?dataset=" << d->id() << std::endl;
    server.run_until_signal();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "synopset serve: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_serve_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ServeArgs>();
  auto* cmd = app.add_subcommand(
      "serve", "Serve datasets (default: the bundled demo) to browsers over HTTP + WebSocket");
  a->cmd = cmd;
  cmd->add_option("datasets", a->datasets, "Dataset directories (dataset.json or files found by extension)");
  cmd->add_option("--host", a->server.host, "Address to listen on")->capture_default_str();
  cmd->add_option("--port", a->server.port, "Port (0 = any free port)")->capture_default_str();
  cmd->add_option("--config", a->config_file, "JSON file whose keys mirror the long flags; flags win");
  cmd->add_option("--web-root", a->web_root,
                  "Directory of the web client (default: the source tree's web-client/)");
  cmd->add_option("--allowed-origin", a->server.allowed_origins,
                  "Extra origin allowed to open WebSockets (repeatable; same origin always allowed)");
  cmd->add_option(
      "--cors-origin", a->server.cors_origins,
      "Origin whose pages may read the REST API, e.g. https://sim.oxdna.org for \"Open in oxView\" "
      "(repeatable; * = any)");
  cmd->add_option("--allowed-host", a->server.allowed_hosts,
                  "Extra host name clients may use to reach the server (repeatable; any port; "
                  "127.0.0.1, localhost, [::1] and a non-wildcard --host are always allowed)")
      ->envname("SYNOPSET_ALLOWED_HOST")
      ->delimiter(',');
  cmd->add_option("--max-connections", a->server.max_connections,
                  "Open connections at a time (HTTP and WebSocket); more are closed at once")
      ->capture_default_str();
  cmd->add_option("--max-sessions", a->server.max_sessions, "WebSocket sessions at a time")
      ->capture_default_str();
  cmd->add_option("--max-fps", a->server.max_frames_per_second, "Frames per second per stream at most")
      ->capture_default_str();
  cmd->add_option("--io-threads", a->server.io_threads, "Network threads")->capture_default_str();
  cmd->add_option("--video-dir", a->server.video_dir,
                  "Where video jobs' files go (a fresh directory under it, removed at exit; default: the "
                  "system temp directory)");
  cmd->add_option("--palette", a->palette,
                  "Status colours of sessions whose hello names none: default or cvd")
      ->check(CLI::IsMember({"default", "cvd"}))
      ->capture_default_str();
  cmd->add_option("--model", a->model, "oxdna2 or oxdna1 (default: dataset.json, input* files, else oxdna2)");
  cmd->add_flag("--allow-outside-paths", a->allow_outside_paths,
                "Let dataset.json paths point outside the dataset directory");
  cmd->add_option("--log-level", a->log_level, "trace|debug|info|warn|error")->capture_default_str();
  add_common_options(*cmd, a->common);
  cmd->callback([a, &exit_code] { exit_code = run_serve(*a); });
}

}  // namespace synopset::app
