// `synopset bonds`: the SynopBond table of a trajectory as CSV or JSON, optionally every frame's pairs.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include <nlohmann/json.hpp>

#include "bond_files.hpp"
#include "commands.hpp"
#include "synopset/analysis/design.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/analysis/occupancy.hpp"
#include "synopset/analysis/synopbond_rows.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::app {
namespace {

namespace an = synopset::analysis;
namespace tr = synopset::trajectory;

struct BondsArgs {
  std::string topology, trajectory, design, model, format = "csv", pairs_out, bond_analysis, synopframe,
                                                   design_out, occupancy, occupancy_overlay;
  CommonOptions common;
};

an::PairingSettings settings_for(const BondsArgs& args) {
  an::PairingSettings s;
  s.model = an::select_model(args.model, std::filesystem::path(args.trajectory).parent_path());
  return s;
}

// Progress on stderr, only once a run has taken more than a second.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(const char* label) : label_(label) {}
  void operator()(const an::BondProgress& p) {
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) && !printed_) return;
    if (!p.complete && printed_ &&
        now - last_ < (tty_ ? std::chrono::milliseconds(200) : std::chrono::seconds(5)))
      return;
    last_ = now;
    printed_ = true;
    std::fprintf(stderr, "%s%s: %5.1f %% (%zu/%zu frames), %.0f frames/s, ETA %.0f s%s", tty_ ? "\r" : "",
                 label_, 100.0 * p.fraction, p.done, p.total, p.frames_per_second, p.eta_s,
                 tty_ && !p.complete ? "" : "\n");
  }

 private:
  const char* label_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  bool printed_ = false;
  bool tty_ = ::isatty(STDERR_FILENO) != 0;
};

void write_json(const an::SynopBondTable& table, std::ostream& out) {
  const auto quoted = [](std::string_view v) { return nlohmann::json(std::string(v)).dump(); };
  out << "{\"strands\":" << table.strand_count()
      << ",\"strand_lengths\":" << nlohmann::json(table.strand_lengths()).dump()
      << ",\"design_source\":" << quoted(table.design().source)
      << ",\"model\":" << quoted(an::to_string(table.settings().model)) << ",\"frames\":";
  an::write_synopbond_json_rows(table, 0, table.frames_total(), out);
  out << "}\n";
}

// The files of --pairs-out, --bond-analysis and --synopframe, opened (so that a bad path fails before
// the table is computed); written later in one pass over the trajectory.
std::vector<std::unique_ptr<FrameSink>> requested_files(const BondsArgs& args,
                                                        const tr::TrajectoryStore& store,
                                                        const tr::Topology& top,
                                                        const an::SynopBondTable& table) {
  std::vector<std::unique_ptr<FrameSink>> sinks;
  if (!args.pairs_out.empty()) sinks.push_back(pairs_out_sink(args.pairs_out));
  if (!args.bond_analysis.empty()) {
    BondFileMeta meta{args.topology, args.trajectory, table.design().source, table.settings().model,
                      store.frame_count()};
    if (meta.frames > 0) {
      meta.first_step = store.step(0);
      meta.last_step = store.step(meta.frames - 1);
    }
    sinks.push_back(bond_analysis_sink(args.bond_analysis, table.design(), std::move(meta)));
  }
  if (!args.synopframe.empty()) sinks.push_back(synopframe_sink(args.synopframe, top, table.design()));
  return sinks;
}

// A file of --occupancy / --occupancy-overlay, opened before anything is computed.
std::unique_ptr<std::ofstream> open_output(const std::string& path) {
  if (path.empty()) return nullptr;
  auto out = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*out) throw an::AnalysisError(path + ":0: cannot write file");
  return out;
}

void finish_output(std::ofstream& out, const std::string& path) {
  out << "\n";
  if (!out.flush()) throw an::AnalysisError(path + ":0: write failed");
}

// --occupancy (all frames; the wrong partners need one more pass over the trajectory) and
// --occupancy-overlay (from the table's per-nucleotide store).
void write_occupancy_files(const BondsArgs& args, const tr::TrajectoryStore& store, const tr::Topology& top,
                           const an::SynopBondTable& table, std::ofstream* full, std::ofstream* overlay) {
  const std::size_t frames = table.frames_total();
  if (frames == 0) return;
  if (overlay) {
    an::write_occupancy_overlay(an::occupancy_fractions(*table.occupancy(0, frames, frames)), *overlay);
    finish_output(*overlay, args.occupancy_overlay);
  }
  if (!full) return;
  an::WrongPartners wrong(top.size());
  an::Occupancy o = an::occupancy_fractions(an::count_occupancy(store, top, table.design(), table.settings(),
                                                                0, frames, *args.common.budget(), &wrong));
  o.wrong_partner = wrong.most_frequent();
  if (std::filesystem::path(args.occupancy).extension() == ".csv") {
    an::write_occupancy_csv(o, *full);
    if (!full->flush()) throw an::AnalysisError(args.occupancy + ":0: write failed");
    return;
  }
  const nlohmann::json meta = {{"dataset", args.trajectory},
                               {"topology", args.topology},
                               {"from", 0},
                               {"to", frames},
                               {"steps", {store.step(0), store.step(frames - 1)}},
                               {"model", std::string(an::to_string(table.settings().model))},
                               {"design_source", table.design().source},
                               {"units", "fraction of frames in [from, to)"}};
  an::write_occupancy_json(o, *full, meta.dump());
  finish_output(*full, args.occupancy);
}

