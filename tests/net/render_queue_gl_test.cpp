// The render thread's queues (RenderService): stream frames, then one-off images, then background work
// (video frames), which yields most of the thread to streams while they play. Jobs here draw nothing:
// they record when they ran (the service still makes its llvmpipe context, hence the gl label).
#include <chrono>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "synopset/net/render_service.hpp"

using namespace synopset;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

struct Log {
  std::mutex mutex;
  std::vector<std::string> order;
  std::vector<Clock::time_point> starts, ends;
  net::RenderService::Job job(const std::string& name, std::chrono::milliseconds takes = 0ms) {
    return [this, name, takes](net::RenderContext&) {
      const auto start = Clock::now();
      std::this_thread::sleep_for(takes);
      std::lock_guard lock(mutex);
      order.push_back(name);
      starts.push_back(start);
      ends.push_back(Clock::now());
    };
  }
};

}  // namespace

TEST_CASE("background jobs run after waiting stream frames and images", "[net][render][gl]") {
  net::RenderService render;
  render.wait_started();
  Log log;
  std::promise<void> release;
  auto gate = release.get_future().share();
  render.post([gate](net::RenderContext&) { gate.wait(); });  // holds the thread while the queues fill
  render.post_background(log.job("background"));
  REQUIRE(render.try_post_image("c1", log.job("image")));
  render.post(log.job("stream"));
  release.set_value();
  render.drain();
  CHECK(log.order == std::vector<std::string>{"stream", "image", "background"});
}

TEST_CASE("while streams play, background work gets a tenth of the render thread", "[net][render][gl]") {
  net::RenderService render;
  render.wait_started();
  Log log;
  constexpr auto kTakes = 100ms;
  // Idle (no stream frame for a while): background jobs run back to back.
  render.post_background(log.job("idle 1", kTakes));
  render.post_background(log.job("idle 2", kTakes));
  render.drain();
  // A stream frame just ran: after a background job of 100 ms the next waits 9 x 100 ms.
  render.post(log.job("stream"));
  render.post_background(log.job("paced 1", kTakes));
  render.post_background(log.job("paced 2", kTakes));
  render.drain();
  REQUIRE(log.order == std::vector<std::string>{"idle 1", "idle 2", "stream", "paced 1", "paced 2"});
  const auto gap = [&](std::size_t i) { return log.starts[i] - log.ends[i - 1]; };
  const double share = net::RenderService::kBackgroundShare;
  const auto paced_wait = std::chrono::duration_cast<Clock::duration>(kTakes * (1.0 / share - 1.0));
  CHECK(gap(4) >= paced_wait);
  // Back to back means no such wait (generous: the machine may be busy).
  CHECK(gap(1) < paced_wait / 2);
}

TEST_CASE("a background job longer than kStreamActive after a stream frame is still paced",
          "[net][render][gl]") {
  net::RenderService render;
  render.wait_started();
  Log log;
  const auto takes =
      std::chrono::duration_cast<std::chrono::milliseconds>(net::RenderService::kStreamActive) + 50ms;
  render.post(log.job("stream"));
  render.post_background(log.job("long", takes));
  render.post_background(log.job("next"));
  render.drain();
  REQUIRE(log.order == std::vector<std::string>{"stream", "long", "next"});
  const double share = net::RenderService::kBackgroundShare;
  CHECK(log.starts[2] - log.ends[1] >=
        std::chrono::duration_cast<Clock::duration>(takes * (1.0 / share - 1.0)));
}
