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
  /// Bytes of an uncached trajectory indexed before the dataset is ready (0: the whole file): a large
  /// cold file plays at once, and the rest is indexed in steps of `index_step_bytes` (budget tasks, one
  /// at a time) while the frames indexed so far are served.
  std::uint64_t initial_index_bytes = std::uint64_t{256} << 20;
  std::uint64_t index_step_bytes = std::uint64_t{256} << 20;
  /// Where those steps run, each scanning its bytes serially: a cold file's reads wait on the disk there,
  /// while `budget`'s workers compute the SynopBond table of the frames just indexed (still in the page
  /// cache), so the file is read from the disk once. Null: on `budget`, scanning in parallel.
  std::shared_ptr<parallel::ThreadBudget> reader = parallel::default_reader();
};

/// Where a dataset's background work stands. `gone`: the trajectory was deleted while served; the frames
/// indexed before stay served from the open file until a file appears at the path again.
struct DatasetProgress {
  enum class Phase { indexing, ready, failed, gone };
  Phase phase = Phase::indexing;
  /// The index is still being built: before ready, and while a ready dataset indexes the rest of its
  /// file in steps (its frames are playable as the index reaches them). False once the index reached the
  /// end of the file, or stopped at a frame it cannot read (`warning` says which).
  bool indexing = true;
  std::uint64_t index_bytes = 0;  ///< bytes of the file indexed (complete frames)
  std::uint64_t file_bytes = 0;   ///< the file's size as the index last saw it
  double index_fraction = 0.0;    ///< index_bytes / file_bytes (1 once indexed)
  double index_per_second = 0.0;  ///< bytes per second
  double index_eta_s = 0.0;
  /// While indexing and ready: about how many frames the file holds (file bytes / bytes of frame 0, at
  /// least the frames indexed); 0 otherwise.
  std::size_t frames_expected = 0;
  analysis::BondProgress bonds;  ///< valid once ready
  std::string error;             ///< when failed: `basename:line: message`, no file text (public_error)
  std::string warning;           ///< the last refresh's problem in the same form, empty when none
};

/// One served dataset: its scene source (topology, trajectory store, design, colours, layouts, world
/// frame: scene::Source) and the SynopBond table computed in the background. start() returns at once;
/// loading, indexing and the table run as tasks on the options' budget. The dataset plays (ready()) once
/// the first `initial_index_bytes` are indexed; the rest is indexed in steps while it is served, the
/// table following the index. A design inferred before the whole file is indexed is provisional
/// (design_source() says so): once indexed it is inferred again and, when it differs, the scene source
/// and the table are replaced. refresh() takes in frames appended to a growing trajectory. All public
/// members are thread-safe; the objects returned by source()/store()/table() stay valid while the
/// Dataset lives (a replaced source or table stays alive through the shared pointers handed out, and the
/// references topology() and design() return stay valid for the Dataset's life).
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
  /// Never throws. Does nothing while the index is still being built (the index steps take in what
  /// was appended meanwhile); never runs at the same time as an index step.
  std::size_t refresh();

  const DatasetFiles& files() const { return files_; }
  const DatasetOptions& options() const { return options_; }
  const std::string& id() const { return files_.id; }
  bool ready() const { return ready_.load(); }
  DatasetProgress progress() const;

  // Valid only when ready():
  /// What scenes are built from (scene::SceneBuilder): the store, design, colours, layouts, world frame.
  /// Replaced (not changed) when a provisional design is replaced: compare pointers to notice.
  std::shared_ptr<const scene::Source> source() const;
  const trajectory::Topology& topology() const { return source()->topology(); }
  std::shared_ptr<trajectory::TrajectoryStore> store() const;
  std::shared_ptr<analysis::SynopBondTable> table() const;
  const analysis::Design& design() const { return source()->design(); }
  /// design().source, with " (provisional: ...)" while an inferred design awaits the whole index.
  std::string design_source() const;
  analysis::PairingSettings settings() const { return source()->settings(); }
  std::size_t frame_count() const;
  std::int64_t step(std::size_t frame) const;
  /// Pairs, statuses and strand counts of one frame (reads and analyses it). Throws ParseError.
  analysis::FrameBonds frame_bonds(std::size_t frame) const;
  /// Events of the computed prefix of the table (recomputed when the table has grown).
  std::vector<analysis::Event> events() const;
  /// Strand ids (1-based) and lengths.
  std::vector<int> strand_lengths() const;
  /// The SynopBond table holds every frame of the file: its table is complete and the index reached the
  /// end of the file (while the rest of a large file is indexed, the table can catch up with the frames
  /// indexed so far and still has more to count).
  bool bonds_complete() const;

 private:
  void load();
  void post_index_step();
  void index_step();
  void stop_indexing(const std::string& why);
  void note_index(const trajectory::TrajectoryStore& store);
  void finish_source();
  bool check_gone();
  std::size_t take_in_changes(std::uint64_t max_bytes, parallel::ThreadBudget* scan = nullptr);
  void replace_table();
  void on_refresh_error(const std::string& what);
  void set_phase(DatasetProgress::Phase phase, const std::string& warning);
  DatasetFiles files_;
  DatasetOptions options_;
  std::future<void> loader_;  // the load() task on the budget
  std::atomic<bool> started_{false}, ready_{false}, stopping_{false};
  std::atomic<bool> indexing_{false};  // ready, and index steps still to run
  std::mutex index_mutex_;             // one index pass at a time: an index step or refresh()
  std::mutex tasks_mutex_;             // guards index_tasks_
  std::condition_variable tasks_cv_;
  int index_tasks_ = 0;                     // index steps queued or running (the destructor waits for them)
  trajectory::StoreOptions store_options_;  // as the store was opened (set by load())
  mutable std::mutex
      mutex_;  // guards progress_, source_, retired_, design_provisional_, store_, table_, events
  DatasetProgress progress_;
  std::chrono::steady_clock::time_point index_start_;
  std::shared_ptr<const scene::Source> source_;  ///< set by load() before ready_; replaced by finish_source()
  /// Sources replaced by finish_source(): kept so that references from topology() and design() and the
  /// tables made over them stay valid.
  std::vector<std::shared_ptr<const scene::Source>> retired_;
  bool design_provisional_ = false;     // inferred from a part of the file
  std::size_t provisional_frames_ = 0;  // frames indexed when the provisional design was inferred
  std::shared_ptr<trajectory::TrajectoryStore> store_;
  std::shared_ptr<analysis::SynopBondTable> table_;
  mutable std::vector<analysis::Event> events_;
  mutable std::size_t events_frames_ = static_cast<std::size_t>(-1);
  std::string refresh_error_;  // the last refresh or index error logged (under index_mutex_)
  std::condition_variable ready_cv_;
};

}  // namespace synopset::net
