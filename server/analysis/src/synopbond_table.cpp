#include "synopset/analysis/synopbond_table.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "bond_cache.hpp"
#include "count_store.hpp"
#include "occupancy_store.hpp"
#include "synopset/trajectory/hash.hpp"

namespace synopset::analysis {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kBatchFrames = 32;
constexpr std::size_t kPreviewBatch = 8;
constexpr std::size_t kPreviewMinFrames = 8192;  // no preview pass for shorter runs
constexpr std::size_t kPreviewFrames = 1024;
constexpr auto kReportInterval = std::chrono::milliseconds(200);
constexpr auto kSaveInterval = std::chrono::seconds(60);
constexpr std::uint64_t kAlgorithmVersion = 1;  // bump when the counts' meaning changes

std::uint64_t cache_key(const trajectory::Topology& top, const Design& design, const PairingSettings& s) {
  trajectory::Hasher h;
  h.word(kAlgorithmVersion);
  h.values(top.base_type);
  h.values(top.n3);
  h.values(top.n5);
  h.values(top.strand_of);
  h.values(design.partner);
  h.word(static_cast<std::uint64_t>(s.model));
  h.word(s.sequence_dependent ? 1 : 0);
  return h.value();
}

}  // namespace

// What one task needs to compute frames; kept between batches.
struct SynopBondTable::Scratch {
  explicit Scratch(const trajectory::Topology& top, const PairingSettings& s) : finder(top, s) {}
  PairFinder finder;
  trajectory::Frame frame;
  std::vector<Pair> pairs;
  std::vector<Status> status;
  std::vector<std::int32_t> scratch;
  StrandCounts counts;
};

struct SynopBondTable::State {
  State(std::size_t strands, bool narrow, std::size_t nucleotides, std::size_t chunk_frames)
      : counts(strands, narrow), occupancy(nucleotides, chunk_frames) {}
  detail::CountStore counts;
  detail::OccupancyStore occupancy;
  std::uint64_t key = 0;

  std::mutex mutex;  // scheduling, lifecycle, error
  std::condition_variable done_cv;
  bool running = false;     // between start() and stop()
  bool stopping = false;    // stop() or an error: no batch starts
  std::uint64_t epoch = 0;  // tasks posted under another epoch end at once (a stop() came between)
  int tasks = 0;            // tasks of this epoch queued or running
  int computing = 0;        // tasks inside a batch (they use the table)
  std::vector<std::unique_ptr<Scratch>> scratch;  // free per-task working storage
  bool preview_planned = false;
  std::vector<std::size_t> preview;
  std::size_t preview_next = 0;
  std::size_t seq_next = 0;
  std::size_t prefix = 0;  // frames [0, prefix) are all done
  std::string error;

  std::atomic<std::size_t> total{0}, done{0}, computed{0};
  std::atomic<std::size_t> settled{0};  // frames counted in the per-nucleotide store too
  Clock::time_point started = Clock::now();
  std::size_t computed_at_start = 0;

  // Hashes of the bytes of frames as they were counted (frame 0, chunk ends, the last frame; those of a
  // loaded cache): a cache is saved only up to such a frame and labelled with these, never with the
  // bytes a later rewrite put there.
  std::mutex hash_mutex;
  std::map<std::size_t, std::uint64_t> counted_hashes;

  std::mutex report_mutex;  // one progress callback / cache save at a time
  Clock::time_point last_report{}, last_save = Clock::now();
  std::size_t saved_frames = 0;
  std::size_t completion_reported = std::numeric_limits<std::size_t>::max();  // total at the last one
  // Under `mutex`: the total whose completion was reported (cache saved, progress called); wait() returns
  // only then, so that a table made next finds the cache.
  std::size_t completion_done = std::numeric_limits<std::size_t>::max();

