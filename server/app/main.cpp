#include <iostream>

#include "commands.hpp"

namespace synopset::app {
void add_common_options(CLI::App& cmd, CommonOptions& common) {
  cmd.add_option("--cache-dir", common.cache_dir,
                 "Directory for index and analysis caches (default: beside the "
                 "trajectory when writable, else $XDG_CACHE_HOME/synopset)");
  cmd.add_option("--threads", common.threads,
                 "Worker threads for all of the command's parallel work (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
}

std::shared_ptr<parallel::ThreadBudget> CommonOptions::budget() const {
  if (!budget_) budget_ = std::make_shared<parallel::ThreadBudget>(threads);
  return budget_;
}

trajectory::StoreOptions store_options(const CommonOptions& common) {
  trajectory::StoreOptions opts;
  opts.cache_dir = common.cache_dir;
  opts.budget = common.budget();
  return opts;
}
}  // namespace synopset::app

int main(int argc, char** argv) {
  CLI::App app{
      "SynopSet: explanatory analysis of oxDNA trajectories (render, bond statistics, streaming server)"};
  app.require_subcommand(1);
  int exit_code = 0;
  synopset::app::add_info_command(app, exit_code);
  synopset::app::add_serve_command(app, exit_code);
  synopset::app::add_render_command(app, exit_code);
  synopset::app::add_bonds_command(app, exit_code);
  synopset::app::add_demo_command(app, exit_code);
  synopset::app::add_export_command(app, exit_code);
  synopset::app::add_video_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exit_code;
}
