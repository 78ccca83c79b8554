#pragma once
// Private: the server's video jobs (issue 23 item 3): tours rendered to files on the render thread.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "synopset/net/dataset.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::video {
struct Tour;
}

namespace synopset::net {

/// A job that was not created: the REST status and error code, and a message for people.
struct VideoRefusal {
  int status = 400;
  std::string code;
  std::string message;
};

/// What REST reports of one job.
struct VideoJobStatus {
  protocol::Progress progress;  ///< stage video, with job and state
  std::string error;            ///< why, when state is failed
  std::filesystem::path file;   ///< the finished file (state done); empty otherwise
  std::string content_type;     ///< video/mp4 or video/webm
  std::string download_name;    ///< synopset-DATASET-JOB.mp4
};

/// How a job is asked for.
struct VideoJobRequest {
  std::shared_ptr<Dataset> dataset;  ///< ready
  std::string tour_json;             ///< the tour (README "Story videos")
  std::string format = "mp4";        ///< mp4 (H.264) or webm (VP9)
  std::string owner;                 ///< whose job it is for the per-client limit
  std::string client;                ///< WebSocket client to send `progress` to; empty: none
};

/// The server's video jobs. Each job is a video::TourVideo rendered one frame per render job at the
/// render thread's background priority (RenderService::post_background: after stream frames and
/// images, yielding most of the thread while streams play), its file in a directory of its own made
/// under `Settings::dir` and removed with everything in it by stop_and_remove_files(). At most
/// `max_jobs` unfinished jobs server-wide and `max_per_owner` per owner; a finished, failed or
/// cancelled job and its file are forgotten `keep` after it ended (expire()). Progress goes to the
/// job's client through `Clients::send` at most kProgressInterval apart and at every change of state.
/// Thread-safe.
class VideoJobs {
 public:
  struct Settings {
    std::filesystem::path dir;  ///< where the jobs' directory is made; empty: the system's temp dir
    std::chrono::seconds keep{protocol::limits::kVideoKeepFilesS};
    std::size_t max_jobs = protocol::limits::kMaxVideoJobs;
    std::size_t max_per_owner = protocol::limits::kMaxVideoJobsPerConnection;
  };
  /// The WebSocket clients a job may report to (SharedState's); both thread-safe.
  struct Clients {
    std::function<bool(const std::string& client)> exists;
    std::function<void(const std::string& client, const protocol::Progress& progress)> send;
  };
  static constexpr std::chrono::milliseconds kProgressInterval{250};

  /// Makes the jobs' directory. Throws std::runtime_error naming it when it cannot.
  VideoJobs(RenderService& render, Settings settings, Clients clients);
  /// stop_and_remove_files(); the render service must no longer run this object's frames (drained).
  ~VideoJobs();
  VideoJobs(const VideoJobs&) = delete;
  VideoJobs& operator=(const VideoJobs&) = delete;

  /// Checks the request and the limits, opens the video and queues its first frame: the job id, or
  /// why not (400 bad_tour / video_too_large / video_too_long / bad_query / no_such_client, 429
  /// job_running, 503 too_many_jobs or shutting_down, 500 video_failed).
  std::variant<std::string, VideoRefusal> create(const VideoJobRequest& request);
  /// The job's status; empty for an unknown or forgotten job.
  std::optional<VideoJobStatus> status(const std::string& job);
  /// Stops the job (a frame being rendered ends first, within one frame) and removes its file; it then
  /// reads `cancelled` until forgotten. The status after the call; empty for an unknown job.
  std::optional<VideoJobStatus> cancel(const std::string& job);
  /// Forgets jobs that ended more than Settings::keep ago and removes their files.
  void expire();
  /// Cancels every job and refuses new ones (shutdown: before the render service is drained).
  void stop();
  /// stop(), then removes the jobs' directory and every file in it (after the render service drained).
  void stop_and_remove_files();
  /// The jobs' directory.
  const std::filesystem::path& directory() const { return dir_; }

 private:
  struct Job;
  /// Counts `job` in (jobs_) unless a limit refuses it.
  std::optional<VideoRefusal> reserve(const std::shared_ptr<Job>& job);
  /// Opens the job's TourVideo (checks the tour against the trajectory, opens the file).
  std::optional<VideoRefusal> open_video(Job& job, const Dataset& dataset, video::Tour tour);
  void post_frame(const std::shared_ptr<Job>& job);
  void run_frame(const std::shared_ptr<Job>& job, RenderContext& ctx);
  /// Ends the job (its work lock held): drops the video (an unfinished file is removed) and sets `state`.
  void end(Job& job, const char* state, const std::string& error = {});
  void report(Job& job, bool force);
  std::shared_ptr<Job> find(const std::string& id);
  static VideoJobStatus status_of(Job& job);

  RenderService& render_;
  Settings settings_;
  Clients clients_;
  std::filesystem::path dir_;
  std::atomic<bool> stopping_{false};
  std::mutex mutex_;  ///< guards jobs_
  std::map<std::string, std::shared_ptr<Job>> jobs_;
};

}  // namespace synopset::net
