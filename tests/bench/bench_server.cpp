// bench_server: delivered frames/s and command -> changed-frame latency per level with 1, 4 and 16
// clients on loopback (SPEC §6), against an in-process server with the real renderer. Prints BENCH lines.
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "../net/temp_dir.hpp"
#include "../net/ws_client.hpp"
#include "bench_compare.hpp"
#include "bench_util.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/server.hpp"

namespace fs = std::filesystem;
using namespace synopset;
using namespace std::chrono_literals;
namespace p = synopset::protocol;

namespace {

struct Args {
  fs::path data_dir, tmp_dir = "/tmp";
  bool quick = false;
  bool only_100k = false;     ///< `--only-100k`: only the 10^5-nt cases
  bool only_video = false;    ///< `--only-video`: only a viewer's frame rate while a video job runs
  bool only_compare = false;  ///< `--only-compare`: only two lockstep views against one and two views
  std::vector<int> levels;    ///< `--level N` (repeatable): only these levels of the 10^5-nt cases
  int width = 1280, height = 720;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (s == "--data-dir")
      a.data_dir = value();
    else if (s == "--tmp-dir")
      a.tmp_dir = value();
    else if (s == "--quick")
      a.quick = true;
    else if (s == "--only-100k")
      a.only_100k = true;
    else if (s == "--only-video")
      a.only_video = true;
    else if (s == "--only-compare")
      a.only_compare = true;
    else if (s == "--level")
      a.levels.push_back(std::stoi(value()));
    else if (s == "--size") {
      const auto v = value();
      std::sscanf(v.c_str(), "%dx%d", &a.width, &a.height);
    }
  }
  return a;
}

/// Plays for `seconds` at a speed where every render shows a new frame; returns frames delivered per
/// second summed over clients (each client reads and acks in its own thread).
double delivered_fps(std::vector<std::unique_ptr<testing::WsClient>>& clients, double seconds) {
  double total = 0;
  for (double fps : bench::per_client_fps(clients, seconds)) total += fps;
  return total;
}

/// Command -> first frame showing its result, on client 0 while the others idle; milliseconds. Seek k
/// (counted from `first`) goes to frame (37 k + 11) mod frames.
std::vector<double> latencies(testing::WsClient& c, int n, std::uint32_t frames, int first = 0) {
  std::vector<double> out;
  for (int k = first; k < first + n; ++k) {
    const std::uint32_t target = (37u * static_cast<std::uint32_t>(k) + 11u) % frames;
    const double t0 = bench::now_s();
    c.send(p::Seek{target});
    for (;;) {
      auto h = c.next_frame(30s);
      if (!h) return out;
      if (h->frame == target) break;
    }
    out.push_back(1000.0 * (bench::now_s() - t0));
  }
  return out;
}

fs::path dataset_dir(const Args& a, std::unique_ptr<testing::TempDir>& tmp) {
  if (!a.data_dir.empty() && fs::is_regular_file(a.data_dir / "demo-768" / "dataset.json"))
    return a.data_dir / "demo-768";
  tmp = std::make_unique<testing::TempDir>();
  demo::DemoOptions o;
  o.nucleotides = 768;
  o.frames = 2000;
  demo::write_demo(tmp->path() / "demo-768", o);
  return tmp->path() / "demo-768";
}

/// One dataset served in-process on a free loopback port, with its index and SynopBond table ready
/// (analysis stays off the measured path).
struct Served {
  net::DatasetRegistry registry;
  std::shared_ptr<net::Dataset> dataset;
  std::unique_ptr<net::Server> server;

  Served(const fs::path& dir, const net::DatasetOptions& dopt, net::RenderService& render,
         net::ServerConfig cfg = {}) {
    dataset = std::make_shared<net::Dataset>(net::discover_dataset(dir), dopt);
    registry.add(dataset);
    registry.start_all();
    if (!dataset->wait_ready(300s))
      throw std::runtime_error(dir.string() + " did not load: " + dataset->progress().error);
    dataset->table()->wait(300s);
    cfg.port = 0;
    server = std::make_unique<net::Server>(cfg, registry, render);
    server->start();
  }
};

