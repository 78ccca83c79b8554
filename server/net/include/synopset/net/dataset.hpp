#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/events.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/scene/source.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::net {

/// How datasets are opened.
struct DatasetOptions {
  std::filesystem::path cache_dir;  ///< empty: the default cache location (SPEC §3)
  /// Where loading, indexing and the SynopBond table run: `serve` gives all its datasets one budget of
  /// `--threads` workers (default: one worker per core).
  std::shared_ptr<parallel::ThreadBudget> budget = parallel::default_budget();
  std::string model;  ///< overrides the manifest and input* files when set
  bool allow_outside_paths =
      false;  ///< manifest paths may leave the dataset directory (`serve --allow-outside-paths`)
  /// Status colours of streams whose `hello` names no palette (`serve --palette`).
  renderer::Palette palette = renderer::Palette::standard;
};

/// Where a dataset's background work stands. `gone`: the trajectory was deleted while served; the frames
/// indexed before stay served from the open file until a file appears at the path again.
struct DatasetProgress {
  enum class Phase { indexing, ready, failed, gone };
  Phase phase = Phase::indexing;
  double index_fraction = 0.0;    ///< bytes indexed / file size while indexing
  double index_per_second = 0.0;  ///< bytes per second
  double index_eta_s = 0.0;
  analysis::BondProgress bonds;  ///< valid once ready
  std::string error;             ///< when failed: `basename:line: message`, no file text (public_error)
  std::string warning;           ///< the last refresh's problem in the same form, empty when none
};

/// One served dataset: its scene source (topology, trajectory store, design, colours, layouts, world
/// frame: scene::Source) and the SynopBond table computed in the background. start() returns at once;
/// indexing, the design and the table run as tasks on the options' budget, and the dataset plays as soon as its index
/// exists (ready()). refresh() takes in frames appended to a growing trajectory. All public members are
/// thread-safe; the objects returned by store()/table() stay valid while the Dataset lives (a
/// re-indexed file replaces them only under refresh(), which keeps the old ones alive through the
/// shared pointers handed out).
class Dataset {
 public:
  Dataset(DatasetFiles files, DatasetOptions options);
  /// A dataset that cannot be served (e.g. its directory has no trajectory): failed from the start with
  /// `error` (logged in full, published as public_error()); start() does nothing.
  static std::shared_ptr<Dataset> failed(DatasetFiles files, const std::string& error);
  ~Dataset();
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;

  /// Starts background loading (once).
  void start();
  /// Blocks until ready or failed, or the timeout passes; true when ready.
  bool wait_ready(std::chrono::milliseconds timeout);
  /// Takes in changes to the trajectory file and returns the number of frames appended (0 when not
  /// ready). Logs itself what else happened, once each: a re-index (shrunk, replaced or rewritten file:
  /// the table is stopped before the store is re-indexed, then made anew), a file that cannot be
  /// re-indexed (the table is recomputed over the frames still indexed), a deleted file (phase `gone`).
  /// Never throws.
  std::size_t refresh();

  const DatasetFiles& files() const { return files_; }
  const DatasetOptions& options() const { return options_; }
  const std::string& id() const { return files_.id; }
  bool ready() const { return ready_.load(); }
  DatasetProgress progress() const;

  // Valid only when ready():
  /// What scenes are built from (scene::SceneBuilder): the store, design, colours, layouts, world frame.
  std::shared_ptr<const scene::Source> source() const { return source_; }
  const trajectory::Topology& topology() const { return source_->topology(); }
  std::shared_ptr<trajectory::TrajectoryStore> store() const;
  std::shared_ptr<analysis::SynopBondTable> table() const;
  const analysis::Design& design() const { return source_->design(); }
  analysis::PairingSettings settings() const { return source_->settings(); }
  std::size_t frame_count() const;
  std::int64_t step(std::size_t frame) const;
  /// Pairs, statuses and strand counts of one frame (reads and analyses it). Throws ParseError.
  analysis::FrameBonds frame_bonds(std::size_t frame) const;
  /// Events of the computed prefix of the table (recomputed when the table has grown).
  std::vector<analysis::Event> events() const;
  /// Strand ids (1-based) and lengths.
  std::vector<int> strand_lengths() const;

 private:
  void load();
  bool check_gone();
  std::size_t take_in_changes();
  void replace_table();
  void on_refresh_error(const std::string& what);
  void set_phase(DatasetProgress::Phase phase, const std::string& warning);
  DatasetFiles files_;
  DatasetOptions options_;
  std::future<void> loader_;  // the load() task on the budget
  std::atomic<bool> started_{false}, ready_{false}, stopping_{false};
  mutable std::mutex mutex_;  // guards progress_, store_, table_, events cache
  DatasetProgress progress_;
  std::chrono::steady_clock::time_point index_start_;
  std::shared_ptr<const scene::Source> source_;  ///< set once by load(), before ready_
  std::shared_ptr<trajectory::TrajectoryStore> store_;
  std::shared_ptr<analysis::SynopBondTable> table_;
  mutable std::vector<analysis::Event> events_;
  mutable std::size_t events_frames_ = static_cast<std::size_t>(-1);
  std::string refresh_error_;  // the last refresh error logged (refresh() runs on one thread)
  std::condition_variable ready_cv_;
};

}  // namespace synopset::net
