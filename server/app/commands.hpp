#pragma once
#include <CLI/CLI.hpp>

#include <memory>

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

/// Each registers one subcommand on the application; the callback runs it and sets the exit status.
void add_info_command(CLI::App& app, int& exit_code);
void add_serve_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_bonds_command(CLI::App& app, int& exit_code);
void add_demo_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);
void add_video_command(CLI::App& app, int& exit_code);

}  // namespace synopset::app
