#pragma once
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "synopset/scene/source.hpp"

#include "synopset/parallel/thread_budget.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::app {

/// Options every subcommand takes (SPEC §5).
struct CommonOptions {
  std::string cache_dir;  ///< empty: the default cache location
  int threads = 0;        ///< --threads: workers for all of the command's parallel work, 0: one per core
  /// The command's one thread budget of `threads` workers, made on first use (`serve` makes its own).
  std::shared_ptr<parallel::ThreadBudget> budget() const;

 private:
  mutable std::shared_ptr<parallel::ThreadBudget> budget_;
};

/// Adds --cache-dir and --threads to a subcommand.
void add_common_options(CLI::App& cmd, CommonOptions& common);

/// The trajectory store settings the common options ask for (on the command's budget).
trajectory::StoreOptions store_options(const CommonOptions& common);

/// The dataset files a command is given as its inputs: one DATASET_DIR, found as `serve` finds it (its
/// manifest's strand order goes to `strand_order`), or TOPOLOGY TRAJECTORY; then the --design,
/// --layout2d, --layout3d and --model options given (non-empty) replace what was found. Throws
/// net::DatasetError (a directory that cannot be served) or std::invalid_argument.
struct DatasetInputs {
  std::vector<std::string> inputs;
  std::string design, layout2d, layout3d, model;
};
scene::SourceFiles source_files(const DatasetInputs& in, std::vector<int>* strand_order = nullptr);
/// Adds the positional DATASET_DIR | TOPOLOGY TRAJECTORY and --design, --layout2d, --layout3d, --model.
void add_dataset_inputs(CLI::App& cmd, DatasetInputs& in);

/// Each registers one subcommand on the application; the callback runs it and sets the exit status.
void add_info_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_bonds_command(CLI::App& app, int& exit_code);
void add_demo_command(CLI::App& app, int& exit_code);
void add_video_command(CLI::App& app, int& exit_code);

}  // namespace synopset::app