/// Seek -> changed frame at level 1, one client, first with the analysis done, then while a cold SynopBond
/// pass over the same trajectory keeps the background budget busy (a fresh, uncached table on the
/// dataset's budget, made again whenever one completes, so every seek meets one computing).
void seek_during_bonds(const Args& a, Served& s, const net::DatasetOptions& dopt) {
  const auto& d = s.dataset;
  const auto frames = static_cast<std::uint32_t>(d->frame_count());
  const int seeks = a.quick ? 5 : 20;
  testing::WsClient c(s.server->port(), "/ws?dataset=" + d->id());
  c.send(p::Hello{a.width, a.height, 80, std::nullopt});
  c.next_frame(60s);
  const auto idle = bench::stats_of(latencies(c, seeks, frames));
  analysis::BondTableOptions bo;
  bo.settings = d->settings();
  bo.use_cache = false;
  bo.budget = dopt.budget;
  std::unique_ptr<analysis::SynopBondTable> table;
  std::vector<double> busy;
  std::size_t passes = 0;
  while (static_cast<int>(busy.size()) < seeks) {
    if (!table || table->complete()) {
      table = std::make_unique<analysis::SynopBondTable>(*d->store(), d->topology(), d->design(), bo);
      table->start();
      ++passes;
    }
    const auto one =
        latencies(c, 1, frames, seeks + static_cast<int>(busy.size()) + static_cast<int>(passes));
    if (one.empty()) throw std::runtime_error("no frame after a seek during the SynopBond pass");
    if (!table->complete()) busy.push_back(one.front());  // only seeks answered while it computed count
  }
  table.reset();
  const auto during = bench::stats_of(busy);
  bench::Figure f;
  f.figure = "net_seek_during_bonds_L1";
  f.value = during.median;
  f.unit = "ms";
  f.goal = "<= 2 x idle (" + bench::json_number(2 * idle.median) + " ms)";
  f.stats = during;
  f.note = "seek -> changed frame while a cold SynopBond pass runs on the background budget (" +
           std::to_string(dopt.budget->threads()) + " workers, nice " +
           std::to_string(parallel::kBackgroundNice) + ", " + std::to_string(passes) + " passes of " +
           std::to_string(frames) + " frames); idle median " + bench::json_number(idle.median) +
           " ms, ratio " + bench::json_number(during.median / idle.median);
  bench::print_figure(f);
  std::fprintf(stderr, "seek during a cold SynopBond pass: median %.1f ms (idle %.1f ms, %zu passes)\n",
               during.median, idle.median, passes);
}

/// A playing viewer's delivered frames/s without and with a server video job rendering (issue 23):
/// interleaved A B A B ... rounds of `seconds` each; a fresh job is started for every B round and
/// cancelled after it. The job renders at the viewer's size at the level the viewer plays.
void viewer_fps_during_video(const Args& a, Served& s) {
  const auto& d = s.dataset;
  const int level = 4;
  const std::string tour =
      "{\"width\": " + std::to_string(a.width) + ", \"height\": " + std::to_string(a.height) +
      ", \"fps\": 30, \"segments\": [{\"from\": 0, \"to\": " + std::to_string(d->frame_count()) +
      ", \"speed\": 30, \"level\": 4}]}";
  const double seconds = a.quick ? 3.0 : 6.0;
  const int rounds = a.quick ? 2 : 3;
  std::vector<std::unique_ptr<testing::WsClient>> viewer;
  viewer.push_back(std::make_unique<testing::WsClient>(s.server->port(), "/ws?dataset=" + d->id()));
  viewer[0]->send(p::Hello{a.width, a.height, 80, std::nullopt});
  viewer[0]->send(p::Level{static_cast<double>(level), 0.0, p::Easing::linear});
  while (auto h = viewer[0]->next_frame(60s))
    if (h->level_milli == static_cast<std::uint32_t>(level * 1000)) break;
  std::vector<double> idle, busy, job_fps;
  for (int r = 0; r < rounds; ++r) {
    idle.push_back(delivered_fps(viewer, seconds));
    const auto created = testing::http_request(s.server->port(), testing::http::verb::post,
                                               "/api/datasets/" + d->id() + "/videos", tour);
    if (created.status != 202) throw std::runtime_error("video job refused: " + created.body);
    const std::string job = nlohmann::json::parse(created.body).at("job");
    const auto done_of = [&] {
      const auto r = testing::http_get(s.server->port(), "/api/videos/" + job);
      return nlohmann::json::parse(r.body).at("done").get<double>();
    };
    std::this_thread::sleep_for(500ms);  // the job is under way
    const double before = done_of();
    const double t0 = bench::now_s();
    busy.push_back(delivered_fps(viewer, seconds));
    job_fps.push_back((done_of() - before) / (bench::now_s() - t0));
    testing::http_request(s.server->port(), testing::http::verb::delete_, "/api/videos/" + job);
    std::this_thread::sleep_for(500ms);
  }
  idle.push_back(delivered_fps(viewer, seconds));
  const auto i = bench::stats_of(idle), b = bench::stats_of(busy), j = bench::stats_of(job_fps);
  const std::string size = std::to_string(a.width) + "x" + std::to_string(a.height);
  bench::Figure f;
  f.figure = "net_viewer_fps_during_video_L4";
  f.value = b.median;
  f.unit = "frames/s";
  f.goal = ">= 0.8 x without a job (" + bench::json_number(0.8 * i.median) + " frames/s)";
  f.baseline = "the same viewer without a video job";
  f.baseline_ratio = b.median / i.median;
  f.stats = b;
  f.note = "one viewer playing at level 4, " + size + ", while a " + size +
           " video job renders at background priority (its own rate meanwhile: median " +
           bench::json_number(j.median) + " video frames/s); without a job: median " +
           bench::json_number(i.median) + " frames/s (" + bench::json_number(i.min) + "-" +
           bench::json_number(i.max) + ")";
  bench::print_figure(f);
  std::fprintf(
      stderr,
      "viewer during a video job: %.1f frames/s (%.1f-%.1f) vs %.1f without (%.1f-%.1f): ratio %.2f; "
      "the job meanwhile %.2f video frames/s\n",
      b.median, b.min, b.max, i.median, i.min, i.max, b.median / i.median, j.median);
}

