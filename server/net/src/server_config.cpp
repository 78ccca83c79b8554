#include "synopset/net/server_config.hpp"

#include <nlohmann/json.hpp>

#include "synopset/protocol/limits.hpp"

namespace synopset::net {

std::string limits_json(const ServerConfig& c) {
  namespace l = protocol::limits;
  const nlohmann::json j = {
      {"max_image_side", l::kMaxImageSide},
      {"max_image_pixels", l::kMaxImagePixels},
      {"render_queue",
       {{"max_waiting_images", l::kMaxWaitingImages},
        {"max_images_per_connection", l::kMaxImagesPerConnection}}},
      {"max_connections", c.max_connections},
      {"max_sessions", c.max_sessions},
      {"max_message_bytes", c.max_message_bytes},
      {"max_queued_messages", c.max_queued_messages},
      {"max_request_body_bytes", c.max_body_bytes},
      {"max_request_header_bytes", c.max_header_bytes},
      {"video",
       {{"max_width", l::kMaxVideoWidth},
        {"max_height", l::kMaxVideoHeight},
        {"max_duration_s", l::kMaxVideoDurationS},
        {"max_jobs", l::kMaxVideoJobs},
        {"max_jobs_per_connection", l::kMaxVideoJobsPerConnection},
        {"keep_files_s", c.video_keep.count()}}},
      {"compare",
       {{"min_datasets", l::kMinCompareDatasets},
        {"max_datasets", l::kMaxCompareDatasets},
        {"max_name_length", l::kMaxCompareNameLength}}},
      {"selection", {{"max_items", l::kMaxSelectItems}, {"max_ranges", l::kMaxSelectionRanges}}},
  };
  return j.dump();
}

}  // namespace synopset::net
