#include "synopset/analysis/model.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <vector>

#include <glm/geometric.hpp>

namespace synopset::analysis {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view to_string(Model model) {
  return model == Model::oxdna1 ? "oxdna1" : "oxdna2";
}

std::optional<Model> parse_model(std::string_view text) {
  const std::string s = lower(trim(text));
  if (s == "oxdna2" || s == "dna2") return Model::oxdna2;
  if (s == "oxdna1" || s == "dna") return Model::oxdna1;
  return std::nullopt;
}

std::optional<Model> model_from_input_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw AnalysisError(path.string() + ":0: cannot read oxDNA input file");
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view s = line;
    if (auto hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
    const auto eq = s.find('=');
    if (eq == std::string_view::npos || lower(trim(s.substr(0, eq))) != "interaction_type") continue;
    const std::string value = lower(trim(s.substr(eq + 1)));
    const std::string where = path.string() + ":" + std::to_string(number) + ": ";
    if (value == "dna2" || value == "dna2_nomesh") return Model::oxdna2;
    if (value == "dna" || value == "dna_nomesh") return Model::oxdna1;
    if (value.rfind("rna", 0) == 0)
      throw AnalysisError(where + "interaction_type " + value + ": RNA is not supported for pairing");
    throw AnalysisError(where + "unknown interaction_type '" + value + "' (expected DNA or DNA2)");
  }
  return std::nullopt;
}

std::optional<Model> model_from_directory(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> inputs;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("input", 0) == 0 && entry.is_regular_file(ec)) inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  for (const auto& p : inputs)
    if (auto m = model_from_input_file(p)) return m;
  return std::nullopt;
}

Model select_model(std::string_view requested, const std::filesystem::path& dir) {
  if (requested.empty()) return model_from_directory(dir).value_or(Model::oxdna2);
  if (auto m = parse_model(requested)) return *m;
  throw AnalysisError("unknown model '" + std::string(requested) + "' (expected oxdna2 or oxdna1)");
}

double hb_well_depth(const PairingSettings& settings, int type_p, int type_q) {
  const bool dna1 = settings.model == Model::oxdna1;
  // oxDNA's HYDR_EPS / HYDR_EPS_OXDNA2 are float literals; the sequence-dependent ones are read as double.
  if (!settings.sequence_dependent) return dna1 ? static_cast<double>(1.077f) : static_cast<double>(1.0678f);
  // Custom integer types are reduced to A/G/C/T modulo 4 (oxDNA's convention for custom bases).
  const int p = ((type_p % 4) + 4) % 4;
  const int q = ((type_q % 4) + 4) % 4;
  const bool gc = (p == 1 || p == 2) && (q == 1 || q == 2);
  if (dna1) return gc ? 1.243 : 0.893;
  return gc ? 1.23238 : 0.88537;
}

glm::dvec3 backbone_site(Model model, const glm::dvec3& r, const glm::dvec3& a1, const glm::dvec3& a3) {
  if (model == Model::oxdna1) return r - 0.4 * a1;
  return r - 0.34 * a1 + 0.3408 * glm::cross(a3, a1);
}

}  // namespace synopset::analysis