/// Distinct frames per second while playing [0, frames) at `speed` frames/s: the intervals between the
/// first and the last changed frame over the time between them, to the last frame or `limit_s` (= speed
/// when the server keeps up; the wait for the first frame after Play does not count).
double distinct_fps(testing::WsClient& c, std::uint32_t frames, double speed, double limit_s) {
  c.send(p::Seek{0});
  while (auto h = c.next_frame(60s))
    if (h->frame == 0) break;
  c.send(p::Speed{speed});
  const double t0 = bench::now_s();
  c.send(p::Play{});
  std::set<std::uint32_t> seen;
  double t_first = 0.0, t_last = 0.0;
  while (bench::now_s() - t0 < limit_s) {
    auto h = c.next_frame(5s);
    if (!h) break;
    if (h->frame != 0 && seen.insert(h->frame).second) {
      t_last = bench::now_s();
      if (seen.size() == 1) t_first = t_last;
    }
    if (h->frame + 1 >= frames) break;
  }
  c.send(p::Pause{});
  while (c.next_frame(300ms)) {
  }
  return seen.size() > 1 && t_last > t_first ? static_cast<double>(seen.size() - 1) / (t_last - t_first)
                                             : 0.0;
}

/// Milliseconds for one REST image of frame `frame` at `level` (JPEG, the default full quality); median
/// of `n`.
bench::Stats rest_image_ms(unsigned short port, const std::string& id, std::uint32_t frame, int level,
                           const Args& a, int n) {
  std::vector<double> ms;
  for (int k = 0; k < n; ++k) {
    const double t0 = bench::now_s();
    const auto r = testing::http_get(port, "/api/datasets/" + id + "/frames/" + std::to_string(frame + k) +
                                               "/image?level=" + std::to_string(level) +
                                               "&width=" + std::to_string(a.width) +
                                               "&height=" + std::to_string(a.height));
    if (r.status != 200) throw std::runtime_error("REST image answered " + std::to_string(r.status));
    ms.push_back(1000.0 * (bench::now_s() - t0));
  }
  return bench::stats_of(ms);
}

/// The server's own path at 10^5 nt (issue 20 item 3), one client, every level: distinct frames/s
/// delivered while playing, seek -> changed frame, and a REST image. Compare with bench_levels'
/// `L*_100000nt` figures at the same size (the renderer alone).
// Asked a little faster than the goal (>= 5 frames/s): a server that keeps up delivers about this many;
// one that cannot skips frames, as a viewer would see.
constexpr double kAskedFps = 6.0;

