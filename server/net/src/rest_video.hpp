#pragma once
// Private: the video job endpoints (issue 23 item 3), answered from VideoJobs.
#include <optional>

#include "synopset/net/handle_request.hpp"
#include "synopset/net/http_types.hpp"

namespace synopset::net {

/// Answers `POST /api/datasets/{id}/videos?format=mp4|webm&client=ID` (body: the tour) with 202
/// `{"job", "status"}`, `GET /api/videos/{job}` with the job's progress `{"stage": "video", "done",
/// "total", "per_second", "eta_s", "job", "state"}` (and `error` when failed), `DELETE
/// /api/videos/{job}` with the same after cancelling, and `GET /api/videos/{job}/file` with the
/// finished file (409 `not_done` before). Empty for any other target, so the caller routes it.
std::optional<HttpResponse> video_request(const HttpRequest& request, const ApiContext& context);

}  // namespace synopset::net
