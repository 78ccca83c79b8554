#pragma once
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "synopset/protocol/limits.hpp"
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
/// one after another. Sessions post jobs and get results back through their own callbacks. Stream
/// frames go before one-off images (REST images, screenshots), whose queue is bounded, and both go
/// before background work (video frames), which also yields most of the thread to streams while they
/// play. All members are thread-safe; jobs must not block on other jobs.
class RenderService {
 public:
  using Job = std::function<void(RenderContext&)>;
  /// One-off images waiting server-wide; more are refused (REST 503 `busy`, WebSocket `busy`).
  static constexpr std::size_t kMaxWaitingImages = protocol::limits::kMaxWaitingImages;
  /// One-off images per owner (a connection) waiting or rendering.
  static constexpr std::size_t kMaxImagesPerOwner = protocol::limits::kMaxImagesPerConnection;
  /// After a one-off image larger than this (1920 x 1080), the renderer is made anew once no job
  /// waits, so that one big request does not keep hundreds of MB (llvmpipe: ~280 MB at 3840 x 2160).
  static constexpr std::int64_t kReleaseAbovePixels = std::int64_t{1920} * 1080;
  /// While streams are rendered (a stream frame waiting, or one ended within kStreamActive before the
  /// background job began), background jobs get at most
  /// this share of the render thread: after one that took d, the next waits d * (1 / share - 1).
  static constexpr double kBackgroundShare = 0.1;
  static constexpr std::chrono::milliseconds kStreamActive{1000};

  RenderService(renderer::RendererOptions options = {});
  /// Drops the waiting jobs unrun, lets the running one finish, then stops the thread.
  ~RenderService();
  RenderService(const RenderService&) = delete;
  RenderService& operator=(const RenderService&) = delete;

  /// A stream frame: never refused (each stream has at most one in flight); runs before any image.
  void post(Job job);
  /// A one-off image for `owner`; false (the job is destroyed unrun) when kMaxWaitingImages are
  /// waiting or `owner` already has kMaxImagesPerOwner waiting or rendering.
  bool try_post_image(const std::string& owner, Job job);
  /// Background work (one frame of a video): runs only when no stream frame or image waits, paced by
  /// kBackgroundShare while streams are active. Never refused: its callers bound how many they post
  /// (a video has at most one frame waiting).
  void post_background(Job job);
  /// Destroys every waiting job unrun (shutdown); returns how many. The running job finishes.
  std::size_t cancel_waiting();
  /// Blocks until the renderer exists or failed; the renderer's description or the error.
  std::string wait_started();
  /// Jobs waiting (not counting the one running).
  std::size_t queued() const;
  /// Blocks until no job is waiting or running (e.g. before the executors jobs post to go away).
  void drain();

 private:
  struct ImageJob {
    std::string owner;
    Job job;
  };
  void run();
  /// Render thread: creates renderer_ and points `ctx` at it (or sets ctx.error).
  void start_renderer(RenderContext& ctx);
  enum class Kind { stream, image, background };
  /// Waits for the next job (stream frames, then images, then paced background work); false when
  /// stopping with nothing left.
  bool next(Job& job, std::string& owner, Kind& kind);
  /// After a job of `kind` that ran from `start` to now: when the next background job may start.
  void note_ran(Kind kind, std::chrono::steady_clock::time_point start);
  void finish_image(const std::string& owner, RenderContext& ctx);
  /// After an oversized image, with nothing waiting: frees everything the renderer holds.
  void release_if_idle(RenderContext& ctx);
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> jobs_;
  std::deque<ImageJob> images_;
  std::deque<Job> background_;
  std::chrono::steady_clock::time_point last_stream_frame_{};      ///< when the last stream frame ended
  std::chrono::steady_clock::time_point background_not_before_{};  ///< pacing of background jobs
  std::map<std::string, std::size_t> per_owner_;                   ///< images waiting or rendering, by owner
  bool stopping_ = false;
  bool started_ = false;
  bool busy_ = false;
  bool oversized_ = false;  ///< a large one-off image was rendered since the last release
  std::string description_;
  renderer::RendererOptions options_;
  std::unique_ptr<renderer::Renderer> renderer_;  ///< render thread only
  std::thread thread_;
};

}  // namespace synopset::net
