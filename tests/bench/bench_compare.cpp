// bench_server --only-compare (issue 25): delivered frames/s of each of two views of a comparison in
// lockstep, against one view alone and two independent views of the same two runs, interleaved.
#include "bench_compare.hpp"

#include <atomic>
#include <cstdio>
#include <thread>

#include "../net/temp_dir.hpp"
#include "../net/ws_client.hpp"
#include "bench_util.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/server.hpp"

namespace synopset::bench {
namespace {

namespace p = synopset::protocol;
using namespace std::chrono_literals;
using Clients = std::vector<std::unique_ptr<testing::WsClient>>;

/// A client on `dataset` at `level` (its first frame there read), joined to comparison `compare` when given.
std::unique_ptr<testing::WsClient> viewer(unsigned short port, const std::string& dataset, int width,
                                          int height, int level, std::optional<p::CompareJoin> compare) {
  std::string target = "/ws?dataset=" + dataset;
  if (compare) target += "&session=" + compare->name + "-" + std::to_string(compare->index);
  auto c = std::make_unique<testing::WsClient>(port, target);
  p::Hello h{width, height, 80, std::nullopt};
  h.compare = compare;
  c->send(h);
  if (!compare || compare->index == 0) c->send(p::Level{static_cast<double>(level), 0.0, p::Easing::linear});
  while (auto f = c->next_frame(60s))
    if (f->level_milli == static_cast<std::uint32_t>(level * 1000)) break;
  return c;
}

void print(const std::string& figure, const Stats& s, const std::string& goal, const std::string& baseline,
           double ratio, const std::string& note) {
  Figure f;
  f.figure = figure;
  f.value = s.median;
  f.unit = "frames/s";
  f.goal = goal;
  f.baseline = baseline;
  f.baseline_ratio = ratio;
  f.stats = s;
  f.note = note;
  print_figure(f);
}

}  // namespace

std::vector<double> per_client_fps(Clients& clients, double seconds) {
  for (auto& c : clients) {
    c->send(p::Speed{500.0});
    c->send(p::Play{});
  }
  std::atomic<bool> stop{false};
  std::vector<std::size_t> counts(clients.size(), 0);
  std::vector<std::thread> readers;
  for (std::size_t i = 0; i < clients.size(); ++i)
    readers.emplace_back([&, i] {
      while (!stop)
        if (clients[i]->next_frame(2s)) ++counts[i];
    });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  stop = true;
  for (auto& t : readers) t.join();
  for (auto& c : clients) c->send(p::Pause{});
  for (auto& c : clients)
    while (c->next_frame(300ms)) {
    }
  std::vector<double> fps;
  for (auto n : counts) fps.push_back(static_cast<double>(n) / seconds);
  return fps;
}

void compare_views(const CompareArgs& a, const net::DatasetOptions& dopt, net::RenderService& render) {
  testing::TempDir tmp;
  net::DatasetRegistry registry;
  for (const std::uint64_t seed : {1u, 2u}) {
    demo::DemoOptions o;
    o.nucleotides = 768;
    o.frames = 2000;
    o.seed = seed;
    const auto dir = tmp.path() / ("run" + std::to_string(seed));
    demo::write_demo(dir, o);
    registry.add(std::make_shared<net::Dataset>(net::discover_dataset(dir), dopt));
  }
  registry.start_all();
  for (const auto& d : registry.all()) {
    if (!d->wait_ready(300s)) throw std::runtime_error(d->id() + " did not load");
    d->table()->wait(300s);
  }
  net::ServerConfig cfg;
  cfg.port = 0;
  cfg.max_frames_per_second = 1000.0;  // measure the pipeline, not the cap
  net::Server server(cfg, registry, render);
  server.start();
  const std::vector<std::string> ids{registry.all()[0]->id(), registry.all()[1]->id()};
  const double seconds = a.quick ? 3.0 : 5.0;
  const int rounds = a.quick ? 2 : 3;
  std::vector<double> one, pair0, pair1, lock0, lock1;
  for (int r = 0; r < rounds; ++r) {
    Clients single;
    single.push_back(viewer(server.port(), ids[0], a.width, a.height, a.level, std::nullopt));
    one.push_back(per_client_fps(single, seconds)[0]);
    single.clear();
    Clients pair;
    for (const auto& id : ids)
      pair.push_back(viewer(server.port(), id, a.width, a.height, a.level, std::nullopt));
    const auto fp = per_client_fps(pair, seconds);
    pair0.push_back(fp[0]);
    pair1.push_back(fp[1]);
    pair.clear();
    Clients lock;
    const std::string name = "bench" + std::to_string(r);
    for (int k = 0; k < 2; ++k)
      lock.push_back(viewer(server.port(), ids[static_cast<std::size_t>(k)], a.width, a.height, a.level,
                            p::CompareJoin{name, ids, k, std::nullopt}));
    const auto fl = per_client_fps(lock, seconds);
    lock0.push_back(fl[0]);
    lock1.push_back(fl[1]);
  }
  server.stop("benchmark done");
  const auto o = stats_of(one), p0 = stats_of(pair0), p1 = stats_of(pair1), l0 = stats_of(lock0),
             l1 = stats_of(lock1);
  const std::string setting = std::to_string(a.width) + "x" + std::to_string(a.height) + ", level " +
                              std::to_string(a.level) + ", 768 nt, loopback, ack per frame, " +
                              render.wait_started();
  std::vector<double> pair_sums, lock_sums;
  for (int r = 0; r < rounds; ++r) {
    pair_sums.push_back(pair0[r] + pair1[r]);
    lock_sums.push_back(lock0[r] + lock1[r]);
  }
  const auto ps = stats_of(pair_sums), ls = stats_of(lock_sums);
  const double pair_sum = ps.median, lock_sum = ls.median;
  print("net_compare_view0_fps", l0, "", "view 0 of two independent views", l0.median / p0.median,
        "lockstep master view, " + setting);
  print("net_compare_view1_fps", l1, "", "view 1 of two independent views", l1.median / p1.median,
        "lockstep follower view, " + setting);
  print("net_compare_views_sum_fps", ls,
        ">= 0.9 x two independent views (" + json_number(0.9 * pair_sum) + " frames/s)",
        "two independent views", lock_sum / pair_sum,
        "two lockstep views, sum; one view alone " + json_number(o.median) + " frames/s (" +
            json_number(o.min) + "-" + json_number(o.max) + "), two independent views " +
            json_number(p0.median) + " + " + json_number(p1.median));
  std::fprintf(
      stderr,
      "compare: one view %.1f frames/s; two independent views %.1f + %.1f; two lockstep views %.1f + %.1f "
      "(ratio to independent %.2f)\n",
      o.median, p0.median, p1.median, l0.median, l1.median, lock_sum / pair_sum);
}

}  // namespace synopset::bench