  void record_hash(std::size_t frame, std::uint64_t hash) {
    std::lock_guard lock(hash_mutex);
    counted_hashes[frame] = hash;
  }
  /// The longest cache that can be saved of [0, bound): frames [0, result) ending at a chunk's end or
  /// at `total`, with the counted hashes of its first and last frames; 0 when there is none.
  std::size_t save_point(std::size_t bound, std::size_t total, std::uint64_t& head, std::uint64_t& last) {
    std::lock_guard lock(hash_mutex);
    const std::size_t chunk = occupancy.chunk_frames();
    const auto first = counted_hashes.find(0);
    if (first == counted_hashes.end()) return 0;
    for (auto it = counted_hashes.lower_bound(bound); it != counted_hashes.begin();) {
      --it;
      const std::size_t end = it->first + 1;
      if (end % chunk != 0 && end != total) continue;
      head = first->second;
      last = it->second;
      return end;
    }
    return 0;
  }
  bool has_work() const { return preview_next < preview.size() || seq_next < total.load(); }
  std::size_t advance_prefix() {
    const std::size_t t = total.load();
    while (prefix < t && counts.done(prefix)) ++prefix;
    return prefix;
  }
};

SynopBondTable::SynopBondTable(const trajectory::TrajectoryStore& store, const trajectory::Topology& topology,
                               Design design, BondTableOptions options)
    : store_(store),
      topology_(topology),
      design_(std::move(design)),
      options_(std::move(options)),
      generation_(store.generation()) {
  if (design_.partner.empty()) design_.partner.assign(topology.size(), -1);
  if (design_.partner.size() != topology.size())
    throw AnalysisError("design has " + std::to_string(design_.partner.size()) + " nucleotides, topology " +
                        std::to_string(topology.size()));
  if (store.nucleotides() != topology.size())
    throw AnalysisError("trajectory has " + std::to_string(store.nucleotides()) + " nucleotides, topology " +
                        std::to_string(topology.size()));
  PairFinder check(topology, options_.settings);  // refuses RNA up front
  std::uint32_t longest = 0;
  for (const auto& s : topology.strands) {
    strand_lengths_.push_back(static_cast<std::uint32_t>(s.nucleotides.size()));
    longest = std::max(longest, strand_lengths_.back());
  }
  designed_ = design_.designed_per_strand(topology);
  state_ =
      std::make_shared<State>(strand_lengths_.size(), longest <= std::numeric_limits<std::uint16_t>::max(),
                              topology.size(), options_.occupancy_chunk_frames);
  state_->key = cache_key(topology, design_, options_.settings);
  const std::size_t frames = store.frame_count();
  if (!state_->counts.grow(frames))
    throw AnalysisError("trajectory has too many frames for the SynopBond table");
  state_->total = frames;
  if (options_.use_cache) load_cache();
  if (state_->settled.load() >= frames) state_->completion_done = frames;  // nothing to compute
}

void SynopBondTable::load_cache() {
  trajectory::StoreOptions so;
  so.cache_dir = options_.cache_dir;
  std::filesystem::path base = trajectory::TrajectoryStore::cache_path(store_.path(), so);
  base.replace_extension("");
  cache_path_ = base;
  cache_path_ += "-" + trajectory::hex64(state_->key) + ".synopset-bonds";
  const detail::CacheLoad loaded = detail::load_bond_cache(cache_path_, state_->key, store_, strand_lengths_,
                                                           state_->counts, state_->occupancy);
  if (loaded.corrupt)
    cache_warning_ = cache_path_.string() + ": " + loaded.why + "; recomputing the SynopBond table";
  frames_from_cache_ = loaded.frames;
  if (loaded.frames > 0) {
    state_->record_hash(0, loaded.head_hash);
    state_->record_hash(loaded.frames - 1, loaded.last_hash);
  }
  state_->done = frames_from_cache_;
  state_->settled = frames_from_cache_;
  state_->saved_frames = frames_from_cache_;
  state_->seq_next = frames_from_cache_;
  state_->prefix = frames_from_cache_;
}

