#pragma once
// Private: what a stream knows of one connected client (implemented by WebsocketSession).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace synopset::net {

/// A connected client. All members are thread-safe: they post to the client's own strand.
class ClientLink {
 public:
  virtual ~ClientLink() = default;
  /// Queues a JSON text message.
  virtual void send_text(std::shared_ptr<const std::string> text) = 0;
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
