#pragma once
#include <atomic>
#include <cstdint>
#include <string>

namespace synopset::net {

class DatasetRegistry;

/// Server-wide counters for /metrics. Every member is an atomic: update from any thread.
struct Metrics {
  std::atomic<std::int64_t> sessions_active{0};
  std::atomic<std::uint64_t> sessions_total{0};
  std::atomic<std::uint64_t> http_requests_total{0};
  std::atomic<std::uint64_t> ws_messages_received_total{0};
  std::atomic<std::uint64_t> ws_errors_sent_total{0};
  std::atomic<std::uint64_t> ws_messages_coalesced_total{0};  ///< a queued state/progress replaced
  std::atomic<std::uint64_t> connections_refused_total{0};    ///< over max_connections
  std::atomic<std::uint64_t> images_refused_total{0};         ///< REST images/screenshots: queue full
  std::atomic<std::uint64_t> frames_rendered_total{0};        ///< stream frames, screenshots and REST images
  std::atomic<std::uint64_t> frames_sent_total{0};
  std::atomic<std::uint64_t> frames_skipped_total{0};  ///< a client had two frames unacknowledged
  std::atomic<std::uint64_t> bytes_sent_total{0};
  std::atomic<std::uint64_t> render_us_total{0};  ///< microseconds (scene build + GL + read-back)
  std::atomic<std::uint64_t> encode_us_total{0};  ///< microseconds (JPEG/PNG)
  std::atomic<std::uint64_t> render_errors_total{0};

  /// Prometheus text exposition (version 0.0.4) of the counters and each dataset's progress.
  std::string prometheus_text(const DatasetRegistry& datasets) const;
};

}  // namespace synopset::net
