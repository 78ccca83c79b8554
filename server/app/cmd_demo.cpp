#include <iostream>
#include <memory>

#include "commands.hpp"
#include "synopset/demo/demo_writer.hpp"

namespace synopset::app {
namespace {

struct DemoArgs {
  std::string out_dir;
  std::string kind = "assembly";
  demo::DemoOptions options;
  CommonOptions common;
};

int run_demo(DemoArgs& args) {
  args.options.kind = args.kind == "disassembly" ? demo::Kind::kDisassembly : demo::Kind::kAssembly;
  args.options.budget = args.common.budget();
  try {
    const demo::DemoResult r = demo::write_demo(args.out_dir, args.options);
    if (r.nucleotides != args.options.nucleotides)
      std::cerr << "demo: the tile layout rounds " << args.options.nucleotides << " nucleotides to "
                << r.nucleotides << "\n";
    std::cerr << "demo: wrote " << r.frames << " frames of " << r.nucleotides << " nucleotides (" << r.strands
              << " strands), " << r.trajectory_bytes / 1e6 << " MB in " << r.seconds << " s ("
              << r.trajectory_bytes / 1e6 / (r.seconds > 0 ? r.seconds : 1) << " MB/s) to " << args.out_dir
              << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "demo: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_demo_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DemoArgs>();
  auto* cmd = app.add_subcommand("demo",
                                 "Write a synthetic dataset: an ideal B-DNA origami-like tile assembling or "
                                 "disassembling, with topology, trajectory, design pairs and layouts");
  cmd->add_option("out_dir", args->out_dir, "Output directory (created)")->required();
  cmd->add_option("--nucleotides", args->options.nucleotides, "Target size (rounded to the tile layout)")
      ->check(CLI::Range(std::size_t{64}, std::size_t{50'000'000}))
      ->capture_default_str();
  cmd->add_option("--frames", args->options.frames, "Number of frames")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100'000'000}))
      ->capture_default_str();
  cmd->add_option("--kind", args->kind, "Scripted process")
      ->check(CLI::IsMember({"assembly", "disassembly"}))
      ->capture_default_str();
  cmd->add_flag(
      "--compress", args->options.compress,
      "Write the trajectory as oxDNA's compressed format (trajectory.zst.dat: an 8-byte header, one "
      "zstd frame per configuration, level 3)");
  cmd->add_option("--seed", args->options.seed, "Random seed (same seed, same files)")->capture_default_str();
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_demo(*args); });
}

}  // namespace synopset::app