void large_levels(const Args& a, const net::DatasetOptions& dopt, net::RenderService& render) {
  net::ServerConfig cfg;
  cfg.max_frames_per_second = 1000.0;
  Served s(a.data_dir / "demo-100k", dopt, render, cfg);
  const auto frames = static_cast<std::uint32_t>(s.dataset->frame_count());
  testing::WsClient c(s.server->port(), "/ws?dataset=" + s.dataset->id());
  c.send(p::Hello{a.width, a.height, 80, std::nullopt});
  const std::string size = std::to_string(a.width) + "x" + std::to_string(a.height);
  std::vector<int> levels = a.quick ? std::vector<int>{1, 5} : std::vector<int>{1, 2, 3, 4, 5, 6, 7};
  if (!a.levels.empty()) levels = a.levels;
  for (int level : levels) {
    c.send(p::Level{static_cast<double>(level), 0.0, p::Easing::linear});
    while (auto h = c.next_frame(120s))
      if (h->level_milli == static_cast<std::uint32_t>(level * 1000)) break;
    const std::string tag = "L" + std::to_string(level) + "_100k";
    bench::Figure f;
    f.figure = "net_distinct_fps_" + tag;
    f.value = distinct_fps(c, frames, kAskedFps, a.quick ? 6.0 : 10.0);
    f.unit = "frames/s";
    f.goal = level <= 5 ? ">= 5 frames/s interactive (10^5 nt)" : "";
    f.note = "one client, asked to play at " + std::to_string(int(kAskedFps)) + " frames/s over " +
             std::to_string(frames) + " frames, " + size + ", interactive preset while playing";
    bench::print_figure(f);
    const auto lat = bench::stats_of(latencies(c, a.quick ? 3 : 6, frames));
    bench::Figure l;
    l.figure = "net_command_latency_" + tag;
    l.value = lat.median;
    l.unit = "ms";
    l.stats = lat;
    l.note = "seek -> first frame showing it, one client, " + size;
    bench::print_figure(l);
    const auto rest = rest_image_ms(s.server->port(), s.dataset->id(), 1, level, a, a.quick ? 2 : 4);
    bench::Figure r;
    r.figure = "net_rest_image_ms_" + tag;
    r.value = rest.median;
    r.unit = "ms";
    r.stats = rest;
    r.note = "GET /frames/{n}/image JPEG, full quality, " + size + ", distinct frames";
    bench::print_figure(r);
    std::fprintf(stderr, "10^5 nt level %d: %.1f distinct frames/s, seek %.0f ms, REST image %.0f ms\n",
                 level, f.value, lat.median, rest.median);
  }
  s.server->stop("benchmark done");
}

