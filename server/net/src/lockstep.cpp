// The comparison clock's pure parts (lockstep.hpp): frame mapping, what followers share.
#include "lockstep.hpp"

#include <algorithm>

#include "synopset/analysis/comparison.hpp"

namespace synopset::net {
namespace {

namespace p = protocol;

analysis::CompareClock to_analysis(p::CompareClock clock) {
  return clock == p::CompareClock::fraction ? analysis::CompareClock::fraction : analysis::CompareClock::step;
}

/// The clock value of frame f of `run` (which has frames).
double value_of(analysis::CompareClock c, const RunFrames& run, std::size_t f) {
  return analysis::clock_value(c, run.step_of(f), run.step_of(0), run.step_of(run.frames - 1));
}

template <class... M>
bool holds_any(const p::ClientMessage& message) {
  return (std::holds_alternative<M>(message) || ...);
}

}  // namespace

std::int64_t lockstep_frame_of(p::CompareClock clock, std::int64_t master_frame, const RunFrames& master,
                               const RunFrames& follower) {
  if (master.frames == 0 || follower.frames == 0) return 0;
  const auto f = static_cast<std::size_t>(std::clamp<std::int64_t>(master_frame, 0, master.frames - 1));
  const auto c = to_analysis(clock);
  const double value = value_of(c, master, f);
  return static_cast<std::int64_t>(analysis::lockstep_frame(c, value, follower.frames, follower.step_of));
}

std::int64_t master_frame_for(p::CompareClock clock, std::int64_t frame, const RunFrames& master,
                              const RunFrames& follower) {
  if (master.frames == 0 || follower.frames == 0) return 0;
  const auto c = to_analysis(clock);
  const auto f = static_cast<std::size_t>(std::clamp<std::int64_t>(frame, 0, follower.frames - 1));
  const double value = value_of(c, follower, f);
  std::size_t k = analysis::lockstep_frame(c, value, master.frames, master.step_of);
  if (value_of(c, master, k) < value && k + 1 < master.frames)
    ++k;  // the first at or after, not the last before
  return static_cast<std::int64_t>(k);
}

playback::ViewState followed_view(playback::ViewState master, const playback::ViewState& own,
                                  std::int64_t frame) {
  master.frame = frame;
  master.sub_frame = 0.0f;
  master.step = own.step;
  master.width = own.width;
  master.height = own.height;
  master.jpeg_quality = own.jpeg_quality;
  master.palette = own.palette;
  master.data_version = own.data_version;
  return master;
}

p::State followed_state(p::State master, const p::State& own, std::int64_t frame) {
  master.frame = frame;
  master.frames = own.frames;
  master.frames_estimated = own.frames_estimated;
  master.indexing = own.indexing;
  master.pending_seek = own.pending_seek;
  return master;
}

bool drives_master(const p::ClientMessage& message) {
  // The view's own size and quality, and what is not a command (greeting, acks, picks, control hand-over).
  return !holds_any<p::Resize, p::Quality, p::Hello, p::Ack, p::Pick, p::Screenshot, p::TakeControl,
                    p::GiveControl>(message);
}

std::string not_comparable_message(const std::string& first, std::size_t first_strands,
                                   const std::string& other, std::size_t other_strands) {
  return "'" + first + "' has " + std::to_string(first_strands) + " strands, '" + other + "' has " +
         std::to_string(other_strands) + " strands: runs are compared strand by strand";
}

}  // namespace synopset::net
