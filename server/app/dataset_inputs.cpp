// The dataset a command reads: a dataset directory (as `serve` finds it) or a topology and a trajectory.
#include <filesystem>
#include <stdexcept>

#include "commands.hpp"
#include "synopset/net/dataset_files.hpp"

namespace synopset::app {

scene::SourceFiles source_files(const DatasetInputs& in, std::vector<int>* strand_order) {
  scene::SourceFiles f;
  if (in.inputs.size() == 1) {
    const net::DatasetFiles d = net::discover_dataset(in.inputs[0]);
    f.topology = d.topology;
    f.trajectory = d.trajectory;
    f.design = d.design;
    f.layout2d = d.layout2d;
    f.layout3d = d.layout3d;
    f.model = d.model;
    f.model_dir = d.dir;
    if (strand_order) *strand_order = d.strand_order;
  } else if (in.inputs.size() == 2) {
    f.topology = in.inputs[0];
    f.trajectory = in.inputs[1];
    f.model_dir = std::filesystem::path(in.inputs[1]).parent_path();
  } else {
    throw std::invalid_argument("give a dataset directory, or a topology and a trajectory");
  }
  if (!in.design.empty()) f.design = in.design;
  if (!in.layout2d.empty()) f.layout2d = in.layout2d;
  if (!in.layout3d.empty()) f.layout3d = in.layout3d;
  if (!in.model.empty()) f.model = in.model;
  return f;
}

void add_dataset_inputs(CLI::App& cmd, DatasetInputs& in) {
  cmd.add_option("inputs", in.inputs, "DATASET_DIR (as `serve` finds its files), or TOPOLOGY TRAJECTORY")
      ->required()
      ->expected(1, 2);
  cmd.add_option("--design", in.design, "Design: pairs file, .dance file or design configuration");
  cmd.add_option("--layout2d", in.layout2d, "Schematic-2D layout (.finalShape); default: automatic");
  cmd.add_option("--layout3d", in.layout3d, "Schematic-3D layout (.finalShape3D); default: automatic");
  cmd.add_option("--model", in.model,
                 "oxdna2 or oxdna1 (default: from the dataset's input file, else oxdna2)")
      ->check(CLI::IsMember({"oxdna2", "oxdna1"}));
}

}  // namespace synopset::app
