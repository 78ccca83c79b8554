#pragma once
// Private: the comparison clock (issue 25) as pure functions: which frame a view of a comparison shows
// for its master's frame, what a follower's seek means for the master, and which parts of the view
// state and `state` a follower takes from its master. No sockets, strands or datasets: StreamPolicy
// uses them, tests/net/lockstep_test.cpp checks them.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "synopset/playback/playback_session.hpp"
#include "synopset/protocol/messages.hpp"

namespace synopset::net {

/// One run's frames as a comparison reads them: how many, and a frame's step (steps increase).
struct RunFrames {
  std::size_t frames = 0;
  std::function<std::int64_t(std::size_t)> step_of;
};

/// The frame of `follower` shown in lockstep with frame `master_frame` of `master` (clamped into the
/// master's frames): by step, the follower's last frame whose step is <= the master's (its first before
/// it begins, its last once it ended first); by fraction, the same on (step - first) / (last - first).
/// 0 when either run has no frames.
std::int64_t lockstep_frame_of(protocol::CompareClock clock, std::int64_t master_frame,
                               const RunFrames& master, const RunFrames& follower);

/// What a follower's seek to its own frame `frame` asks of the master: the master's first frame at or
/// after that frame's clock value (its last when none is), so that the follower, in lockstep with it,
/// shows `frame` again wherever the master's frames are as fine as the follower's (else the next frame
/// the master's clock reaches). 0 when either run has no frames.
std::int64_t master_frame_for(protocol::CompareClock clock, std::int64_t frame, const RunFrames& master,
                              const RunFrames& follower);

/// What the master publishes to its followers: its whole playback session (a pure function of time, so
/// every follower evaluates it at its own render times) and the comparison's clock.
struct MasterSnapshot {
  playback::PlaybackSession session;
  protocol::CompareClock clock = protocol::CompareClock::step;
};

/// The view a follower draws: the master's view state, every field shared (level, camera, strand
/// order, and whatever the view state gains), except those of the view itself: its own `frame` (no
/// sub-frame: its frames do not interpolate the master's), size, JPEG quality and palette.
playback::ViewState followed_view(playback::ViewState master, const playback::ViewState& own,
                                  std::int64_t frame);

/// A follower's `state`: the master's playback fields (playing, speed, level, camera, auto level, ...,
/// and whatever `state` gains), with its own frame and its own run's extent (frames, indexing, pending
/// seek). The caller fills in step, role, session and the rest.
protocol::State followed_state(protocol::State master, const protocol::State& own, std::int64_t frame);

/// Whether a follower's control message drives the comparison (sent on to its master): every playback
/// or view command except the view's own size and JPEG quality.
bool drives_master(const protocol::ClientMessage& message);

/// `not_comparable`'s message naming both strand counts (REST `compare` and `hello.compare`).
std::string not_comparable_message(const std::string& first, std::size_t first_strands,
                                   const std::string& other, std::size_t other_strands);

/// The registry's answer to a view's join (Comparisons::join), for StreamPolicy::compare_joined.
struct CompareJoined {
  std::string to;                        ///< the member whose hello asked
  std::optional<protocol::Error> error;  ///< refused: not_found, not_comparable, bad_compare
  bool retry = false;                    ///< a dataset is still loading: ask again at a later tick
  /// Followers: the master's frame steps (its frame count comes with each snapshot).
  std::function<std::int64_t(std::size_t)> master_step_of;
  std::shared_ptr<const MasterSnapshot> master;  ///< the master's last snapshot, if it published one
};

}  // namespace synopset::net
