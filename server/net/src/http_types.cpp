#include "synopset/net/http_types.hpp"

#include <algorithm>
#include <cctype>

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

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}
bool host_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_';
}
/// "[v6]" or "[v6]:port" -> "[v6]"; "name" or "name:port" -> "name"; empty when malformed.
std::string strip_port(const std::string& authority) {
  std::string name = authority;
  std::string rest;
  if (!authority.empty() && authority.front() == '[') {
    const auto close = authority.find(']');
    if (close == std::string::npos) return "";
    name = authority.substr(0, close + 1);
    rest = authority.substr(close + 1);
    if (!std::all_of(name.begin() + 1, name.end() - 1,
                     [](char c) { return std::isxdigit(c) || c == ':' || c == '.'; }))
      return "";
  } else {
    const auto colon = authority.find(':');
    name = authority.substr(0, colon);
    if (colon != std::string::npos) rest = authority.substr(colon);
    if (!std::all_of(name.begin(), name.end(), host_char)) return "";
  }
  if (!rest.empty() && (rest[0] != ':' || rest.size() > 6 ||
                        !std::all_of(rest.begin() + 1, rest.end(), [](char c) { return std::isdigit(c); })))
    return "";
  return lower(name);
}
}  // namespace

std::string host_name_from_header(const std::string& host) {
  return strip_port(host);
}

std::string host_name_from_origin(const std::string& origin) {
  for (const std::string scheme : {"http://", "https://"})
    if (lower(origin.substr(0, scheme.size())) == scheme) return strip_port(origin.substr(scheme.size()));
  return "";
}

bool host_allowed(const std::string& name, const std::string& listen_host,
                  const std::vector<std::string>& allowed) {
  if (name.empty()) return false;
  if (name == "127.0.0.1" || name == "localhost" || name == "[::1]") return true;
  const std::string listen =
      lower(listen_host.find(':') != std::string::npos ? "[" + listen_host + "]" : listen_host);
  if (listen != "0.0.0.0" && listen != "[::]" && name == listen) return true;
  return std::any_of(allowed.begin(), allowed.end(), [&](const std::string& a) { return lower(a) == name; });
}

}  // namespace synopset::net
