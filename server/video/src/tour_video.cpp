#include "synopset/video/tour_video.hpp"

#include <chrono>
#include <system_error>

#include "caption_painter.hpp"
#include "synopset/renderer/image.hpp"
#include "synopset/scene/scene_builder.hpp"
#include "video_encoder.hpp"

namespace synopset::video {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool has_captions(const Tour& tour) {
  for (const Segment& s : tour.segments)
    if (!s.caption.empty()) return true;
  return false;
}

std::unique_ptr<CaptionPainter> painter_for(const Tour& tour) {
  return has_captions(tour) ? std::make_unique<CaptionPainter>(find_caption_font()) : nullptr;
}

}  // namespace

/// What a video holds while it is made, created in this order (what a user's input can fail first, the
/// output file last, so a refused tour leaves an existing file alone) and destroyed in reverse.
struct TourVideo::Parts {
  Parts(std::shared_ptr<const scene::Source> source, const Tour& tour, const std::filesystem::path& output)
      : schedule(tour, source->store()->frame_count()),
        builder(std::move(source)),
        captions(painter_for(tour)),
        encoder(output, tour.width, tour.height, tour.fps, tour.quality) {}
  Schedule schedule;
  scene::SceneBuilder builder;
  std::unique_ptr<CaptionPainter> captions;
  VideoEncoder encoder;
  renderer::Scene scene;
  renderer::Image image;
};

TourVideo::TourVideo(std::shared_ptr<const scene::Source> source, Tour tour, std::filesystem::path output,
                     VideoOptions options)
    : tour_(std::move(tour)), output_(std::move(output)), options_(std::move(options)) {
  codec_for_path(output_);  // refuse a wrong extension before anything is written
  parts_ = std::make_unique<Parts>(std::move(source), tour_, output_);
}

TourVideo::~TourVideo() {
  if (finished_) return;
  parts_.reset();  // closes the file first
  std::error_code ec;
  std::filesystem::remove(output_, ec);
}

std::size_t TourVideo::frame_count() const {
  return parts_->schedule.frame_count();
}

bool TourVideo::step(renderer::Renderer& renderer) {
  if (finished_) return false;
  if (!started_) started_ = Clock::now();
  if (done_ < frame_count()) render_next(renderer);
  if (done_ == frame_count()) finish();
  return !finished_;
}

VideoProgress TourVideo::progress() const {
  VideoProgress p;
  p.done = done_;
  p.total = frame_count();
  const double elapsed_s = started_ ? ms_since(*started_) / 1000.0 : 0.0;
  if (done_ == 0 || elapsed_s <= 0.0) return p;
  p.per_second = static_cast<double>(done_) / elapsed_s;
  p.eta_s = static_cast<double>(p.total - p.done) / p.per_second;
  return p;
}

void TourVideo::render_next(renderer::Renderer& renderer) {
  Parts& p = *parts_;
  const VideoFrame f = p.schedule.at(done_);
  scene::View view;
  view.frame = f.frame;
  view.sub_frame = f.sub_frame;
  view.level = f.level;
  view.camera = f.camera;
  view.auto_camera = tour_.auto_camera;
  view.width = tour_.width;
  view.height = tour_.height;
  view.strand_order = options_.strand_order;
  view.palette = options_.palette;
  view.quality = options_.quality;
  view.pbc = options_.pbc;
  view.time_s = f.time_s;
  auto t0 = Clock::now();
  p.builder.build(view, p.scene);
  timings_.scene_ms += ms_since(t0);
  t0 = Clock::now();
  renderer.render(p.scene, p.image);
  timings_.render_ms += ms_since(t0);
  t0 = Clock::now();
  if (p.captions) p.captions->draw(*f.caption, p.image);
  timings_.caption_ms += ms_since(t0);
  t0 = Clock::now();
  p.encoder.write(p.image);
  timings_.encode_ms += ms_since(t0);
  ++done_;
}

void TourVideo::finish() {
  const auto t0 = Clock::now();
  parts_->encoder.finish();
  timings_.encode_ms += ms_since(t0);
  finished_ = true;
}

}  // namespace synopset::video
