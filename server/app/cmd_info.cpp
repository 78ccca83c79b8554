#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "synopset/trajectory/frame.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::app {
namespace {

struct InfoArgs {
  std::string topology, trajectory;
  bool quick = false;  // check only the first and the last frame
  CommonOptions common;
};

int run_info(const InfoArgs& args) {
  namespace tr = synopset::trajectory;
  try {
    const tr::Topology top = tr::read_topology(args.topology);
    auto store = tr::TrajectoryStore::open(args.trajectory, top.size(), store_options(args.common));
    if (auto w = store->tail_warning(); !w.empty())
      std::cerr << args.trajectory << ": warning: " << w << "\n";
    tr::Frame first;
    store->read_frame(0, first);
    if (args.quick) {
      tr::Frame last;
      store->read_frame(store->frame_count() - 1, last);
    } else {
      store->validate();  // every frame parses: rows == N, constant columns, finite
    }
    nlohmann::ordered_json lengths = nlohmann::ordered_json::array();
    for (const auto& s : top.strands) lengths.push_back(s.nucleotides.size());
    nlohmann::ordered_json out = {
        {"nucleotides", top.size()},
        {"strands", top.strand_count()},
        {"strand_lengths", lengths},
        {"frames", store->frame_count()},
        {"box", {first.box.x, first.box.y, first.box.z}},
        {"first_step", store->step(0)},
        {"last_step", store->step(store->frame_count() - 1)},
        {"columns", store->columns()},
    };
    std::cout << out.dump() << "\n";
    return 0;
  } catch (const tr::ParseError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {  // I/O errors
    std::cerr << args.trajectory << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<InfoArgs>();
  auto* cmd = app.add_subcommand("info", "Print a JSON summary of a topology and its trajectory");
  cmd->add_option("topology", args->topology, "oxDNA topology (classic or 5->3 format)")->required();
  cmd->add_option("trajectory", args->trajectory, "oxDNA trajectory (9 or 15 columns)")->required();
  cmd->add_flag("--quick", args->quick,
                "Parse only the first and the last frame (default: check every frame)");
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_info(*args); });
}

}  // namespace synopset::app