/// Serves the largest generated dataset (10^5 nt) and plays it through at level 1 with one client:
/// the process's resident memory while serving, against the trajectory's size on disk.
void serving_rss(const Args& a, const net::DatasetOptions& dopt, net::RenderService& render) {
  const fs::path dir = a.data_dir / "demo-100k";
  Served s(dir, dopt, render);
  const auto& dataset = s.dataset;
  testing::WsClient c(s.server->port(), "/ws?dataset=" + dataset->id());
  c.send(p::Hello{a.width, a.height, 80, std::nullopt});
  c.send(p::Speed{50.0});
  c.send(p::Play{});
  const double t_end = bench::now_s() + (a.quick ? 5.0 : 15.0);
  std::uint32_t last = 0;
  while (bench::now_s() < t_end)
    if (auto h = c.next_frame(30s)) last = std::max(last, h->frame);
  s.server->stop("benchmark done");
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) bytes += e.file_size();
  bench::Figure f;
  f.figure = "net_serving_rss_anon";
  f.value = bench::proc_status_mb("RssAnon");
  f.unit = "MB";
  f.goal = "bounded: not growing with trajectory size";
  f.note = "whole bench process (renderer included) after playing " + std::to_string(last + 1) +
           " frames of " + std::to_string(dataset->frame_count()) + " (10^5 nt, dataset " +
           bench::json_number(static_cast<double>(bytes) / 1e6) + " MB on disk), peak VmHWM " +
           bench::json_number(bench::proc_status_mb("VmHWM")) + " MB";
  bench::print_figure(f);
  std::fprintf(stderr, "serving 10^5 nt: RssAnon %.0f MB\n", f.value);
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  std::unique_ptr<testing::TempDir> tmp;
  testing::TempDir cache;
  try {
    const double calib0 = bench::calibration_ms();
    net::DatasetOptions dopt;
    dopt.cache_dir = cache.path();
    dopt.budget = std::make_shared<parallel::ThreadBudget>(0, parallel::kBackgroundNice);  // as `serve`
    net::RenderService render;
    std::fprintf(stderr, "renderer: %s\n", render.wait_started().c_str());
    if (a.only_100k) {
      large_levels(a, dopt, render);
      return 0;
    }
    if (a.only_compare) {
      bench::compare_views({a.quick, a.width, a.height, a.levels.empty() ? 4 : a.levels.front()}, dopt,
                           render);
      return 0;
    }
    net::ServerConfig cfg;
    cfg.max_frames_per_second = 1000.0;  // measure the pipeline, not the cap
    Served served(dataset_dir(a, tmp), dopt, render, cfg);
    if (a.only_video) {
      viewer_fps_during_video(a, served);
      return 0;
    }
    const auto& dataset = served.dataset;
    net::Server& server = *served.server;
    const std::string target = "/ws?dataset=" + dataset->id();
    const auto frames = static_cast<std::uint32_t>(dataset->frame_count());
    const std::vector<int> levels =
        a.quick ? std::vector<int>{1, 4, 6} : std::vector<int>{1, 2, 3, 4, 5, 6, 7};
    const double seconds = a.quick ? 2.0 : 3.0;
    const int seeks = a.quick ? 5 : 10;
    for (int level : levels)
      for (int n : {1, 4, 16}) {
        std::vector<std::unique_ptr<testing::WsClient>> clients;
        for (int i = 0; i < n; ++i) {
          clients.push_back(std::make_unique<testing::WsClient>(server.port(), target));
          clients.back()->send(p::Hello{a.width, a.height, 80, std::nullopt});
          clients.back()->send(p::Level{static_cast<double>(level), 0.0, p::Easing::linear});
        }
        for (auto& c : clients)
          while (auto h = c->next_frame(60s))
            if (h->level_milli == static_cast<std::uint32_t>(level * 1000)) break;
        const double fps = delivered_fps(clients, seconds);
        const auto lat = bench::stats_of(latencies(*clients[0], seeks, frames));
        const std::string tag = "L" + std::to_string(level) + "_c" + std::to_string(n);
        const std::string size = std::to_string(a.width) + "x" + std::to_string(a.height);
        bench::Figure f;
        f.figure = "net_delivered_fps_" + tag;
        f.value = fps;
        f.unit = "frames/s";
        f.goal = n == 1 ? ">= 20 frames/s end to end (llvmpipe, 1280x720, 768 nt)" : "";
        f.note = "sum over " + std::to_string(n) + " clients, " + size + ", loopback, ack per frame, " +
                 render.wait_started();
        bench::print_figure(f);
        bench::Figure l;
        l.figure = "net_command_latency_" + tag;
        l.value = lat.median;
        l.unit = "ms";
        l.goal = "< 100 ms on loopback";
        l.stats = lat;
        l.note = "seek -> first frame showing it, p99 " + bench::json_number(lat.p99) + " ms, " + size;
        bench::print_figure(l);
        std::fprintf(stderr,
                     "level %d, %2d clients: %.1f frames/s delivered, latency median %.1f ms (p99 %.1f)\n",
                     level, n, fps, lat.median, lat.p99);
      }
    seek_during_bonds(a, served, dopt);
    viewer_fps_during_video(a, served);
    server.stop("benchmark done");
    bench::compare_views({a.quick, a.width, a.height, 4}, dopt, render);
    if (!a.data_dir.empty() && fs::is_regular_file(a.data_dir / "demo-100k" / "dataset.json")) {
      // RSS first: large_levels renders 10^5 nt at levels 6 and 7, whose freed buffers stay in malloc's
      // arenas and would be counted as serving memory.
      serving_rss(a, dopt, render);
      large_levels(a, dopt, render);
    }
    const double calib1 = bench::calibration_ms();
    bench::Figure c;
    c.figure = "net_calibration_ms";
    c.value = 0.5 * (calib0 + calib1);
    c.unit = "ms";
    c.note =
        "fixed 2-thread loop before " + bench::json_number(calib0) + " / after " + bench::json_number(calib1);
    bench::print_figure(c);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_server: %s\n", e.what());
    return 1;
  }
}