SynopBondTable::~SynopBondTable() {
  stop();
  if (!options_.use_cache || abandoned_) return;
  std::lock_guard lock(state_->report_mutex);
  std::size_t prefix;
  {
    std::lock_guard l(state_->mutex);
    prefix = state_->advance_prefix();
  }
  save(prefix);
}

// Saves the longest prefix of [0, prefix) whose last frame's counted hash is known, when that is more
// than the cache holds. With report_mutex held. Never throws; refuses when the store was re-indexed (or
// shrank) since this table was made.
bool SynopBondTable::save(std::size_t prefix) {
  State& st = *state_;
  std::uint64_t head = 0, last = 0;
  const std::size_t total = st.total.load();
  const std::size_t bound = std::min(prefix, st.occupancy.exact_prefix(total));
  const std::size_t frames = st.save_point(bound, total, head, last);
  if (frames <= st.saved_frames || !detail::save_bond_cache(cache_path_, st.key, store_, generation_,
                                                            st.counts, st.occupancy, frames, head, last))
    return false;
  st.saved_frames = frames;
  return true;
}

void SynopBondTable::start() {
  std::lock_guard lock(state_->mutex);
  if (state_->running) return;
  state_->running = true;
  state_->stopping = false;
  state_->error.clear();
  ++state_->epoch;
  state_->tasks = 0;
  const std::size_t total = state_->total.load();
  // A coarse, evenly spaced pass first, so the whole run can be drawn early (SPEC §5 `synopbond`).
  if (!state_->preview_planned && total - state_->seq_next > kPreviewMinFrames) {
    const std::size_t from = state_->seq_next, span = total - from;
    for (std::size_t k = 0; k < kPreviewFrames; ++k)
      state_->preview.push_back(from + k * span / kPreviewFrames);
  }
  state_->preview_planned = true;
  state_->started = Clock::now();
  state_->computed_at_start = state_->computed.load();
  post_tasks();
}

// With state_->mutex held: one task per batch that can start, up to the budget's size.
void SynopBondTable::post_tasks() {
  State& st = *state_;
  while (!st.stopping && st.has_work() && st.tasks < options_.budget->threads()) {
    ++st.tasks;
    // The task holds the state, not the table: a task still queued after stop() only looks at the state.
    options_.budget->post([this, keep = state_, epoch = st.epoch] { run_task(this, *keep, epoch); });
  }
}

void SynopBondTable::stop() {
  std::unique_lock lock(state_->mutex);
  state_->stopping = true;
  state_->done_cv.wait(lock, [&] { return state_->computing == 0; });
  state_->running = false;
  ++state_->epoch;
  state_->tasks = 0;
  state_->done_cv.notify_all();
}

void SynopBondTable::abandon() {
  stop();
  abandoned_ = true;
}

void SynopBondTable::update() {
  const std::size_t frames = store_.frame_count();
  std::lock_guard lock(state_->mutex);
  if (frames <= state_->total.load()) return;
  if (!state_->counts.grow(frames)) {
    state_->error = "trajectory has too many frames for the SynopBond table";
    return;
  }
  state_->total = frames;
  if (state_->running) post_tasks();
}

bool SynopBondTable::wait(std::chrono::milliseconds timeout) {
  std::unique_lock lock(state_->mutex);
  const auto ready = [&] {
    const std::size_t total = state_->total.load();
    return (state_->settled.load() >= total && state_->completion_done == total) || !state_->error.empty() ||
           !state_->running;
  };
  if (timeout == std::chrono::milliseconds::max())
    state_->done_cv.wait(lock, ready);
  else
    state_->done_cv.wait_for(lock, timeout, ready);
  return state_->settled.load() >= state_->total.load();
}

void SynopBondTable::run() {
  start();
  wait();
  std::string error;
  {
    std::lock_guard lock(state_->mutex);
    error = state_->error;
  }
  if (!error.empty()) throw AnalysisError(error);
}

