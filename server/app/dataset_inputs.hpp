#pragma once
// The data a command reads, named as `serve` names it (a dataset directory) or by its two files.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "synopset/scene/source.hpp"

namespace synopset::app {

/// A command's dataset: its files and the name provenance gives it.
struct DatasetInputs {
  scene::SourceFiles files;
  std::string name;  ///< the dataset id of a directory (as `serve` gives it), else the trajectory path
  std::vector<int>
      strand_order;  ///< a directory's manifest strand order (1-based ids); empty: topology order
};

/// What a command's options replace in the files its inputs name (non-empty values only).
struct FileOverrides {
  std::string design, layout2d, layout3d, model;
};

/// Adds --design and --model to a subcommand, and with `layouts` --layout2d and --layout3d.
void add_file_overrides(CLI::App& cmd, FileOverrides& o, bool layouts = true);

/// Replaces the files that `o` names.
void apply_overrides(const FileOverrides& o, scene::SourceFiles& files);

/// Adds the positional `DATASET_DIR | TOPOLOGY TRAJECTORY` (one or two values) to a subcommand.
void add_dataset_inputs(CLI::App& cmd, std::vector<std::string>& inputs);

/// Resolves the positional values: one directory is found as `serve` finds it (net::discover_dataset:
/// dataset.json, else files by extension; manifest paths may leave the directory), two are the topology and
/// the trajectory (input* files looked for beside the trajectory). Throws net::DatasetError or
/// std::invalid_argument with the reason.
DatasetInputs resolve_dataset_inputs(const std::vector<std::string>& inputs);

/// `--frame` as an index into the source's trajectory; std::invalid_argument naming the trajectory and
/// its frame count when out of range.
std::size_t checked_frame(long long frame, const scene::Source& source);

}  // namespace synopset::app
