#include "render_job.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "synopset/net/palette_message.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/renderer/image.hpp"

namespace synopset::net {
namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t micros(Clock::duration d) {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(d).count());
}

RenderResult failure(RenderError error, std::string message) {
  RenderResult r;
  r.error = error;
  r.message = std::move(message);
  return r;
}

/// The image bytes, behind a frame header when the job asks for one.
std::shared_ptr<std::vector<std::uint8_t>> package(const RenderJob& job, const renderer::Image& image,
                                                   const std::vector<std::uint8_t>& payload) {
  auto out = std::make_shared<std::vector<std::uint8_t>>();
  if (!job.frame_kind) {
    *out = payload;
    return out;
  }
  protocol::FrameHeader h;
  h.frame = static_cast<std::uint32_t>(job.view.frame);
  h.step = job.view.step;
  h.level_milli = static_cast<std::uint32_t>(std::lround(job.view.level * 1000.0));
  h.width = static_cast<std::uint16_t>(image.width);
  h.height = static_cast<std::uint16_t>(image.height);
  h.payload_length = static_cast<std::uint32_t>(payload.size());
  h.kind = *job.frame_kind;
  const auto head = protocol::encode_header(h);
  out->resize(head.size() + payload.size());
  std::memcpy(out->data(), head.data(), head.size());
  if (!payload.empty()) std::memcpy(out->data() + head.size(), payload.data(), payload.size());
  return out;
}

RenderResult draw(const RenderJob& job, RenderContext& ctx, Metrics& metrics) {
  const auto t0 = Clock::now();
  std::optional<scene::SceneBuilder> own;
  scene::SceneBuilder* builder = job.builder.get();
  if (!builder) builder = &own.emplace(job.dataset->source());
  auto scene = std::make_shared<renderer::Scene>();
  builder->build(scene_view(job), *scene);
  ctx.renderer->render(*scene, *ctx.image);
  const auto t1 = Clock::now();
  std::vector<std::uint8_t> encoded;
  if (job.encoding == ImageEncoding::png)
    encoded = renderer::encode_png(*ctx.image);
  else
    ctx.jpeg->encode_into(*ctx.image, job.jpeg_quality, encoded);
  RenderResult r;
  r.bytes = package(job, *ctx.image, encoded);
  r.width = ctx.image->width;
  r.height = ctx.image->height;
  r.counts = status_counts(job.view.frame, scene->status);
  if (job.keep_scene) r.scene = std::move(scene);
  metrics.render_us_total += micros(t1 - t0);
  metrics.encode_us_total += micros(Clock::now() - t1);
  metrics.frames_rendered_total++;
  return r;
}

}  // namespace

scene::View scene_view(const RenderJob& job) {
  const auto& v = job.view;
  scene::View out;
  out.frame = v.frame;
  out.sub_frame = v.sub_frame;
  out.level = v.level;
  out.camera = v.camera;
  out.auto_camera = v.auto_camera;
  out.width = v.width;
  out.height = v.height;
  out.strand_order = v.strand_order;
  out.selection = v.selection;
  out.filter = v.filter;
  out.palette = session_palette(v, *job.dataset);
  out.quality = job.quality;
  out.pbc = job.pbc;
  return out;
}

protocol::Counts status_counts(std::int64_t frame, const std::vector<renderer::Status>& status) {
  protocol::Counts c;
  c.frame = frame;
  for (const auto s : status) {
    switch (s) {
      case renderer::Status::correct:
        ++c.correct;
        break;
      case renderer::Status::single:
        ++c.single;
        break;
      case renderer::Status::unbonded:
        ++c.unbonded;
        break;
      case renderer::Status::incorrect:
      case renderer::Status::single_bonded:
        ++c.incorrect;
        break;
    }
  }
  return c;
}

const char* to_code(RenderError error) {
  switch (error) {
    case RenderError::none:
      return "";
    case RenderError::busy:
      return "busy";
    case RenderError::image_too_large:
      return "image_too_large";
    case RenderError::renderer_unavailable:
      return "renderer_unavailable";
    case RenderError::render_failed:
      return "render_failed";
  }
  return "render_failed";
}

RenderResult run_render_job(const RenderJob& job, RenderContext& ctx, Metrics& metrics) {
  RenderResult r;
  if (!protocol::image_size_allowed(job.view.width, job.view.height)) {
    r = failure(RenderError::image_too_large,
                "images are at most " + std::to_string(protocol::kMaxImageSide) + " pixels a side and " +
                    std::to_string(protocol::kMaxImagePixels) + " in area");
  } else if (!ctx.renderer || !ctx.jpeg) {
    r = failure(RenderError::renderer_unavailable, ctx.error);
  } else {
    try {
      r = draw(job, ctx, metrics);
    } catch (const std::exception& e) {
      r = failure(RenderError::render_failed, e.what());
    }
  }
  if (r.error != RenderError::none) metrics.render_errors_total++;
  return r;
}

void submit_frame(RenderService& service, Metrics& metrics, RenderJob job, RenderDone done) {
  service.post([&metrics, job = std::move(job), done = std::move(done)](RenderContext& ctx) {
    done(run_render_job(job, ctx, metrics));
  });
}

void submit_image(RenderService& service, Metrics& metrics, const std::string& owner, RenderJob job,
                  RenderDone done) {
  // `done` stays here until the queue has taken the job: a refusal still needs it.
  auto shared_done = std::make_shared<RenderDone>(std::move(done));
  const bool queued =
      service.try_post_image(owner, [&metrics, job = std::move(job), shared_done](RenderContext& ctx) {
        (*shared_done)(run_render_job(job, ctx, metrics));
      });
  if (queued) return;
  metrics.images_refused_total++;
  (*shared_done)(failure(RenderError::busy, "the render queue is full; ask again in a second"));
}

}  // namespace synopset::net
