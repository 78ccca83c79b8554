#include "synopset/net/render_service.hpp"

#include <spdlog/spdlog.h>

namespace synopset::net {

RenderService::RenderService(renderer::RendererOptions options)
    : thread_([this, options] { run(options); }) {}

RenderService::~RenderService() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void RenderService::post(Job job) {
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  cv_.notify_all();
}

std::string RenderService::wait_started() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return started_; });
  return description_;
}

std::size_t RenderService::queued() const {
  std::lock_guard lock(mutex_);
  return jobs_.size();
}

void RenderService::drain() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return jobs_.empty() && !busy_; });
}

void RenderService::run(renderer::RendererOptions options) {
  std::unique_ptr<renderer::Renderer> r;
  std::unique_ptr<renderer::JpegEncoder> jpeg;
  renderer::Image image;
  RenderContext ctx;
  try {
    jpeg = std::make_unique<renderer::JpegEncoder>();
    r = renderer::Renderer::create(options);
    ctx.renderer = r.get();
    ctx.jpeg = jpeg.get();
    ctx.image = &image;
  } catch (const std::exception& e) {
    ctx.error = std::string("renderer unavailable: ") + e.what();
    spdlog::error("{}", ctx.error);
  }
  {
    std::lock_guard lock(mutex_);
    started_ = true;
    description_ = r ? r->description() : ctx.error;
  }
  cv_.notify_all();
  if (r) spdlog::info("render thread: {}", description_);
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) break;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      busy_ = true;
    }
    try {
      job(ctx);
    } catch (const std::exception& e) {
      spdlog::error("render job failed: {}", e.what());
    }
    job = nullptr;  // release what the job captured before reporting idle
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    cv_.notify_all();
  }
  // The GL context dies on the thread that made it.
  r.reset();
}

}  // namespace synopset::net