// One batch of frames, then the task queues itself again behind everyone else's tasks while there is work.
// Touches the table only while counted in `computing` (stop() waits for that to reach 0): a task posted
// before a stop() may run after the table is gone.
void SynopBondTable::run_task(SynopBondTable* table, State& st, std::uint64_t epoch) {
  std::vector<std::size_t> batch;
  bool in_order = false;
  std::unique_ptr<Scratch> scratch;
  {
    std::lock_guard lock(st.mutex);
    if (st.epoch != epoch) return;  // posted before a stop()
    if (st.stopping || !st.has_work()) {
      --st.tasks;
      return;
    }
    if (st.preview_next < st.preview.size()) {
      while (batch.size() < kPreviewBatch && st.preview_next < st.preview.size())
        batch.push_back(st.preview[st.preview_next++]);
    } else {
      in_order = true;
      const std::size_t end = std::min(st.total.load(), st.seq_next + kBatchFrames);
      for (; st.seq_next < end; ++st.seq_next) batch.push_back(st.seq_next);
    }
    ++st.computing;
    if (!st.scratch.empty()) {
      scratch = std::move(st.scratch.back());
      st.scratch.pop_back();
    }
  }
  if (!scratch) scratch = std::make_unique<Scratch>(table->topology_, table->options_.settings);
  const bool ok = table->compute(batch, in_order, *scratch);
  const bool finished = st.settled.load() >= st.total.load();
  table->report(finished || !ok);
  std::lock_guard lock(st.mutex);
  st.scratch.push_back(std::move(scratch));
  --st.computing;
  if (!st.stopping && st.has_work())
    table->options_.budget->post([table, keep = table->state_, epoch] { run_task(table, *keep, epoch); });
  else
    --st.tasks;
  st.done_cv.notify_all();
}

// Computes the frames of `batch` not done yet, and in order (`in_order`) counts every frame of it in the
// per-nucleotide store (reading again a frame the preview computed); false when one failed (the error is
// recorded, work stops).
bool SynopBondTable::compute(const std::vector<std::size_t>& batch, bool in_order, Scratch& s) {
  State& st = *state_;
  for (std::size_t f : batch) {
    const bool done = st.counts.done(f);
    if (done && !in_order) continue;
    try {
      const std::size_t total = st.total.load();
      // The hash of the bytes counted: taken before and after reading, kept only when both agree.
      std::uint64_t before = 0, after = 0;
      const bool hashed = (f == 0 || (f + 1) % st.occupancy.chunk_frames() == 0 || f + 1 == total) &&
                          detail::frame_bytes_hash(store_, f, before);
      store_.read_frame(f, s.frame);
      s.finder.find_into(s.frame, s.pairs);
      compute_status_into(topology_, design_, s.pairs, s.status, s.scratch);
      count_strands_into(topology_, s.status, s.pairs, s.counts);
      if (store_.generation() != generation_)  // frame f may have been read from other content
        throw AnalysisError("the trajectory was re-indexed while its SynopBond table was computed");
      if (hashed && detail::frame_bytes_hash(store_, f, after) && after == before) st.record_hash(f, before);
    } catch (const std::exception& e) {
      std::lock_guard lock(st.mutex);
      if (st.error.empty()) st.error = e.what();
      st.stopping = true;
      return false;
    }
    if (in_order) st.occupancy.add(f, s.status);
    if (!done && st.counts.write(f, s.frame.step, s.counts.bonded.data(), s.counts.correct.data(),
                                 s.counts.inter.data())) {
      ++st.done;
      ++st.computed;
    }
    if (in_order) ++st.settled;
  }
  return true;
}

