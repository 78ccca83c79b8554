#include "synopset/net/dataset.hpp"

#include <spdlog/spdlog.h>

#include <utility>

#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {
namespace fs = std::filesystem;
Dataset::Dataset(DatasetFiles files, DatasetOptions options)
    : files_(std::move(files)), options_(std::move(options)) {}

std::shared_ptr<Dataset> Dataset::failed(DatasetFiles files, const std::string& error) {
  DatasetOptions none;
  none.budget = nullptr;  // it runs nothing
  auto d = std::make_shared<Dataset>(std::move(files), none);
  d->started_ = true;  // nothing to load
  d->progress_.phase = DatasetProgress::Phase::failed;
  d->progress_.indexing = false;
  d->progress_.error = public_error(error);
  spdlog::error("dataset {}: {}", d->id(), error);
  return d;
}

Dataset::~Dataset() {
  stopping_ = true;
  if (loader_.valid()) loader_.wait();
  {
    std::unique_lock lock(tasks_mutex_);
    tasks_cv_.wait(lock, [this] { return index_tasks_ == 0; });
  }
  std::shared_ptr<analysis::SynopBondTable> table;
  {
    std::lock_guard lock(mutex_);
    table = table_;
  }
  if (table) table->stop();
}

void Dataset::start() {
  if (started_.exchange(true)) return;
  auto task = std::make_shared<std::packaged_task<void()>>([this] { load(); });
  loader_ = task->get_future();
  options_.budget->post([task] { (*task)(); });
}

void Dataset::load() {
  if (stopping_) return;  // destroyed before its turn came
  try {
    trajectory::StoreOptions so;
    so.cache_dir = options_.cache_dir;
    so.budget = options_.budget;
    so.initial_index_bytes = options_.initial_index_bytes;
    index_start_ = std::chrono::steady_clock::now();
    const auto size = fs::file_size(files_.trajectory);
    const std::uint64_t first_pass =
        options_.initial_index_bytes > 0 ? std::min(size, options_.initial_index_bytes) : size;
    so.progress = [this, size, first_pass](double fraction) {
      if (ready_) return;  // the index steps report bytes themselves (note_index)
      std::lock_guard lock(mutex_);
      progress_.file_bytes = size;
      progress_.index_bytes = static_cast<std::uint64_t>(fraction * static_cast<double>(first_pass));
      progress_.index_fraction = size ? static_cast<double>(progress_.index_bytes) / size : 1.0;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - index_start_).count();
      progress_.index_per_second = s > 0 ? progress_.index_bytes / s : 0.0;
      progress_.index_eta_s = fraction > 0 ? s * (1.0 - fraction) / fraction : 0.0;
    };
    store_options_ = so;
    // Topology, store (index), model, design and scene template: the scene pipeline's one loader.
    std::vector<std::string> warnings;
    auto source = scene::Source::load(source_files(files_, options_.model), so, warnings);
    for (const auto& w : warnings) spdlog::warn("dataset {}: {}", id(), w);
    auto store = source->store();
    const bool more = !store->index_complete();
    {
      std::lock_guard lock(mutex_);
      source_ = source;
      store_ = store;
      design_provisional_ = more && files_.design.empty();
      provisional_frames_ = store->frame_count();
    }
    indexing_ = more;
    note_index(*store);
    analysis::BondTableOptions bo;
    bo.settings = settings();
    bo.budget = options_.budget;
    bo.cache_dir = options_.cache_dir;
    auto table = std::make_shared<analysis::SynopBondTable>(*store, topology(), design(), bo);
    if (!table->cache_warning().empty()) spdlog::warn("dataset {}: {}", id(), table->cache_warning());
    {
      std::lock_guard lock(mutex_);
      table_ = table;
      progress_.phase = DatasetProgress::Phase::ready;
      // With the phase, under the lock: wait_ready() wakes on the phase and must then see ready_.
      ready_ = true;
    }
    if (!stopping_) table->start();
    spdlog::info(
        "dataset {}: {} nucleotides, {} strands, {} frames{}, design {}", id(), topology().size(),
        topology().strand_count(), store->frame_count(),
        more ? " of about " + std::to_string(progress().frames_expected) + " (indexing the rest)" : "",
        design_source());
    if (more) post_index_step();
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    progress_.phase = DatasetProgress::Phase::failed;
    progress_.indexing = false;
    progress_.error = public_error(e.what());
    spdlog::error("dataset {}: {}", id(), e.what());
  }
  ready_cv_.notify_all();
}

// One index step per task of the reader (or, without one, of the budget, where each step queues the next
// behind the tasks posted meanwhile: the table's batches, other datasets' work). On the reader a step
// scans serially and its cold reads hold no worker of the budget: the table computes the frames indexed
// so far, from the page cache, while the next step waits on the disk.
void Dataset::post_index_step() {
  {
    std::lock_guard lock(tasks_mutex_);
    if (stopping_) return;
    ++index_tasks_;
  }
  auto& runner = options_.reader ? *options_.reader : *options_.budget;
  runner.post([this] {
    index_step();
    std::lock_guard lock(tasks_mutex_);
    --index_tasks_;
    tasks_cv_.notify_all();
  });
}

