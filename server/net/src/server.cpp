#include "synopset/net/server.hpp"

#include <condition_variable>
#include <thread>

#include <spdlog/spdlog.h>

#include "beast.hpp"
#include "http_session.hpp"
#include "shared_state.hpp"

namespace synopset::net {

struct Server::Impl {
  ServerConfig config;
  DatasetRegistry& datasets;
  RenderService& render;
  asio::io_context ioc;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::shared_ptr<SharedState> state;
  std::shared_ptr<Listener> listener;
  std::vector<std::thread> threads;
  std::thread refresher;
  std::unique_ptr<asio::steady_timer> tick_timer;
  asio::io_context signals_ioc;
  std::optional<asio::signal_set> signals;
  std::mutex mutex;
  std::condition_variable cv;
  bool running = false;
  bool stopped = false;

  Impl(ServerConfig c, DatasetRegistry& d, RenderService& r) : config(std::move(c)), datasets(d), render(r) {}

  void do_tick() {
    tick_timer->expires_after(config.progress_interval);
    tick_timer->async_wait([this](beast::error_code ec) {
      if (ec) return;
      for (auto& s : state->streams()) s->tick();
      state->videos().expire();
      do_tick();
    });
  }

  void refresh_loop() {
    std::unique_lock lock(mutex);
    while (!stopped) {
      cv.wait_for(lock, config.refresh_interval, [this] { return stopped; });
      if (stopped) break;
      lock.unlock();
      for (const auto& d : datasets.all()) {
        try {
          if (const auto n = d->refresh()) spdlog::info("dataset {}: {} new frames", d->id(), n);
        } catch (const std::exception& e) {
          spdlog::warn("dataset {}: refresh: {}", d->id(), e.what());
        }
      }
      lock.lock();
    }
  }
};

Server::Server(ServerConfig config, DatasetRegistry& datasets, RenderService& render)
    : impl_(std::make_unique<Impl>(std::move(config), datasets, render)) {}

Server::~Server() {
  stop();
}

Metrics& Server::metrics() {
  return impl_->state->metrics();
}

void Server::start() {
  auto& m = *impl_;
  m.state = std::make_shared<SharedState>(m.config, m.datasets, m.render, m.ioc.get_executor());
  beast::error_code ec;
  const auto address = asio::ip::make_address(m.config.host, ec);
  if (ec) throw std::runtime_error("bad --host '" + m.config.host + "': " + ec.message());
  m.listener = std::make_shared<Listener>(m.ioc, tcp::endpoint{address, m.config.port}, m.state);
  m.listener->run();
  m.work.emplace(m.ioc.get_executor());
  m.tick_timer = std::make_unique<asio::steady_timer>(m.ioc);
  m.do_tick();
  for (int i = 0; i < std::max(1, m.config.io_threads); ++i) m.threads.emplace_back([&m] { m.ioc.run(); });
  m.refresher = std::thread([&m] { m.refresh_loop(); });
  m.running = true;
  spdlog::info("serving on http://{}:{}", m.config.host, port());
}

unsigned short Server::port() const {
  return impl_->listener ? impl_->listener->port() : 0;
}

void Server::stop(const std::string& reason) {
  auto& m = *impl_;
  {
    std::lock_guard lock(m.mutex);
    if (!m.running || m.stopped) return;
    m.stopped = true;
  }
  m.cv.notify_all();
  spdlog::info("stopping: {}", reason);
  // Video jobs stop first, so that none queues its next frame; then queued images and frames are
  // dropped (their clients are going); the running render finishes.
  m.state->videos().stop();
  if (const auto dropped = m.render.cancel_waiting())
    spdlog::info("stopping: {} queued renders dropped", dropped);
  m.listener->stop();
  m.state->close_all(reason);
  asio::post(m.ioc, [&m] { m.tick_timer->cancel(); });
  // Give close handshakes a moment, then cut what is left (a client that was not reading would
  // otherwise wait for the end of a TCP connection nobody serves any more) and stop the loop.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  m.state->abort_all();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  m.work.reset();
  m.ioc.stop();
  for (auto& t : m.threads) t.join();
  m.threads.clear();
  // Render jobs post their results to our executors: let them finish before the io_context goes.
  m.render.drain();
  m.state->videos().stop_and_remove_files();
  m.state->drain_background();  // their answers are posted to our executors too
  if (m.refresher.joinable()) m.refresher.join();
}

void Server::catch_signals() {
  auto& m = *impl_;
  if (!m.signals) m.signals.emplace(m.signals_ioc, SIGINT, SIGTERM);
}

int Server::run_until_signal() {
  catch_signals();
  int caught = 0;
  impl_->signals->async_wait([&](beast::error_code, int sig) { caught = sig; });
  impl_->signals_ioc.run();
  stop(caught == SIGINT ? "server interrupted (SIGINT)" : "server terminated (SIGTERM)");
  return caught;
}

}  // namespace synopset::net
