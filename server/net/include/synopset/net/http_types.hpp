#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace synopset::net {

/// A request as the handlers see it, independent of Beast (handlers are pure functions).
struct HttpRequest {
  HttpRequest(std::string method_ = "GET", std::string target_ = {}, std::string origin_ = {})
      : method(std::move(method_)), target(std::move(target_)), origin(std::move(origin_)) {}
  std::string method;
  std::string target;  ///< path and query as received, e.g. "/api/datasets/x/synopbond?from=0"
  std::string origin;  ///< the Origin header, empty when none (REST CORS, ApiContext::cors_origins)
  std::string body;    ///< the request body (POST), at most ServerConfig::max_body_bytes
  std::string peer;    ///< the client's address ("127.0.0.1"), empty when unknown
};

/// A handler's answer; the HTTP layer adds Server, Content-Length and keep-alive.
struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  ///< extra headers
  /// Set: the body is this file's content (sent from the file, not read into `body`; Content-Type
  /// is `content_type`).
  std::filesystem::path file;
};

/// `{"error": {"code", "message"}}` with the given status.
HttpResponse error_response(int status, const std::string& code, const std::string& message);

/// A split request target: percent-decoded path segments and query parameters.
struct Target {
  std::vector<std::string> segments;         ///< "/api/datasets/x" -> {"api", "datasets", "x"}
  std::map<std::string, std::string> query;  ///< decoded; the last value of a repeated key wins
  bool ok = true;                            ///< false: bad escape, NUL, "." or ".." segment
  std::string error;
};

/// Splits and percent-decodes a target. Rejects "." and ".." segments (also encoded: %2e%2e), empty
/// inner segments, NUL bytes, backslashes and segments that contain a '/' once decoded (%2f).
Target parse_target(const std::string& target);

/// Percent-decodes s (and '+' as a space when `plus_is_space`); false on a malformed escape.
bool percent_decode(const std::string& s, std::string& out, bool plus_is_space);

/// The host name of a Host header ("Name:8080" -> "name", "[::1]:80" -> "[::1]"), lower-cased and
/// without the port; empty when the header is empty or malformed.
std::string host_name_from_header(const std::string& host);
/// The host name of an Origin ("http://name:8080" -> "name"); empty unless http:// or https://.
std::string host_name_from_origin(const std::string& origin);
/// Whether `name` (from host_name_from_header/origin) names this server, whatever the port (an SSH
/// tunnel changes it): 127.0.0.1, localhost, [::1], the listening address `listen_host` unless it
/// is a wildcard (0.0.0.0, ::), and `allowed` (names, compared case-insensitively). Anything else
/// could be a DNS-rebinding page.
bool host_allowed(const std::string& name, const std::string& listen_host,
                  const std::vector<std::string>& allowed);

/// True for a dataset id: 1..128 characters of [A-Za-z0-9._-], not "." or "..", not starting with '.'.
bool valid_dataset_id(const std::string& id);

}  // namespace synopset::net
