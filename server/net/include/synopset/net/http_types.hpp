#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace synopset::net {

/// A request as the handlers see it, independent of Beast (handlers are pure functions).
struct HttpRequest {
  std::string method = "GET";
  std::string target;  ///< path and query as received, e.g. "/api/datasets/x/synopbond?from=0"
};

/// A handler's answer; the HTTP layer adds Server, Content-Length and keep-alive.
struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  ///< extra headers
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

/// True for a dataset id: 1..128 characters of [A-Za-z0-9._-], not "." or "..", not starting with '.'.
bool valid_dataset_id(const std::string& id);

}  // namespace synopset::net
