#pragma once
// Private: what a stream knows of one connected client (implemented by WebsocketSession).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace synopset::net {

/// Messages of which only the latest matters while queued: a newer one replaces a queued older one
/// in place (a client that reads slowly sees fewer, never stale, states).
/// `video` is a video job's progress (apart from the dataset's, so neither replaces the other).
enum class Coalesce { none, state, progress, video };

/// A connected client. All members are thread-safe: they post to the client's own strand.
class ClientLink {
 public:
  virtual ~ClientLink() = default;
  /// Queues a JSON text message; `kind` other than none replaces a queued message of that kind.
  virtual void send_text(std::shared_ptr<const std::string> text, Coalesce kind = Coalesce::none) = 0;
  /// Queues a binary frame (header + image), shared by every client of the stream.
  virtual void send_binary(std::shared_ptr<const std::vector<std::uint8_t>> data) = 0;
  /// Closes the WebSocket with a reason (normal closure).
  virtual void close(const std::string& reason) = 0;
  /// Cuts the connection (for clients that did not answer a close in time).
  virtual void abort() = 0;
  /// Unique id of this client ("c17").
  virtual const std::string& client_id() const = 0;
};

}  // namespace synopset::net
