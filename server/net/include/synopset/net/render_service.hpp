#pragma once
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "synopset/renderer/image.hpp"
#include "synopset/renderer/renderer.hpp"

namespace synopset::net {

/// What a render job gets: the renderer (null when the GL context could not be created, then `error`
/// says why), a JPEG encoder and a reusable image. Only valid inside the job.
struct RenderContext {
  renderer::Renderer* renderer = nullptr;
  renderer::JpegEncoder* jpeg = nullptr;
  renderer::Image* image = nullptr;
  std::string error;
};

/// The render thread (SPEC §5): it creates the renderer's EGL context, owns it, and runs posted jobs
/// one after another. Sessions post jobs and get results back through their own callbacks. post() is
/// thread-safe; jobs must not block on other jobs.
class RenderService {
 public:
  using Job = std::function<void(RenderContext&)>;

  RenderService(renderer::RendererOptions options = {});
  /// Runs the jobs already posted, then stops the thread.
  ~RenderService();
  RenderService(const RenderService&) = delete;
  RenderService& operator=(const RenderService&) = delete;

  void post(Job job);
  /// Blocks until the renderer exists or failed; the renderer's description or the error.
  std::string wait_started();
  /// Jobs waiting (not counting the one running).
  std::size_t queued() const;
  /// Blocks until no job is waiting or running (e.g. before the executors jobs post to go away).
  void drain();

 private:
  void run(renderer::RendererOptions options);
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> jobs_;
  bool stopping_ = false;
  bool started_ = false;
  bool busy_ = false;
  std::string description_;
  std::thread thread_;
};

}  // namespace synopset::net
