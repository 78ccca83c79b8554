#include "synopset/net/dataset.hpp"

#include <spdlog/spdlog.h>

#include <utility>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {
namespace fs = std::filesystem;
namespace {

analysis::PairingSettings settings_for(const DatasetFiles& files, const DatasetOptions& options) {
  analysis::PairingSettings s;
  s.model = analysis::select_model(!options.model.empty() ? options.model : files.model, files.dir);
  return s;
}

bool is_configuration(const fs::path& p) {
  const auto ext = p.extension().string();
  return ext == ".dat" || ext == ".conf" || ext == ".oxdna";
}

std::vector<glm::vec3> display_positions(const trajectory::Topology& top, trajectory::Frame frame) {
  analysis::make_strands_whole(top, frame);
  analysis::wrap_for_display(frame.r, frame.box, analysis::PbcMode::center);
  std::vector<glm::vec3> out(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) out[i] = glm::vec3(frame.r[i]);
  return out;
}

}  // namespace

std::vector<glm::vec3> strand_colours(const trajectory::Topology& topology, const std::string& topology_file,
                                      std::vector<std::string>& warnings) {
  std::vector<glm::vec3> out;
  for (const auto& st : topology.strands) {
    const auto choice = renderer::choose_strand_colour(st.colour, out.size());
    if (choice.replaced)
      warnings.push_back(topology_file + ":" + std::to_string(st.line) + ": strand " + std::to_string(st.id) +
                         " color=" + renderer::to_hex(renderer::from_rgb24(*st.colour)) +
                         " could pass for a status colour; drawn in " + renderer::to_hex(choice.colour) +
                         " instead");
    out.push_back(choice.colour);
  }
  return out;
}

Dataset::Dataset(DatasetFiles files, DatasetOptions options)
    : files_(std::move(files)), options_(std::move(options)) {}

std::shared_ptr<Dataset> Dataset::failed(DatasetFiles files, const std::string& error) {
  DatasetOptions none;
  none.budget = nullptr;  // it runs nothing
  auto d = std::make_shared<Dataset>(std::move(files), none);
  d->started_ = true;  // nothing to load
  d->progress_.phase = DatasetProgress::Phase::failed;
  d->progress_.error = public_error(error);
  spdlog::error("dataset {}: {}", d->id(), error);
  return d;
}

Dataset::~Dataset() {
  stopping_ = true;
  if (loader_.valid()) loader_.wait();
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
    topology_ = std::make_unique<trajectory::Topology>(trajectory::read_topology(files_.topology));
    settings_ = settings_for(files_, options_);
    trajectory::StoreOptions so;
    so.cache_dir = options_.cache_dir;
    so.budget = options_.budget;
    index_start_ = std::chrono::steady_clock::now();
    const double size = static_cast<double>(fs::file_size(files_.trajectory));
    so.progress = [this, size](double fraction) {
      std::lock_guard lock(mutex_);
      progress_.index_fraction = fraction;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - index_start_).count();
      progress_.index_per_second = s > 0 ? fraction * size / s : 0.0;
      progress_.index_eta_s = fraction > 0 ? s * (1.0 - fraction) / fraction : 0.0;
    };
    auto store = std::shared_ptr<trajectory::TrajectoryStore>(
        trajectory::TrajectoryStore::open(files_.trajectory, topology_->size(), so));
    if (store->frame_count() == 0) throw DatasetError(files_.trajectory.string() + ": no complete frame");
    if (auto w = store->tail_warning(); !w.empty()) spdlog::warn("{}: {}", files_.trajectory.string(), w);
    design_ = files_.design.empty() ? analysis::infer_design(*store, *topology_, settings_)
                                    : analysis::load_design(files_.design, *topology_, settings_);
    {
      std::lock_guard lock(mutex_);
      store_ = store;
    }
    build_scene_template();
    analysis::BondTableOptions bo;
    bo.settings = settings_;
    bo.budget = options_.budget;
    bo.cache_dir = options_.cache_dir;
    auto table = std::make_shared<analysis::SynopBondTable>(*store, *topology_, *design_, bo);
    if (!table->cache_warning().empty()) spdlog::warn("dataset {}: {}", id(), table->cache_warning());
    {
      std::lock_guard lock(mutex_);
      table_ = table;
      progress_.phase = DatasetProgress::Phase::ready;
      progress_.index_fraction = 1.0;
    }
    if (!stopping_) table->start();
    ready_ = true;
    spdlog::info("dataset {}: {} nucleotides, {} strands, {} frames, design {}", id(), topology_->size(),
                 topology_->strand_count(), store->frame_count(), design_->source);
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    progress_.phase = DatasetProgress::Phase::failed;
    progress_.error = public_error(e.what());
    spdlog::error("dataset {}: {}", id(), e.what());
  }
  ready_cv_.notify_all();
}

