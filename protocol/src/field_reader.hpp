#pragma once
// Private: validated access to the fields of one JSON message object.
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "synopset/protocol/messages.hpp"

namespace synopset::protocol {

/// A field is missing, mistyped or out of range (-> `bad_message`).
struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// The image asked for is larger than kMaxImagePixels (-> `image_too_large`).
struct ImageTooLarge : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// The `type` is not one we know (-> `unknown_type`).
struct UnknownType : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads fields of `object`; each accessor throws FieldError naming the field. A default makes the
/// field optional.
class FieldReader {
 public:
  explicit FieldReader(const nlohmann::json& object) : object_(object) {}

  const nlohmann::json* find(const char* key) const {
    auto it = object_.find(key);
    return it == object_.end() || it->is_null() ? nullptr : &*it;
  }

  double number(const char* key, double lo, double hi, std::optional<double> dflt = std::nullopt) const {
    const auto* v = find(key);
    if (!v) return required(key, dflt);
    if (!v->is_number()) throw FieldError(std::string(key) + ": expected a number");
    const double x = v->get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      throw FieldError(std::string(key) + ": out of range [" + fmt(lo) + ", " + fmt(hi) + "]");
    return x;
  }

  std::int64_t integer64(const char* key, std::int64_t lo, std::int64_t hi,
                         std::optional<std::int64_t> dflt = std::nullopt) const {
    const auto* v = find(key);
    if (!v) return required(key, dflt);
    if (!v->is_number_integer()) {
      // Accept integral doubles (JavaScript has only doubles).
      if (!v->is_number_float() || std::floor(v->get<double>()) != v->get<double>())
        throw FieldError(std::string(key) + ": expected an integer");
      const double d = v->get<double>();
      if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
        throw FieldError(std::string(key) + ": out of range");
      return static_cast<std::int64_t>(d);
    }
    if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      throw FieldError(std::string(key) + ": out of range");
    const auto x = v->get<std::int64_t>();
    if (x < lo || x > hi)
      throw FieldError(std::string(key) + ": out of range [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    return x;
  }

  int integer(const char* key, int lo, int hi, std::optional<int> dflt = std::nullopt) const {
    std::optional<std::int64_t> d;
    if (dflt) d = *dflt;
    return static_cast<int>(integer64(key, lo, hi, d));
  }

  bool boolean(const char* key, std::optional<bool> dflt = std::nullopt) const {
    const auto* v = find(key);
    if (!v) return required(key, dflt);
    if (!v->is_boolean()) throw FieldError(std::string(key) + ": expected true or false");
    return v->get<bool>();
  }

  std::string string(const char* key, std::size_t max_length,
                     std::optional<std::string> dflt = std::nullopt) const {
    const auto* v = find(key);
    if (!v) return required(key, dflt);
    if (!v->is_string()) throw FieldError(std::string(key) + ": expected a string");
    auto s = v->get<std::string>();
    if (s.size() > max_length) throw FieldError(std::string(key) + ": too long");
    return s;
  }

  std::string choice(const char* key, std::initializer_list<const char*> allowed,
                     std::optional<std::string> dflt = std::nullopt) const {
    std::string s = string(key, 64, dflt);
    for (const char* a : allowed)
      if (s == a) return s;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : "|") + std::string(a);
    throw FieldError(std::string(key) + ": expected one of " + list);
  }

  const nlohmann::json& array(const char* key, std::size_t max_size) const {
    const auto* v = find(key);
    if (!v || !v->is_array()) throw FieldError(std::string(key) + ": expected an array");
    if (v->size() > max_size) throw FieldError(std::string(key) + ": too many entries");
    return *v;
  }

 private:
  template <typename T>
  static T required(const char* key, const std::optional<T>& dflt) {
    if (!dflt) throw FieldError(std::string(key) + ": missing");
    return *dflt;
  }
  static std::string fmt(double x) {
    std::string s = std::to_string(x);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  const nlohmann::json& object_;
};

/// A list of status names (kStatusNames, at most `max_entries` entries, repeats allowed) as each name
/// once in kStatusNames order. Throws FieldError naming `key`.
inline std::vector<std::string> read_status_names(const nlohmann::json& list, const char* key,
                                                  std::size_t max_entries) {
  if (!list.is_array()) throw FieldError(std::string(key) + ": expected an array of status names");
  if (list.size() > max_entries) throw FieldError(std::string(key) + ": too many entries");
  std::array<bool, kStatusNames.size()> named{};
  for (const auto& v : list) {
    std::size_t k = 0;
    while (k < kStatusNames.size() && !(v.is_string() && v.get<std::string>() == kStatusNames[k])) ++k;
    if (k == kStatusNames.size())
      throw FieldError(std::string(key) +
                       ": expected status names (correct, incorrect, unbonded, single, single_bonded)");
    named[k] = true;
  }
  std::vector<std::string> out;
  for (std::size_t k = 0; k < named.size(); ++k)
    if (named[k]) out.emplace_back(kStatusNames[k]);
  return out;
}

/// Parses `text` as one JSON object with a string "type" and calls read(type, reader). Turns every
/// failure into a ParseResult error; never throws.
template <typename Message, typename Read>
ParseResult<Message> parse_with(std::string_view text, Read read) {
  ParseResult<Message> result;
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    result.error = {"bad_json", "message is not valid JSON"};
    return result;
  }
  if (!j.is_object()) {
    result.error = {"bad_message", "message must be a JSON object"};
    return result;
  }
  auto t = j.find("type");
  if (t == j.end() || !t->is_string()) {
    result.error = {"bad_message", "message has no string \"type\""};
    return result;
  }
  const std::string type = t->get<std::string>();
  try {
    FieldReader reader(j);
    result.message = read(type, reader);
  } catch (const UnknownType& e) {
    result.error = {"unknown_type", e.what()};
  } catch (const ImageTooLarge& e) {
    result.error = {"image_too_large", type.substr(0, 64) + ": " + e.what()};
  } catch (const FieldError& e) {
    result.error = {"bad_message", type.substr(0, 64) + ": " + e.what()};
  } catch (const nlohmann::json::exception& e) {
    result.error = {"bad_message", type.substr(0, 64) + ": " + e.what()};
  }
  return result;
}

}  // namespace synopset::protocol
