#include "synopset/net/render_service.hpp"

#include <malloc.h>

#include <chrono>
#include <fstream>

#include <spdlog/spdlog.h>

namespace synopset::net {

RenderService::RenderService(renderer::RendererOptions options)
    : options_(options), thread_([this] { run(); }) {}

RenderService::~RenderService() {
  cancel_waiting();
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

void RenderService::post_background(Job job) {
  {
    std::lock_guard lock(mutex_);
    background_.push_back(std::move(job));
  }
  cv_.notify_all();
}

bool RenderService::try_post_image(const std::string& owner, Job job) {
  {
    std::lock_guard lock(mutex_);
    auto& mine = per_owner_[owner];
    if (images_.size() >= kMaxWaitingImages || mine >= kMaxImagesPerOwner) {
      if (mine == 0) per_owner_.erase(owner);
      return false;  // `job` is destroyed after the lock is released
    }
    ++mine;
    images_.push_back({owner, std::move(job)});
  }
  cv_.notify_all();
  return true;
}

std::size_t RenderService::cancel_waiting() {
  std::deque<Job> jobs;
  std::deque<ImageJob> images;
  std::deque<Job> background;
  {
    std::lock_guard lock(mutex_);
    jobs.swap(jobs_);
    images.swap(images_);
    background.swap(background_);
    for (const auto& i : images)
      if (--per_owner_[i.owner] == 0) per_owner_.erase(i.owner);
  }
  cv_.notify_all();
  // Destroyed here, outside the lock: what they captured may post or lock elsewhere.
  return jobs.size() + images.size() + background.size();
}

std::string RenderService::wait_started() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return started_; });
  return description_;
}

std::size_t RenderService::queued() const {
  std::lock_guard lock(mutex_);
  return jobs_.size() + images_.size() + background_.size();
}

void RenderService::drain() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [this] { return jobs_.empty() && images_.empty() && background_.empty() && !busy_; });
}

bool RenderService::next(Job& job, std::string& owner, Kind& kind) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (!jobs_.empty()) {
      job = std::move(jobs_.front());
      jobs_.pop_front();
      kind = Kind::stream;
      break;
    }
    if (!images_.empty()) {
      job = std::move(images_.front().job);
      owner = std::move(images_.front().owner);
      images_.pop_front();
      kind = Kind::image;
      break;
    }
    if (!background_.empty() && std::chrono::steady_clock::now() >= background_not_before_) {
      job = std::move(background_.front());
      background_.pop_front();
      kind = Kind::background;
      break;
    }
    if (stopping_ && background_.empty()) return false;
    if (background_.empty())
      cv_.wait(lock);
    else
      cv_.wait_until(lock, background_not_before_);
  }
  busy_ = true;
  return true;
}

void RenderService::note_ran(Kind kind, std::chrono::steady_clock::time_point start) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  if (kind == Kind::stream) last_stream_frame_ = now;
  if (kind != Kind::background) return;
  // Streams active (a frame waits, or one ran shortly before this job began: a video frame may take
  // longer than kStreamActive): the thread is theirs but for kBackgroundShare; idle: back to back.
  const bool streaming = !jobs_.empty() || start - last_stream_frame_ < kStreamActive;
  const auto took = now - start;
  background_not_before_ = streaming ? now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 took * (1.0 / kBackgroundShare - 1.0))
                                     : now;
}

void RenderService::finish_image(const std::string& owner, RenderContext& ctx) {
  std::lock_guard lock(mutex_);
  if (--per_owner_[owner] == 0) per_owner_.erase(owner);
  if (ctx.image && std::int64_t{ctx.image->width} * ctx.image->height > kReleaseAbovePixels)
    oversized_ = true;
}

void RenderService::release_if_idle(RenderContext& ctx) {
  {
    std::lock_guard lock(mutex_);
    if (!oversized_ || !jobs_.empty() || !images_.empty()) return;
    oversized_ = false;
  }
  // Mesa keeps per-size state of its own beyond our targets (freeing those gave back 40 of 280 MB
  // after a 3840x2160 image): only a new renderer, GL context included, returns it all.
  const auto t0 = std::chrono::steady_clock::now();
  *ctx.image = renderer::Image();
  ctx.renderer = nullptr;
  renderer_.reset();
  malloc_trim(0);
  start_renderer(ctx);
  spdlog::debug("render thread: renderer made anew after a large image ({:.0f} ms)",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

void RenderService::start_renderer(RenderContext& ctx) {
  try {
    renderer_ = renderer::Renderer::create(options_);
    ctx.renderer = renderer_.get();
    ctx.error.clear();
  } catch (const std::exception& e) {
    ctx.error = std::string("renderer unavailable: ") + e.what();
    spdlog::error("{}", ctx.error);
  }
}

void RenderService::run() {
  std::unique_ptr<renderer::JpegEncoder> jpeg;
  renderer::Image image;
  RenderContext ctx;
  try {
    jpeg = std::make_unique<renderer::JpegEncoder>();
    ctx.jpeg = jpeg.get();
    ctx.image = &image;
  } catch (const std::exception& e) {
    ctx.error = std::string("JPEG encoder unavailable: ") + e.what();
  }
  if (ctx.jpeg) start_renderer(ctx);
  {
    std::lock_guard lock(mutex_);
    started_ = true;
    description_ = renderer_ ? renderer_->description() : ctx.error;
  }
  cv_.notify_all();
  if (renderer_) spdlog::info("render thread: {}", description_);
  Job job;
  std::string owner;
  Kind kind = Kind::stream;
  while (next(job, owner, kind)) {
    const auto start = std::chrono::steady_clock::now();
    try {
      job(ctx);
    } catch (const std::exception& e) {
      spdlog::error("render job failed: {}", e.what());
    }
    note_ran(kind, start);
    job = nullptr;  // release what the job captured before reporting idle
    if (!owner.empty()) finish_image(owner, ctx);
    owner.clear();
    release_if_idle(ctx);
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    cv_.notify_all();
  }
  // The GL context dies on the thread that made it.
  renderer_.reset();
}

}  // namespace synopset::net