void Dataset::build_scene_template() {
  auto scene = std::make_shared<renderer::Scene>();
  const auto& top = *topology_;
  std::vector<renderer::StrandShape> shapes;
  std::vector<std::vector<std::int32_t>> strand_nts;
  std::vector<std::string> warnings;
  const auto colours = strand_colours(top, files_.topology.string(), warnings);
  for (const auto& w : warnings) spdlog::warn("{}", w);
  for (std::size_t s = 0; s < top.strand_count(); ++s) {
    const auto& st = top.strands[s];
    renderer::SceneStrand ss;
    ss.id = st.id;
    ss.nucleotides = st.five_to_three;
    ss.circular = st.circular;
    ss.colour = colours[s];
    scene->strands.push_back(ss);
    shapes.push_back({st.id, static_cast<int>(st.nucleotides.size()), !top.new_format});
    strand_nts.push_back(st.five_to_three);
  }
  scene->base.resize(top.size());
  for (std::size_t i = 0; i < top.size(); ++i)
    scene->base[i] = top.base_type[i] >= 0 && top.base_type[i] <= 3
                         ? static_cast<renderer::Base>(top.base_type[i])
                         : renderer::Base::other;
  trajectory::Frame design_frame;
  if (!files_.design.empty() && is_configuration(files_.design)) {
    auto one = trajectory::TrajectoryStore::open(files_.design, top.size(),
                                                 {options_.cache_dir, false, options_.budget, {}});
    one->read_frame(0, design_frame);
  } else {
    store_->read_frame(analysis::structure_frame(*design_, *store_, top, settings_), design_frame);
  }
  // One world frame per dataset (issue 18): the design's principal axes; layouts are fitted to it.
  auto positions = display_positions(top, design_frame);
  world_frame_ = renderer::principal_world_frame(positions);
  renderer::rotate_points(world_frame_.rotation, world_frame_.centre, positions);
  scene->structure_radius = renderer::bounding_radius(positions);
  try {
    if (!files_.layout3d.empty())
      scene->layout3d = renderer::align_layout3d(
          renderer::layout3d_to_world(
              renderer::resolve_layout(renderer::read_layout(files_.layout3d), shapes),
              scene->structure_radius),
          strand_nts, positions);
  } catch (const std::exception& e) {
    spdlog::warn("{} (generating a 3D layout instead)", e.what());
  }
  if (scene->layout3d.empty()) scene->layout3d = renderer::auto_layout3d(strand_nts, positions);
  try {
    if (!files_.layout2d.empty())
      scene->layout2d = renderer::resolve_layout(renderer::read_layout(files_.layout2d), shapes);
  } catch (const std::exception& e) {
    spdlog::warn("{} (generating a 2D layout instead)", e.what());
  }
  if (scene->layout2d.empty()) scene->layout2d = renderer::auto_layout2d(scene->layout3d);
  scene_template_ = scene;
}

bool Dataset::wait_ready(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_cv_.wait_for(lock, timeout, [this] { return progress_.phase != DatasetProgress::Phase::indexing; });
  return ready_;
}

std::size_t Dataset::refresh() {
  if (!ready_ || check_gone()) return 0;
  try {
    return take_in_changes();
  } catch (const std::exception& e) {
    on_refresh_error(e.what());
    return 0;
  }
}

std::size_t Dataset::take_in_changes() {
  auto st = store();
  const std::size_t before = st->frame_count();
  // The old table must not read or file frames through the new index: it stops first.
  const trajectory::RefreshResult result = st->refresh([this] {
    if (auto t = table()) t->stop();
  });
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
  bo.settings = settings_;
  bo.budget = options_.budget;
  bo.cache_dir = options_.cache_dir;
  auto st = store();
  if (auto old = table()) old->abandon();
  auto table = std::make_shared<analysis::SynopBondTable>(*st, *topology_, *design_, bo);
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

DatasetProgress Dataset::progress() const {
  std::shared_ptr<analysis::SynopBondTable> t;
  DatasetProgress p;
  {
    std::lock_guard lock(mutex_);
    p = progress_;
    t = table_;
  }
  if (t) p.bonds = t->progress();
  if (!p.bonds.error.empty()) p.bonds.error = public_error(p.bonds.error);
  return p;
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
  return analysis::analyse_frame(*topology_, *design_, f, static_cast<std::int64_t>(frame), settings_);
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
  for (const auto& s : topology_->strands) out.push_back(static_cast<int>(s.nucleotides.size()));
  return out;
}

}  // namespace synopset::net