// Progress callback and periodic cache save, one task at a time (others skip unless `force`).
void SynopBondTable::report(bool force) {
  State& st = *state_;
  std::unique_lock lock(st.report_mutex, std::try_to_lock);
  if (!lock.owns_lock() && !force) return;
  if (!lock.owns_lock()) lock.lock();
  const auto now = Clock::now();
  if (!force && now - st.last_report < kReportInterval) return;
  const bool completion = force && st.settled.load() >= st.total.load();
  const std::size_t completed = st.total.load();
  if (completion) {
    if (st.completion_reported == completed) return;
    st.completion_reported = completed;
  }
  st.last_report = now;
  std::size_t prefix;
  {
    std::lock_guard l(st.mutex);
    prefix = st.advance_prefix();
  }
  const std::size_t total = st.total.load();
  const bool save_now = options_.use_cache && prefix > st.saved_frames &&
                        (st.settled.load() >= total || now - st.last_save > kSaveInterval);
  if (save_now && save(prefix)) st.last_save = now;
  if (options_.progress) options_.progress(progress());
  if (!completion) return;
  std::lock_guard l(st.mutex);
  st.completion_done = completed;
  st.done_cv.notify_all();
}

BondProgress SynopBondTable::progress() const {
  State& st = *state_;
  BondProgress p;
  p.done = st.done.load();
  p.total = st.total.load();
  p.fraction = p.total ? static_cast<double>(p.done) / static_cast<double>(p.total) : 1.0;
  p.complete = st.settled.load() >= p.total;
  {
    std::lock_guard lock(st.mutex);
    p.error = st.error;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - st.started).count();
  const std::size_t computed = st.computed.load() - st.computed_at_start;
  p.frames_per_second = seconds > 0 ? static_cast<double>(computed) / seconds : 0.0;
  p.eta_s = p.complete || p.frames_per_second <= 0
                ? 0.0
                : static_cast<double>(p.total - p.done) / p.frames_per_second;
  return p;
}

std::size_t SynopBondTable::frames_total() const {
  return state_->total.load();
}
std::size_t SynopBondTable::frames_done() const {
  return state_->done.load();
}
bool SynopBondTable::complete() const {
  return state_->settled.load() >= state_->total.load();
}

bool SynopBondTable::frame_done(std::size_t frame) const {
  return frame < state_->total.load() && state_->counts.done(frame);
}

bool SynopBondTable::counts(std::size_t frame, StrandCounts& out) const {
  if (!frame_done(frame)) return false;
  const std::size_t s = strand_count();
  out.bonded.resize(s);
  out.correct.resize(s);
  out.inter.resize(s);
  for (std::size_t k = 0; k < s; ++k) {
    out.bonded[k] = state_->counts.get(frame, k, 0);
    out.correct[k] = state_->counts.get(frame, k, 1);
    out.inter[k] = state_->counts.get(frame, k, 2);
  }
  return true;
}

namespace {

BondBucket aggregate(const detail::CountStore& counts, std::size_t strands, std::size_t from,
                     std::size_t to) {
  BondBucket b;
  b.frame_from = from;
  b.frame_to = to - 1;
  b.mean_bonded.assign(strands, 0.0);
  b.mean_correct.assign(strands, 0.0);
  b.min_bonded.assign(strands, std::numeric_limits<std::uint32_t>::max());
  b.max_bonded.assign(strands, 0);
  for (std::size_t f = from; f < to; ++f) {
    if (!counts.done(f)) continue;
    ++b.frames_counted;
    for (std::size_t s = 0; s < strands; ++s) {
      const std::uint32_t v = counts.get(f, s, 0);
      b.mean_bonded[s] += v;
      b.mean_correct[s] += counts.get(f, s, 1);
      b.min_bonded[s] = std::min(b.min_bonded[s], v);
      b.max_bonded[s] = std::max(b.max_bonded[s], v);
    }
  }
  for (std::size_t s = 0; s < strands; ++s) {
    if (b.frames_counted == 0) {
      b.min_bonded[s] = 0;
      continue;
    }
    b.mean_bonded[s] /= static_cast<double>(b.frames_counted);
    b.mean_correct[s] /= static_cast<double>(b.frames_counted);
  }
  return b;
}

}  // namespace

