#include "dataset_inputs.hpp"

#include <filesystem>
#include <stdexcept>

#include "synopset/net/dataset_files.hpp"

namespace synopset::app {

void add_dataset_inputs(CLI::App& cmd, std::vector<std::string>& inputs) {
  cmd.add_option("inputs", inputs,
                 "DATASET_DIR (found as `serve` finds it) or TOPOLOGY TRAJECTORY (oxDNA files)")
      ->required()
      ->expected(1, 2);
}

DatasetInputs resolve_dataset_inputs(const std::vector<std::string>& inputs) {
  DatasetInputs out;
  if (inputs.size() == 1) {
    if (!std::filesystem::is_directory(inputs[0]))
      throw std::invalid_argument("'" + inputs[0] +
                                  "' is not a directory: give DATASET_DIR or TOPOLOGY TRAJECTORY");
    const net::DatasetFiles files =
        net::discover_dataset(inputs[0], /*allow_outside_paths=*/true);  // the user's own files
    out.files = net::source_files(files);
    out.name = files.id;
    out.strand_order = files.strand_order;
    return out;
  }
  if (inputs.size() != 2) throw std::invalid_argument("give DATASET_DIR or TOPOLOGY TRAJECTORY");
  out.files.topology = inputs[0];
  out.files.trajectory = inputs[1];
  out.files.model_dir = std::filesystem::path(inputs[1]).parent_path();
  out.name = inputs[1];
  return out;
}

void add_file_overrides(CLI::App& cmd, FileOverrides& o, bool layouts) {
  cmd.add_option("--design", o.design, "Design: pairs file, .dance file or design configuration");
  if (layouts) {
    cmd.add_option("--layout2d", o.layout2d, "Schematic-2D layout (.finalShape); default: automatic");
    cmd.add_option("--layout3d", o.layout3d, "Schematic-3D layout (.finalShape3D); default: automatic");
  }
  cmd.add_option("--model", o.model, "oxdna2 or oxdna1 (default: from the dataset's input file, else oxdna2)")
      ->check(CLI::IsMember({"oxdna2", "oxdna1"}));
}

void apply_overrides(const FileOverrides& o, scene::SourceFiles& files) {
  if (!o.design.empty()) files.design = o.design;
  if (!o.layout2d.empty()) files.layout2d = o.layout2d;
  if (!o.layout3d.empty()) files.layout3d = o.layout3d;
  if (!o.model.empty()) files.model = o.model;
}

std::size_t checked_frame(long long frame, const scene::Source& source) {
  const std::size_t frames = source.store()->frame_count();
  if (frame < 0 || static_cast<std::size_t>(frame) >= frames)
    throw std::invalid_argument("--frame " + std::to_string(frame) +
                                " is out of range: " + source.files().trajectory.string() + " has " +
                                std::to_string(frames) + " frames (0-based)");
  return static_cast<std::size_t>(frame);
}

}  // namespace synopset::app
