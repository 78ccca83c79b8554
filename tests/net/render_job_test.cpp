// The render path's checks and error codes that need no GL context.
#include <catch2/catch.hpp>

#include "render_job.hpp"

using namespace synopset;
using namespace synopset::net;

TEST_CASE("a render job without a renderer or over the size bound fails with its code and is counted",
          "[net][render]") {
  Metrics metrics;
  RenderContext ctx;  // no renderer: the GL context could not be made
  ctx.error = "renderer unavailable: no EGL display";
  RenderJob job;
  job.view.width = 320;
  job.view.height = 200;
  auto r = run_render_job(job, ctx, metrics);
  CHECK(r.error == RenderError::renderer_unavailable);
  CHECK(r.message == ctx.error);
  CHECK_FALSE(r.bytes);
  job.view.width = 3841;
  job.view.height = 2160;
  r = run_render_job(job, ctx, metrics);
  CHECK(r.error == RenderError::image_too_large);
  CHECK(metrics.render_errors_total == 2);
  CHECK(metrics.frames_rendered_total == 0);
  CHECK(std::string(to_code(RenderError::busy)) == "busy");
  CHECK(std::string(to_code(RenderError::image_too_large)) == "image_too_large");
  CHECK(std::string(to_code(RenderError::renderer_unavailable)) == "renderer_unavailable");
  CHECK(std::string(to_code(RenderError::render_failed)) == "render_failed");
}

TEST_CASE("status counts count each status once, single_bonded as incorrect, none on error",
          "[net][render]") {
  using S = renderer::Status;
  const std::vector<S> status{S::correct,  S::correct,   S::single,        S::unbonded,
                              S::unbonded, S::incorrect, S::single_bonded, S::correct};
  const auto c = status_counts(7, status);
  CHECK(c == protocol::Counts{7, 3, 1, 2, 2});
  CHECK(c.correct + c.single + c.unbonded + c.incorrect == static_cast<std::int64_t>(status.size()));
  CHECK(status_counts(0, {}) == protocol::Counts{});
  Metrics metrics;
  RenderContext ctx;
  RenderJob job;
  job.view.width = 320;
  job.view.height = 200;
  CHECK_FALSE(run_render_job(job, ctx, metrics).counts);
}