void Dataset::index_step() {
  if (stopping_) return;
  std::lock_guard index_lock(index_mutex_);
  try {
    if (const auto n = take_in_changes(options_.index_step_bytes, options_.reader.get()); n > 0)
      spdlog::debug("dataset {}: {} more frames indexed", id(), n);
    if (!store()->index_complete()) return post_index_step();
    finish_source();
    spdlog::info("dataset {}: indexed, {} frames, design {}", id(), frame_count(), design_source());
  } catch (const std::exception& e) {
    stop_indexing(e.what());
  }
  indexing_ = false;
  note_index(*store());
}

// The rest of the file cannot be indexed (e.g. a malformed frame): the frames before it stay served.
void Dataset::stop_indexing(const std::string& why) {
  refresh_error_ = why;  // refresh() then reports it again only when it changes
  spdlog::warn("dataset {}: indexing stopped: {} (serving the {} frames before it)", id(), why,
               frame_count());
  set_phase(progress().phase, public_error(why));
}

// With the index complete, what was chosen from its first part is chosen again from all frames: the
// inferred design (SPEC §2: the first and last 1 % of frames) and the frame that stands for the design's
// structure (world frame, generated layouts). When either changed, a new scene source replaces the old;
// only other pairs make a new table (its counts depend on the pairs alone).
void Dataset::finish_source() {
  const auto old = source();
  bool provisional = false;
  {
    std::lock_guard lock(mutex_);
    provisional = design_provisional_;
  }
  const auto& st = *old->store();
  const bool same_candidates = analysis::design_candidate_frames(st.frame_count()) ==
                               analysis::design_candidate_frames(provisional_frames_);
  // A design configuration is its own structure; otherwise the structure came from the candidates.
  std::shared_ptr<const scene::Source> next = old;
  if (old->design().source != "configuration" && (provisional || !same_candidates)) {
    analysis::Design design =
        provisional ? analysis::infer_design(st, old->topology(), old->settings()) : old->design();
    std::vector<std::string> warnings;  // the same as load()'s, logged then
    next = scene::Source::with_design(*old, std::move(design), store_options_, warnings);
    if (next->design().partner == old->design().partner && next->design().source == old->design().source &&
        next->scene_template().design_positions == old->scene_template().design_positions)
      next = old;  // the same choice: keep the source the streams already draw from
  }
  const bool same_pairs = next->design().partner == old->design().partner;
  {
    std::lock_guard lock(mutex_);
    design_provisional_ = false;
    if (next != old) retired_.push_back(std::exchange(source_, next));
  }
  if (next == old) return;
  if (!same_pairs) replace_table();
  spdlog::info("dataset {}: with every frame indexed: design {} (was {}){}", id(), next->design().source,
               old->design().source, same_pairs ? "" : "; SynopBond table recomputed");
}

bool Dataset::wait_ready(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_cv_.wait_for(lock, timeout, [this] { return progress_.phase != DatasetProgress::Phase::indexing; });
  return ready_;
}

std::size_t Dataset::refresh() {
  if (!ready_ || check_gone() || indexing_) return 0;
  std::lock_guard index_lock(index_mutex_);
  try {
    return take_in_changes(0);
  } catch (const std::exception& e) {
    on_refresh_error(e.what());
    return 0;
  }
}

// The store's refresh (at most max_bytes more indexed; 0: to the end), the table following it.
std::size_t Dataset::take_in_changes(std::uint64_t max_bytes, parallel::ThreadBudget* scan) {
  auto st = store();
  const std::size_t before = st->frame_count();
  // The old table must not read or file frames through the new index: it stops first.
  const trajectory::RefreshResult result = st->refresh(
      [this] {
        if (auto t = table()) t->stop();
      },
      max_bytes, scan);
  note_index(*st);
  set_phase(DatasetProgress::Phase::ready, "");
  if (!refresh_error_.empty() && !result.reindexed) {  // indexable again as it was: count it again
    spdlog::info("dataset {}: {} can be read again", id(), files_.trajectory.string());
    replace_table();
  }
  refresh_error_.clear();
  if (result.reindexed) {
    replace_table();
    spdlog::warn("dataset {}: {}: {}; {} frames (was {}), SynopBond table recomputed", id(),
                 files_.trajectory.string(), result.warning, st->frame_count(), before);
    return 0;
  }
  if (result.new_frames > 0) table()->update();
  return result.new_frames;
}

// A fresh table over the store's current index (the old one is stopped and dropped).
void Dataset::replace_table() {
  analysis::BondTableOptions bo;
  bo.settings = settings();
  bo.budget = options_.budget;
  bo.cache_dir = options_.cache_dir;
  auto st = store();
  if (auto old = table()) old->abandon();
  auto table = std::make_shared<analysis::SynopBondTable>(*st, topology(), design(), bo);
  if (!table->cache_warning().empty()) spdlog::warn("dataset {}: {}", id(), table->cache_warning());
  std::shared_ptr<analysis::SynopBondTable> old;
  {
    std::lock_guard lock(mutex_);
    old = std::exchange(table_, table);
    events_frames_ = static_cast<std::size_t>(-1);
  }
  table->start();
}