int run_bonds(const BondsArgs& args) {
  try {
    const tr::Topology top = tr::read_topology(args.topology);
    auto store = tr::TrajectoryStore::open(args.trajectory, top.size(), store_options(args.common));
    if (auto w = store->tail_warning(); !w.empty())
      std::cerr << args.trajectory << ": warning: " << w << "\n";
    const an::PairingSettings settings = settings_for(args);
    an::Design design = args.design.empty() ? an::infer_design(*store, top, settings)
                                            : an::load_design(args.design, top, settings);
    if (!args.design_out.empty()) write_design_pairs(args.design_out, design);
    ProgressPrinter printer("bonds");
    an::BondTableOptions options;
    options.settings = settings;
    options.budget = args.common.budget();
    options.cache_dir = args.common.cache_dir;
    options.progress = [&printer](const an::BondProgress& p) { printer(p); };
    an::SynopBondTable table(*store, top, std::move(design), options);
    if (!table.cache_warning().empty()) std::cerr << "warning: " << table.cache_warning() << "\n";
    const auto files = requested_files(args, *store, top, table);
    const auto occupancy = open_output(args.occupancy), overlay = open_output(args.occupancy_overlay);
    table.run();
    std::ios::sync_with_stdio(false);
    if (args.format == "json")
      write_json(table, std::cout);
    else
      an::write_synopbond_csv(table, 0, table.frames_total(), std::cout);
    std::cout.flush();
    if (!files.empty()) {
      ProgressPrinter files_printer("bond files");
      write_frame_files(*store, top, settings, *args.common.budget(), files,
                        [&files_printer](const an::BondProgress& p) { files_printer(p); });
    }
    write_occupancy_files(args, *store, top, table, occupancy.get(), overlay.get());
    return std::cout ? 0 : 1;
  } catch (const tr::ParseError& e) {
    std::cerr << e.what() << "\n";
  } catch (const an::AnalysisError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "bonds: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace

void add_bonds_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BondsArgs>();
  auto* cmd =
      app.add_subcommand("bonds", "Print the SynopBond table: bonded nucleotides per strand and frame");
  cmd->add_option("topology", args->topology, "oxDNA topology (classic or 5->3 format)")->required();
  cmd->add_option("trajectory", args->trajectory, "oxDNA trajectory (9 or 15 columns)")->required();
  cmd->add_option("--design", args->design,
                  "Design: pairs file, .dance file or design configuration (kind read from the content); "
                  "default: inferred from the first/last frames");
  cmd->add_option("--model", args->model,
                  "oxdna2 or oxdna1 (default: from the dataset's input* file, else oxdna2)")
      ->check(CLI::IsMember({"oxdna2", "oxdna1"}));
  cmd->add_option("--format", args->format, "csv (default) or json")->check(CLI::IsMember({"csv", "json"}));
  cmd->add_option("--pairs-out", args->pairs_out,
                  "Also write every frame's pairs: '# step N' then 'i j' lines");
  cmd->add_option("--design-out", args->design_out,
                  "Also write the design used (given or inferred) as a pairs file: 'i j' lines, lower index "
                  "first, as the oxDNA analysis tools read it");
  cmd->add_option("--bond-analysis", args->bond_analysis,
                  "Also write the oxDNA analysis tools' bond_analysis JSON: total_bonds, correct_bonds, "
                  "incorrect_bonds per frame (base pairs counted as that tool counts them), meta");
  cmd->add_option("--synopframe", args->synopframe,
                  "Also write SynopFrame's status trajectory: per frame 't = STEP', then per nucleotide "
                  "'2 PARTNER' correct, -2 incorrect, -1 single_bonded, 1 single, 0 unbonded");
  cmd->add_option(
      "--occupancy", args->occupancy,
      "Also write per nucleotide the fractions of frames correct, incorrect (incorrect or "
      "single_bonded) and bonded, and the most frequent wrong partner (-1 if none), as REST "
      "/occupancy?wrong_partner=true over all frames: JSON, or CSV for a .csv name (one more pass "
      "over the trajectory for the partners)");
  cmd->add_option("--occupancy-overlay", args->occupancy_overlay,
                  "Also write oxView's overlay {\"occupancy\": [...]}: per nucleotide the fraction of frames "
                  "bonded to its design partner");
  add_common_options(*cmd, args->common);
  cmd->callback([args, &exit_code] { exit_code = run_bonds(*args); });
}

}  // namespace synopset::app
