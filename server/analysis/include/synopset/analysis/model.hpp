#pragma once
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace synopset::analysis {

/// The oxDNA model version. It selects the HB well depth and the backbone site (SPEC §2, §3).
enum class Model { oxdna2, oxdna1 };

/// How base pairs are decided. Defaults reproduce oxDNA's own pair lists and the SynopSet data.
struct PairingSettings {
  Model model = Model::oxdna2;
  /// false (default): average-sequence well depth; true: A-T / G-C strengths of the model.
  bool sequence_dependent = false;
};

/// An analysis cannot run on its input (RNA topology, design that does not fit the topology, ...).
/// what() reads "file:line: message" where a file applies, else the message alone.
class AnalysisError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "oxdna2" or "oxdna1".
std::string_view to_string(Model model);
/// Parses "oxdna2" / "oxdna1" (also "DNA2" / "DNA", case-insensitive); nullopt otherwise.
std::optional<Model> parse_model(std::string_view text);

/// Reads `interaction_type` from an oxDNA input file: DNA / DNA_nomesh -> oxdna1, DNA2 / DNA2_nomesh ->
/// oxdna2. Returns nullopt when the file has no interaction_type line. Throws AnalysisError
/// ("file:line: ...") for RNA or unknown interaction types and when the file cannot be read.
std::optional<Model> model_from_input_file(const std::filesystem::path& path);

/// Looks through the files named `input*` in `dir` (sorted by name; empty means the current directory)
/// and returns the model of the first that names an interaction_type; nullopt when there is none.
/// Throws like model_from_input_file.
std::optional<Model> model_from_directory(const std::filesystem::path& dir);

/// The model a run uses (SPEC §3), the one rule of every subcommand and dataset: `requested` when not
/// empty (a --model flag or a manifest's "model", spelled as parse_model accepts), else the first
/// `input*` file in `dir` that names one, else oxdna2. Throws AnalysisError for an unknown `requested`
/// and like model_from_directory.
Model select_model(std::string_view requested, const std::filesystem::path& dir);

/// HB well depth eps (oxDNA units) for bases of types p and q under `settings` (hbond.md).
double hb_well_depth(const PairingSettings& settings, int type_p, int type_q);

/// Backbone site of a nucleotide: r - 0.34 a1 + 0.3408 (a3 x a1) for oxDNA2, r - 0.4 a1 for oxDNA1.
glm::dvec3 backbone_site(Model model, const glm::dvec3& r, const glm::dvec3& a1, const glm::dvec3& a3);

/// Hydrogen-bonding (base) site r + 0.4 a1, the same in both models.
inline glm::dvec3 hb_site(const glm::dvec3& r, const glm::dvec3& a1) {
  return r + 0.4 * a1;
}

}  // namespace synopset::analysis