std::vector<BondBucket> SynopBondTable::range(std::size_t from, std::size_t to, std::size_t stride) const {
  std::vector<BondBucket> out;
  to = std::min(to, frames_total());
  stride = std::max<std::size_t>(stride, 1);
  for (std::size_t b = from; b < to; b += stride)
    out.push_back(aggregate(state_->counts, strand_count(), b, std::min(to, b + stride)));
  return out;
}

std::vector<BondBucket> SynopBondTable::columns(std::size_t from, std::size_t to, std::size_t columns) const {
  std::vector<BondBucket> out;
  to = std::min(to, frames_total());
  if (from >= to || columns == 0) return out;
  const std::size_t span = to - from, n = std::min(columns, span);
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(aggregate(state_->counts, strand_count(), from + k * span / n, from + (k + 1) * span / n));
  return out;
}

std::vector<StrandStats> SynopBondTable::stats(std::size_t from, std::size_t to) const {
  const std::size_t strands = strand_count();
  std::vector<StrandStats> out(strands);
  to = std::min(to, frames_total());
  for (auto& s : out) s.min_fraction = std::numeric_limits<double>::max();
  for (std::size_t f = from; f < to; ++f) {
    if (!state_->counts.done(f)) continue;
    for (std::size_t s = 0; s < strands; ++s) {
      const double len = std::max<std::uint32_t>(strand_lengths_[s], 1);
      const double frac = state_->counts.get(f, s, 0) / len;
      StrandStats& st = out[s];
      ++st.frames_counted;
      st.mean_fraction += frac;
      st.min_fraction = std::min(st.min_fraction, frac);
      st.max_fraction = std::max(st.max_fraction, frac);
      st.mean_correct_fraction += state_->counts.get(f, s, 1) / len;
      if (st.first_fully_detached < 0 && state_->counts.get(f, s, 2) == 0)
        st.first_fully_detached = static_cast<std::int64_t>(f);
    }
  }
  for (auto& st : out) {
    if (st.frames_counted == 0) {
      st.min_fraction = 0.0;
      continue;
    }
    st.mean_fraction /= static_cast<double>(st.frames_counted);
    st.mean_correct_fraction /= static_cast<double>(st.frames_counted);
  }
  return out;
}

std::optional<OccupancyCounts> SynopBondTable::occupancy(std::size_t from, std::size_t to,
                                                         std::size_t max_read) const {
  const std::size_t total = frames_total();
  if (from >= to || to > total)
    throw std::out_of_range("occupancy: frames [" + std::to_string(from) + ", " + std::to_string(to) +
                            ") are empty or beyond the " + std::to_string(total) + " frames");
  return detail::range_occupancy(
      state_->occupancy, total, from, to, max_read, [&](std::size_t a, std::size_t b) {
        return count_occupancy(store_, topology_, design_, options_.settings, a, b, *options_.budget);
      });
}

std::size_t SynopBondTable::occupancy_chunks_in_memory() const {
  return state_->occupancy.chunks_in_memory();
}

BondCounts SynopBondTable::snapshot() const {
  std::size_t prefix;
  {
    std::lock_guard lock(state_->mutex);
    prefix = state_->advance_prefix();
  }
  BondCounts c;
  c.strands = strand_count();
  c.strand_lengths = strand_lengths_;
  c.designed = designed_;
  c.steps.resize(prefix);
  c.bonded.resize(prefix * c.strands);
  c.correct.resize(prefix * c.strands);
  c.inter.resize(prefix * c.strands);
  for (std::size_t f = 0; f < prefix; ++f) {
    c.steps[f] = state_->counts.step(f);
    for (std::size_t s = 0; s < c.strands; ++s) {
      c.bonded[f * c.strands + s] = state_->counts.get(f, s, 0);
      c.correct[f * c.strands + s] = state_->counts.get(f, s, 1);
      c.inter[f * c.strands + s] = state_->counts.get(f, s, 2);
    }
  }
  return c;
}

}  // namespace synopset::analysis