// The file changed but cannot be indexed again (e.g. a rewritten frame header): the old index stays, so
// the frames it names are computed again from the bytes now there, once per distinct error.
void Dataset::on_refresh_error(const std::string& what) {
  if (what == refresh_error_) return;
  refresh_error_ = what;
  spdlog::warn("dataset {}: refresh: {} (serving the frames indexed before; SynopBond table recomputed)",
               id(), what);
  set_phase(DatasetProgress::Phase::ready, public_error(what));
  try {
    replace_table();
  } catch (const std::exception& e) {
    spdlog::error("dataset {}: recomputing the SynopBond table: {}", id(), e.what());
  }
}

// A deleted trajectory: still served from the open file, marked `gone` until a file is back at the path.
bool Dataset::check_gone() {
  std::error_code ec;
  const bool gone = !fs::exists(files_.trajectory, ec) && !ec;
  const bool was_gone = progress().phase == DatasetProgress::Phase::gone;
  if (gone && !was_gone) {
    spdlog::warn("dataset {}: {} was deleted; serving the frames indexed before (status gone)", id(),
                 files_.trajectory.string());
    set_phase(DatasetProgress::Phase::gone,
              public_error(files_.trajectory.string() + ": the trajectory was deleted"));
  } else if (!gone && was_gone) {
    spdlog::info("dataset {}: {} is back", id(), files_.trajectory.string());
  }
  return gone;
}

void Dataset::set_phase(DatasetProgress::Phase phase, const std::string& warning) {
  std::lock_guard lock(mutex_);
  progress_.phase = phase;
  progress_.warning = warning;
}

void Dataset::note_index(const trajectory::TrajectoryStore& st) {
  const bool more = indexing_;
  const std::uint64_t file = st.file_bytes(), done = st.indexed_bytes();
  const std::size_t frames = st.frame_count();
  const std::uint64_t first = frames > 0 ? st.frame_span(0).end - st.frame_span(0).begin : 0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - index_start_).count();
  std::lock_guard lock(mutex_);
  auto& p = progress_;
  p.indexing = more;
  p.file_bytes = file;
  p.index_bytes = more ? done : file;
  p.index_fraction = more && file > 0 ? static_cast<double>(done) / file : 1.0;
  if (more) p.index_per_second = s > 0 ? done / s : 0.0;
  p.index_eta_s = more && p.index_per_second > 0 ? (file - done) / p.index_per_second : 0.0;
  p.frames_expected = more && first > 0 ? std::max<std::size_t>(frames, file / first) : 0;
}

std::string Dataset::design_source() const {
  std::lock_guard lock(mutex_);
  if (!source_) return {};
  if (!design_provisional_) return source_->design().source;
  return source_->design().source + " (provisional: from the first " + std::to_string(provisional_frames_) +
         " frames, inferred again once the file is indexed)";
}

std::shared_ptr<const scene::Source> Dataset::source() const {
  std::lock_guard lock(mutex_);
  return source_;
}

DatasetProgress Dataset::progress() const {
  std::shared_ptr<analysis::SynopBondTable> t;
  DatasetProgress p;
  {
    std::lock_guard lock(mutex_);
    p = progress_;
    t = table_;
  }
  if (t) p.bonds = t->progress();
  if (p.indexing) p.bonds.complete = false;  // more frames to come
  if (!p.bonds.error.empty()) p.bonds.error = public_error(p.bonds.error);
  return p;
}

bool Dataset::bonds_complete() const {
  const auto t = table();
  return t && t->complete() && !progress().indexing;
}

std::shared_ptr<trajectory::TrajectoryStore> Dataset::store() const {
  std::lock_guard lock(mutex_);
  return store_;
}

std::shared_ptr<analysis::SynopBondTable> Dataset::table() const {
  std::lock_guard lock(mutex_);
  return table_;
}

std::size_t Dataset::frame_count() const {
  auto s = store();
  return s ? s->frame_count() : 0;
}

std::int64_t Dataset::step(std::size_t frame) const {
  auto s = store();
  return s && frame < s->frame_count() ? s->step(frame) : 0;
}

analysis::FrameBonds Dataset::frame_bonds(std::size_t frame) const {
  trajectory::Frame f;
  store()->read_frame(frame, f);
  return analysis::analyse_frame(topology(), design(), f, static_cast<std::int64_t>(frame), settings());
}

std::vector<analysis::Event> Dataset::events() const {
  auto t = table();
  if (!t) return {};
  const std::size_t done = t->frames_done();
  {
    std::lock_guard lock(mutex_);
    if (done == events_frames_) return events_;
  }
  auto ev = analysis::find_events(t->snapshot());
  std::lock_guard lock(mutex_);
  events_ = ev;
  events_frames_ = done;
  return ev;
}

std::vector<int> Dataset::strand_lengths() const {
  std::vector<int> out;
  for (const auto& s : topology().strands) out.push_back(static_cast<int>(s.nucleotides.size()));
  return out;
}

}  // namespace synopset::net
