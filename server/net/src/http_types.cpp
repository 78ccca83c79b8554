#include "synopset/net/http_types.hpp"

#include <nlohmann/json.hpp>

namespace synopset::net {

HttpResponse error_response(int status, const std::string& code, const std::string& message) {
  HttpResponse r;
  r.status = status;
  r.body = nlohmann::json{{"error", {{"code", code}, {"message", message}}}}.dump();
  return r;
}

namespace {
int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

bool percent_decode(const std::string& s, std::string& out, bool plus_is_space) {
  out.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%') {
      if (i + 2 >= s.size()) return false;
      const int hi = hex_value(s[i + 1]), lo = hex_value(s[i + 2]);
      if (hi < 0 || lo < 0) return false;
      out.push_back(static_cast<char>(hi * 16 + lo));
      i += 2;
    } else if (s[i] == '+' && plus_is_space) {
      out.push_back(' ');
    } else {
      out.push_back(s[i]);
    }
  }
  return true;
}

Target parse_target(const std::string& target) {
  Target t;
  auto fail = [&t](const std::string& why) {
    t.ok = false;
    t.error = why;
    return t;
  };
  const auto q = target.find('?');
  const std::string path = target.substr(0, q);
  if (path.empty() || path[0] != '/') return fail("the path must start with '/'");
  std::size_t start = 1;
  while (start <= path.size()) {
    const auto end = std::min(path.find('/', start), path.size());
    const std::string raw = path.substr(start, end - start);
    std::string seg;
    if (!percent_decode(raw, seg, false)) return fail("malformed percent escape in the path");
    const bool last = end == path.size();
    if (seg.empty() && !last) return fail("empty path segment");
    if (seg == "." || seg == "..") return fail("'.' and '..' are not allowed in paths");
    if (seg.find_first_of(std::string("/\\\0", 3)) != std::string::npos)
      return fail("encoded '/', '\\' or NUL in the path");
    if (!seg.empty()) t.segments.push_back(seg);
    start = end + 1;
  }
  if (q == std::string::npos) return t;
  const std::string query = target.substr(q + 1);
  std::size_t p = 0;
  while (p <= query.size()) {
    const auto amp = std::min(query.find('&', p), query.size());
    const std::string pair = query.substr(p, amp - p);
    if (!pair.empty()) {
      const auto eq = pair.find('=');
      std::string key, value;
      if (!percent_decode(pair.substr(0, eq), key, true) ||
          !percent_decode(eq == std::string::npos ? "" : pair.substr(eq + 1), value, true))
        return fail("malformed percent escape in the query");
      t.query[key] = value;
    }
    p = amp + 1;
  }
  return t;
}

bool valid_dataset_id(const std::string& id) {
  if (id.empty() || id.size() > 128 || id[0] == '.') return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace synopset::net
