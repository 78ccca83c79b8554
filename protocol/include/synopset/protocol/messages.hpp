#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "synopset/protocol/limits.hpp"

namespace synopset::protocol {

/// Image bounds (fixtures/other/limits.json, 8192 per side and 3840 x 2160 = 8.3 Mpx as shipped).
using limits::kMaxImagePixels;
using limits::kMaxImageSide;
/// True when a width x height image is within both bounds (sides >= 1).
constexpr bool image_size_allowed(std::int64_t width, std::int64_t height) {
  return width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide &&
         width * height <= kMaxImagePixels;
}

// Client -> server messages (SPEC §5). JSON objects with a "type"; field names are those below.

/// Status colours: "default" (green, light green, grey, red) or the colour-blind-safe "cvd".
enum class ColourPalette { standard, cvd };

/// How the views of a comparison line up: by simulation step, or by the fraction of each run played.
enum class CompareClock { step, fraction };
/// `hello.compare` {name, datasets, index, clock?} (issue 25): this view is view `index` of comparison
/// `name` of `datasets` (limits::kMinCompareDatasets..kMaxCompareDatasets dataset ids, each once; the
/// first is the master, whose clock every view follows); `clock` "step" | "fraction" (absent: step), the
/// master view's choice counts.
struct CompareJoin {
  std::string name;
  std::vector<std::string> datasets;
  int index = 0;
  std::optional<CompareClock> clock;
  bool operator==(const CompareJoin&) const = default;
};
/// `hello` {width, height, quality, palette, compare?}: the first message; the viewport in device pixels,
/// JPEG quality 1..100; `palette` "default" | "cvd" (absent: the server's default, `serve --palette`);
/// `compare`: the view joins a comparison (CompareJoin).
struct Hello {
  int width = 1280;
  int height = 720;
  int quality = 80;
  std::optional<ColourPalette> palette;
  std::optional<CompareJoin> compare{};  // (an initializer: Hello{w, h, q, palette} stays warning-free)
};
/// `play` {between_events?}: with between_events, playback runs at the set speed within 50 frames of an
/// event and 20 times faster (at most 10^4 frames/s) elsewhere.
struct Play {
  bool between_events = false;
};
struct Pause {};
/// `seek` {frame}: 0-based frame index.
struct Seek {
  std::int64_t frame = 0;
};
/// `step` {delta}: move by delta frames and pause.
struct Step {
  std::int64_t delta = 1;
};
/// `speed` {frames_per_second}: 0.1 and more (no upper bound; frames are skipped at high speed).
struct Speed {
  double frames_per_second = 30.0;
};
enum class Easing { linear, smooth };
/// `level` {target, duration_ms, easing}: animate the continuous level to target in [1, 7].
struct Level {
  double target = 1.0;
  double duration_ms = 0.0;
  Easing easing = Easing::smooth;
};
enum class CameraOp { orbit, zoom, pan, reset };
/// `camera` {op, dx, dy, factor}: dx, dy in CSS pixels (orbit, pan); factor > 1 zooms in.
struct Camera {
  CameraOp op = CameraOp::orbit;
  double dx = 0.0;
  double dy = 0.0;
  double factor = 1.0;
};
/// `auto_camera` {enabled}
struct AutoCamera {
  bool enabled = true;
};
/// `auto_level` {enabled}
struct AutoLevel {
  bool enabled = false;
};
/// `follow` {enabled}: keep playing into frames appended to a growing trajectory (beyond SPEC's list;
/// `state.follow` reports it).
struct Follow {
  bool enabled = false;
};
/// `resize` {width, height}: device pixels, 1..8192.
struct Resize {
  int width = 1280;
  int height = 720;
};
/// `quality` {jpeg}: JPEG quality 1..100 for the stream.
struct Quality {
  int jpeg = 80;
};
/// `strand_order` {order}: 1-based strand ids in the order the heatbar array shows them.
struct StrandOrder {
  std::vector<int> order;
};
enum class ImageFormat { png, jpeg };
/// `screenshot` {format, width, height}: a full-quality image; width/height 0 = the current view size.
struct Screenshot {
  ImageFormat format = ImageFormat::png;
  int width = 0;
  int height = 0;
};
struct TakeControl {};
/// `give_control` {to}: the client id (as listed in `state.controller` / viewers) to hand control to.
struct GiveControl {
  std::string to;
};
/// `ack` {seq}: the frame with this sequence number has been drawn.
struct Ack {
  std::uint32_t seq = 0;
};

/// `pick` {x, y, seq}: what the image with sequence number `seq` (absent: the last image this client was
/// sent) shows at pixel (x, y): image pixels of the frame header's width x height, origin top-left, +y
/// down; answered with `picked`.
struct Pick {
  double x = 0.0;
  double y = 0.0;
  std::optional<std::uint32_t> seq;
};

/// The five statuses as `picked.status` and `filter` spell them, in this order everywhere a list of them
/// is written (the renderer's Status order).
inline constexpr std::array<const char*, 5> kStatusNames = {"correct", "incorrect", "unbonded", "single",
                                                            "single_bonded"};

enum class SelectMode { set, add, remove };
/// `select` {strands, nucleotides, mode} (issue 22): the nucleotides of the strands named (1-based ids
/// of `/strands`) and the nucleotides named (0-based global indices) become the selection (`set`, the
/// default), join it (`add`) or leave it (`remove`). Both lists may be absent (empty); `set` with
/// nothing clears the selection. Together at most limits::kMaxSelectItems entries.
struct Select {
  std::vector<int> strands;
  std::vector<std::int64_t> nucleotides;
  SelectMode mode = SelectMode::set;
};
/// `filter` {statuses}: nucleotides whose status is listed are drawn as usual, the rest faded; empty:
/// no filter. Names of kStatusNames, each once, in that order (`incorrect` also shows single_bonded,
/// which is drawn as incorrect).
struct Filter {
  std::vector<std::string> statuses;
};

using ClientMessage =
    std::variant<Hello, Play, Pause, Seek, Step, Speed, Level, Camera, AutoCamera, AutoLevel, Follow, Resize,
                 Quality, StrandOrder, Screenshot, TakeControl, GiveControl, Ack, Pick, Select, Filter>;

// Server -> client JSON messages.

enum class Role { control, watch };
/// The session's camera as a tour keyframe gives it (issue 23): relative to the automatic camera (or,
/// with auto camera off, to the structure's first framing), in degrees and a zoom factor; pan is not
/// included.
struct CameraView {
  double yaw = 0.0;
  double pitch = 0.0;
  double zoom = 1.0;
  bool operator==(const CameraView&) const = default;
};
/// `state.compare`: the comparison this view belongs to, and where its master clock stands (the master's
/// frame and step at the moment of this state; `frame` is this view's frame in lockstep with it).
struct CompareState {
  std::string name;
  int index = 0;
  std::vector<std::string> datasets;
  CompareClock clock = CompareClock::step;
  std::int64_t master_frame = 0;
  std::int64_t master_step = 0;
  bool operator==(const CompareState&) const = default;
};
/// A run of consecutive global nucleotide indices [from, to).
struct NucleotideRange {
  std::int64_t from = 0;
  std::int64_t to = 0;
  bool operator==(const NucleotideRange&) const = default;
};
/// `state.selection`: the selected nucleotides as runs [from, to), ascending, disjoint and not touching
/// (at most limits::kMaxSelectionRanges), their `count`, and the `strands` (1-based ids) whose every
/// nucleotide is selected. Empty: nothing is selected (nothing is faded).
struct SelectionState {
  std::int64_t count = 0;
  std::vector<int> strands;
  std::vector<NucleotideRange> nucleotides;
  bool operator==(const SelectionState&) const = default;
};
/// `state`: the playback state of the session the client is in.
struct State {
  bool playing = false;
  std::int64_t frame = 0;
  std::int64_t step = 0;
  std::int64_t frames = 0;
  /// While the index is built (`indexing`): about how many frames the file holds (its size / frame 0's
  /// size), at least `frames`; equal to `frames` once indexed.
  std::int64_t frames_estimated = 0;
  bool indexing = false;
  /// The frame a seek beyond the indexed frames waits for (shown once indexed), if any.
  std::optional<std::int64_t> pending_seek;
  double speed = 30.0;
  double level = 1.0;
  bool auto_camera = true;
  CameraView camera;  ///< `camera` {yaw, pitch, zoom} (beyond SPEC's list: the page's tours need it)
  bool auto_level = false;
  bool follow = false;
  bool between_events = false;      ///< the current (or last) play runs between events
  SelectionState selection;         ///< `selection` (issue 22; absent from older servers: empty)
  std::vector<std::string> filter;  ///< `filter`: the statuses drawn unfaded (Filter); empty: no filter
  Role role = Role::control;
  std::string session;                    ///< session name (shared) or the private session's id
  std::string controller;                 ///< client id of the controlling client
  std::string client;                     ///< this client's id (beyond SPEC's list: needed for give_control)
  std::string dataset;                    ///< dataset id (beyond SPEC's list)
  std::optional<CompareState> compare{};  ///< only in a comparison (issue 25)
  bool operator==(const State&) const = default;
};
/// `synopbond`: the SynopBond figure aggregated to `columns` columns; this message carries columns
/// [col_from, col_to), each with its frame range and per-strand bonded fraction (0..1).
struct SynopBond {
  std::int64_t frames_total = 0;
  int columns = 0;
  int col_from = 0;
  int col_to = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> frame_ranges;  ///< [from, to) per column
  std::vector<int> strand_lengths;
  std::vector<std::vector<double>> bonded;  ///< one row per column, one fraction per strand
};
enum class Stage { index, bonds, video };
/// `progress` {stage, done, total, per_second, eta_s}; stage `video` (a server video job, sent to the
/// client that started it) also has {job, state}.
struct Progress {
  Stage stage = Stage::index;
  double done = 0;
  double total = 0;
  double per_second = 0;
  double eta_s = 0;
  std::string job;    ///< video only: the job id of `POST /api/datasets/{id}/videos`
  std::string state;  ///< video only: queued, rendering, done, failed or cancelled
};
struct Event {
  std::int64_t frame = 0;
  std::string kind;
  int strand = 0;  ///< 1-based strand id, 0 when the event concerns the whole structure
  std::string text;
  bool operator==(const Event&) const = default;
};
/// `events` {events: [...]}
struct Events {
  std::vector<Event> events;
  bool operator==(const Events&) const = default;
};
/// `palette` {name, status, base, element}: the colours the images use, "#rrggbb" each. `status`
/// has correct, single, unbonded, incorrect; `base` A, C, G, T, other; `element` C, N, O, P, H, other.
struct Palette {
  ColourPalette name = ColourPalette::standard;
  std::map<std::string, std::string> status;
  std::map<std::string, std::string> base;
  std::map<std::string, std::string> element;
};
/// `error` {code, message}
struct Error {
  std::string code;
  std::string message;
};

/// `counts` {frame, correct, single, unbonded, incorrect}: how many nucleotides have each status in
/// `frame` (0-based), sent right before the stream image of that frame so that a legend shows the
/// numbers of the picture on screen. `incorrect` includes single_bonded (drawn as incorrect); the four
/// add up to the nucleotide count.
struct Counts {
  std::int64_t frame = 0;
  std::int64_t correct = 0;
  std::int64_t single = 0;
  std::int64_t unbonded = 0;
  std::int64_t incorrect = 0;
  bool operator==(const Counts&) const = default;
};

/// `picked`: the answer to `pick`, for the image `seq` (frame, step as drawn). `nucleotide` (global
/// 0-based index) is null where nothing, or no single nucleotide, is drawn; then the nucleotide fields are
/// null too. `strand` is the 1-based id of `/strands`, `from_5p` the 0-based position from the strand's 5'
/// end, `base` its letter ("A", "C", "G", "T", "U", or "type N"), `status` one of the five statuses as
/// drawn; on the Progress Bar (no nucleotide order) `status` is the part of the bar at the pixel
/// (correct, single, unbonded, incorrect). `partner` is the nucleotide's lowest-energy hydrogen-bond
/// partner in the frame and `e_hb` that pair's energy (null when unbonded); `design_partner` its partner
/// in the design (null when it has none).
struct Picked {
  double x = 0.0;
  double y = 0.0;
  std::uint32_t seq = 0;
  std::int64_t frame = 0;
  std::int64_t step = 0;
  std::optional<std::int64_t> nucleotide;
  std::optional<std::int64_t> strand;
  std::optional<std::string> base;
  std::optional<std::int64_t> from_5p;
  std::optional<std::string> status;
  std::optional<std::int64_t> partner;
  std::optional<std::int64_t> design_partner;
  std::optional<double> e_hb;
  bool operator==(const Picked&) const = default;
};

using ServerMessage = std::variant<State, SynopBond, Progress, Events, Palette, Error, Counts, Picked>;

/// The outcome of parsing a message: the message, or an error code (`bad_json`, `bad_message`,
/// `unknown_type`) with a human-readable message.
template <typename T>
struct ParseResult {
  std::optional<T> message;
  Error error;
  explicit operator bool() const { return message.has_value(); }
};

/// Parses one client message. Never throws; out-of-range or mistyped fields give `bad_message`.
ParseResult<ClientMessage> parse_client_message(std::string_view text);
/// Parses one server JSON message (used by clients, tests and benchmarks). Never throws.
ParseResult<ServerMessage> parse_server_message(std::string_view text);

/// Serialises a message as a compact JSON object with its "type".
std::string to_json(const ClientMessage& message);
std::string to_json(const ServerMessage& message);

/// "default" or "cvd".
const char* palette_name(ColourPalette palette);
/// "step" or "fraction".
const char* compare_clock_name(CompareClock clock);

/// The `type` string of a message.
const char* type_name(const ClientMessage& message);
const char* type_name(const ServerMessage& message);

}  // namespace synopset::protocol
