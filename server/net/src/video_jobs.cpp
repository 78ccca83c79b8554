#include "video_jobs.hpp"

#include <stdlib.h>

#include <cerrno>
#include <random>
#include <system_error>

#include <spdlog/spdlog.h>

#include "synopset/video/tour.hpp"
#include "synopset/video/tour_video.hpp"

namespace synopset::net {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// One job. `work` guards `video` and is held by the render thread while it renders a frame; `mutex`
/// guards the reported fields and is held only briefly, so a status request never waits for a frame.
struct VideoJobs::Job {
  std::string id, owner, client, dataset;
  fs::path file;
  std::string content_type;
  std::atomic<bool> cancel_requested{false};
  std::mutex work;
  std::unique_ptr<video::TourVideo> video;
  std::mutex mutex;
  std::string state = "queued";
  std::string error;
  video::VideoProgress progress;
  std::optional<Clock::time_point> ended;
  Clock::time_point last_report{};
  bool active() const { return !ended; }
};

namespace {

/// 16 random hex digits: job ids are not guessable, so one client cannot cancel another's job.
std::string random_id() {
  static std::mutex mutex;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard lock(mutex);
  static const char* digits = "0123456789abcdef";
  std::uint64_t x = rng();
  std::string id(16, '0');
  for (auto& c : id) {
    c = digits[x & 15];
    x >>= 4;
  }
  return id;
}

fs::path make_directory(const fs::path& base) {
  std::error_code ec;
  const fs::path parent = base.empty() ? fs::temp_directory_path(ec) : base;
  fs::create_directories(parent, ec);
  std::string pattern = (parent / "synopset-videos-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot make a directory for videos in " + parent.string() + ": " +
                             std::error_code(errno, std::generic_category()).message());
  return pattern;
}

VideoRefusal refusal_of(const video::TourError& e) {
  switch (e.limit()) {
    case video::TourLimit::frame_size:
      return {400, "video_too_large", e.what()};
    case video::TourLimit::duration:
      return {400, "video_too_long", e.what()};
    case video::TourLimit::none:
      break;
  }
  return {400, "bad_tour", e.what()};
}

}  // namespace

VideoJobs::VideoJobs(RenderService& render, Settings settings, Clients clients)
    : render_(render),
      settings_(std::move(settings)),
      clients_(std::move(clients)),
      dir_(make_directory(settings_.dir)) {}

VideoJobs::~VideoJobs() {
  stop_and_remove_files();
}

std::variant<std::string, VideoRefusal> VideoJobs::create(const VideoJobRequest& r) {
  expire();
  if (r.format != "mp4" && r.format != "webm")
    return VideoRefusal{400, "bad_query", "'format' must be mp4 or webm"};
  if (!r.client.empty() && !clients_.exists(r.client))
    return VideoRefusal{400, "no_such_client",
                        "no WebSocket client '" + r.client.substr(0, 64) + "' is connected"};
  video::Tour tour;
  try {
    tour = video::parse_tour(r.tour_json);
  } catch (const video::TourError& e) {
    return refusal_of(e);
  }
  auto job = std::make_shared<Job>();
  job->id = random_id();
  job->owner = r.owner;
  job->client = r.client;
  job->dataset = r.dataset->id();
  job->file = dir_ / (job->id + "." + r.format);
  job->content_type = r.format == "mp4" ? "video/mp4" : "video/webm";
  if (auto refused = reserve(job)) return *refused;
  if (auto failed = open_video(*job, *r.dataset, std::move(tour))) {
    std::lock_guard lock(mutex_);
    jobs_.erase(job->id);
    return *failed;
  }
  spdlog::info("video {}: {} frames of dataset {} for {}", job->id, job->progress.total, job->dataset,
               job->owner);
  report(*job, true);
  post_frame(job);
  return job->id;
}

std::optional<VideoRefusal> VideoJobs::open_video(Job& job, const Dataset& dataset, video::Tour tour) {
  video::VideoOptions options;
  options.palette = dataset.options().palette;
  options.strand_order = dataset.files().strand_order;
  std::lock_guard work(job.work);  // a DELETE meanwhile only marks the job: its first frame ends it
  try {
    job.video = std::make_unique<video::TourVideo>(dataset.source(), std::move(tour), job.file, options);
  } catch (const video::TourError& e) {
    return refusal_of(e);  // e.g. frames beyond the trajectory
  } catch (const std::exception& e) {
    return VideoRefusal{500, "video_failed", e.what()};
  }
  std::lock_guard lock(job.mutex);
  job.progress.total = job.video->frame_count();
  return std::nullopt;
}

std::optional<VideoRefusal> VideoJobs::reserve(const std::shared_ptr<Job>& job) {
  std::lock_guard lock(mutex_);
  if (stopping_) return VideoRefusal{503, "shutting_down", "the server is shutting down"};
  std::size_t active = 0, mine = 0;
  std::string my_job;
  for (const auto& [id, j] : jobs_) {
    std::lock_guard job_lock(j->mutex);
    if (!j->active() || j->cancel_requested) continue;  // a cancelled job ends within its frame
    ++active;
    if (j->owner != job->owner) continue;
    ++mine;
    my_job = id;
  }
  if (mine >= settings_.max_per_owner)
    return VideoRefusal{429, "job_running",
                        "this client's video job " + my_job + " is not finished; cancel it or wait for it"};
  if (active >= settings_.max_jobs)
    return VideoRefusal{
        503, "too_many_jobs",
        std::to_string(active) + " video jobs are running (the most at a time); try again later"};
  jobs_[job->id] = job;
  return std::nullopt;
}

void VideoJobs::post_frame(const std::shared_ptr<Job>& job) {
  render_.post_background([this, job](RenderContext& ctx) { run_frame(job, ctx); });
}

void VideoJobs::run_frame(const std::shared_ptr<Job>& job, RenderContext& ctx) {
  std::unique_lock work(job->work);
  if (!job->video) return;  // ended while this frame waited
  if (job->cancel_requested) return end(*job, "cancelled");
  if (!ctx.renderer) return end(*job, "failed", ctx.error);
  bool more = false;
  try {
    more = job->video->step(*ctx.renderer);
  } catch (const std::exception& e) {
    spdlog::warn("video {}: {}", job->id, e.what());
    return end(*job, "failed", e.what());
  }
  if (job->cancel_requested) return end(*job, "cancelled");
  {
    std::lock_guard lock(job->mutex);
    job->progress = job->video->progress();
    job->state = "rendering";
  }
  if (!more) return end(*job, "done");
  report(*job, false);
  work.unlock();
  if (!stopping_) post_frame(job);
}

void VideoJobs::end(Job& job, const char* state, const std::string& error) {
  if (job.cancel_requested && std::string_view(state) == "done") state = "cancelled";
  const bool done = std::string_view(state) == "done";
  // The encoder is closed first: an unfinished video removes its file as it goes.
  job.video.reset();
  if (!done) {
    std::error_code ec;
    fs::remove(job.file, ec);
  }
  {
    std::lock_guard lock(job.mutex);
    job.state = state;
    job.error = error;
    job.progress.eta_s = 0.0;
    job.ended = Clock::now();
  }
  spdlog::info("video {}: {}{}{}", job.id, state, error.empty() ? "" : ": ", error);
  report(job, true);
}

void VideoJobs::report(Job& job, bool force) {
  if (job.client.empty()) return;
  protocol::Progress p;
  {
    std::lock_guard lock(job.mutex);
    const auto now = Clock::now();
    if (!force && now - job.last_report < kProgressInterval) return;
    job.last_report = now;
    p = status_of(job).progress;
  }
  clients_.send(job.client, p);
}

VideoJobStatus VideoJobs::status_of(Job& job) {
  VideoJobStatus s;
  s.progress.stage = protocol::Stage::video;
  s.progress.job = job.id;
  s.progress.state = job.state;
  s.progress.done = static_cast<double>(job.progress.done);
  s.progress.total = static_cast<double>(job.progress.total);
  s.progress.per_second = job.progress.per_second;
  s.progress.eta_s = job.progress.eta_s;
  s.error = job.error;
  if (job.state == "done") s.file = job.file;
  s.content_type = job.content_type;
  s.download_name = "synopset-" + job.dataset + "-" + job.id + job.file.extension().string();
  return s;
}

std::shared_ptr<VideoJobs::Job> VideoJobs::find(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = jobs_.find(id);
  return it == jobs_.end() ? nullptr : it->second;
}

std::optional<VideoJobStatus> VideoJobs::status(const std::string& id) {
  expire();
  const auto job = find(id);
  if (!job) return std::nullopt;
  std::lock_guard lock(job->mutex);
  return status_of(*job);
}

std::optional<VideoJobStatus> VideoJobs::cancel(const std::string& id) {
  const auto job = find(id);
  if (!job) return std::nullopt;
  job->cancel_requested = true;
  // A frame being rendered holds `work`: the render thread ends the job right after it.
  if (std::unique_lock work(job->work, std::try_to_lock); work.owns_lock()) {
    if (job->video) {
      end(*job, "cancelled");
    } else {
      std::error_code ec;
      fs::remove(job->file, ec);  // a finished job: its file goes, it reads cancelled
      std::lock_guard lock(job->mutex);
      if (job->state == "done") job->state = "cancelled";
    }
  }
  std::lock_guard lock(job->mutex);
  auto s = status_of(*job);
  if (s.progress.state != "cancelled" && s.progress.state != "failed") s.progress.state = "cancelled";
  s.file.clear();
  return s;
}

void VideoJobs::expire() {
  std::vector<std::shared_ptr<Job>> gone;
  {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    for (auto it = jobs_.begin(); it != jobs_.end();) {
      std::unique_lock job_lock(it->second->mutex);
      const bool old = it->second->ended && now - *it->second->ended > settings_.keep;
      job_lock.unlock();
      if (!old) {
        ++it;
        continue;
      }
      gone.push_back(it->second);
      it = jobs_.erase(it);
    }
  }
  for (const auto& job : gone) {
    std::error_code ec;
    fs::remove(job->file, ec);
    spdlog::debug("video {}: forgotten, file removed", job->id);
  }
}

void VideoJobs::stop() {
  stopping_ = true;
  std::vector<std::string> ids;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, job] : jobs_) ids.push_back(id);
  }
  for (const auto& id : ids) cancel(id);
}

void VideoJobs::stop_and_remove_files() {
  stop();
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace synopset::net
