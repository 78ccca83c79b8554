// A large cold file is playable at once (issue 20 item 1): open() indexes a limited number of bytes,
// refresh(max_bytes) the rest in steps, and the steps add up to the same index as one whole pass,
// wherever the limits cut the file (inside a number, a header, a line end, a zstd frame).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "synopset/trajectory/trajectory_store.hpp"
#include "test_util.hpp"
#include "zstd_util.hpp"

using namespace synopset::trajectory;
using synopset::test::kOxdHeader;
using synopset::test::TempDir;
using synopset::test::write_file;
using synopset::test::zstd_frame;

namespace {

constexpr std::size_t kN = 5;

// Frame f: step 10 * f, rows whose widths vary with f so that frames have different sizes.
std::string frame_text(std::size_t f, const std::string& eol) {
  std::string s = "t = " + std::to_string(10 * f) + eol + "b = 20 20 20" + eol + "E = -1 -1 0" + eol;
  for (std::size_t i = 0; i < kN; ++i)
    s += std::to_string(f * 1.0 / (i + 3)) + " " + std::string(f % 4, '0') + std::to_string(i) +
         " 0.5 1 0 0 0 0 1 0 0 0 0 0 0" + eol;
  return s;
}

std::string trajectory(std::size_t frames, bool zstd, const std::string& eol = "\n") {
  std::string s = zstd ? kOxdHeader : "";
  for (std::size_t f = 0; f < frames; ++f) s += zstd ? zstd_frame(frame_text(f, eol)) : frame_text(f, eol);
  return s;
}

std::vector<TrajectoryStore::FrameSpan> spans(const TrajectoryStore& s) {
  std::vector<TrajectoryStore::FrameSpan> out;
  for (std::size_t k = 0; k < s.frame_count(); ++k) out.push_back(s.frame_span(k));
  return out;
}

bool same(const std::vector<TrajectoryStore::FrameSpan>& a,
          const std::vector<TrajectoryStore::FrameSpan>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].begin != b[k].begin || a[k].end != b[k].end || a[k].line != b[k].line) return false;
  return true;
}

StoreOptions no_cache(std::uint64_t initial = 0) {
  StoreOptions o;
  o.use_cache = false;
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(2);
  o.initial_index_bytes = initial;
  return o;
}

// Indexes `path` in steps of `limit` bytes; checks each step adds frames, keeps quiet about the cut
// frame and never goes past the file; returns the number of passes.
std::size_t index_in_steps(TrajectoryStore& s, std::uint64_t limit) {
  std::size_t passes = 1;
  while (!s.index_complete()) {
    const std::size_t before = s.frame_count();
    const std::uint64_t bytes = s.indexed_bytes();
    CHECK(s.tail_warning().empty());
    const RefreshResult r = s.refresh({}, limit);
    CHECK_FALSE(r.reindexed);
    CHECK(r.new_frames == s.frame_count() - before);
    CHECK((s.frame_count() > before || s.index_complete()));
    CHECK(s.indexed_bytes() > bytes);
    CHECK(s.indexed_bytes() <= s.file_bytes());
    REQUIRE(++passes < 10000);
  }
  return passes;
}

}  // namespace

TEST_CASE("indexing in limited steps gives the index of one whole pass, wherever the limit cuts",
          "[store][progressive]") {
  const bool zstd = GENERATE(false, true);
  const std::string eol = GENERATE(std::string("\n"), std::string("\r\n"));
  INFO((zstd ? "zstd" : "text") << (eol == "\n" ? " LF" : " CRLF"));
  TempDir dir;
  const auto path = dir / "traj.dat";
  const std::string bytes = trajectory(23, zstd, eol);
  write_file(path, bytes);
  const auto whole = TrajectoryStore::open(path, kN, no_cache());
  REQUIRE(whole->frame_count() == 23);
  REQUIRE(whole->index_complete());
  const std::uint64_t frame0 = whole->frame_span(0).end - whole->frame_span(0).begin;
  for (std::uint64_t limit : {std::uint64_t{1}, std::uint64_t{7}, frame0 - 1, frame0, frame0 + 1,
                              2 * frame0 + 3, std::uint64_t{333}, std::uint64_t{1000}}) {
    INFO("limit " << limit << " bytes (frame 0 has " << frame0 << ")");
    auto s = TrajectoryStore::open(path, kN, no_cache(limit));
    CHECK(s->frame_count() >= 1);
    CHECK_FALSE(s->index_complete());
    CHECK(s->file_bytes() == bytes.size());
    const std::size_t passes = index_in_steps(*s, limit);
    CHECK(passes >= bytes.size() / (limit + 2 * frame0));
    CHECK(same(spans(*s), spans(*whole)));
    for (std::size_t k = 0; k < s->frame_count(); ++k) CHECK(s->step(k) == whole->step(k));
    CHECK(s->tail_warning().empty());
  }
}

TEST_CASE(
    "a limited pass over a growing file: the cut frame waits quietly, a truly incomplete one is reported",
    "[store][progressive]") {
  TempDir dir;
  const auto path = dir / "traj.dat";
  write_file(path, trajectory(6, false));
  auto s = TrajectoryStore::open(path, kN, no_cache(50));
  index_in_steps(*s, 50);
  CHECK(s->frame_count() == 6);
  // Appended frames and half a frame: the steps take in the whole frames, then say the last is incomplete.
  const std::string more = trajectory(9, false).substr(trajectory(6, false).size());
  write_file(path, more + frame_text(9, "\n").substr(0, 40), true);
  s->refresh({}, 50);
  index_in_steps(*s, 50);
  CHECK(s->frame_count() == 9);
  CHECK(s->tail_warning().find("incomplete last frame 9") != std::string::npos);
  Frame f;
  s->read_frame(8, f);
  CHECK(f.step == 80);
}

TEST_CASE("a limited open starts after what the index cache already holds", "[store][progressive][cache]") {
  TempDir dir;
  const auto path = dir / "traj.dat";
  write_file(path, trajectory(4, false));
  StoreOptions o = no_cache();
  o.use_cache = true;
  o.cache_dir = dir / "cache";
  (void)TrajectoryStore::open(path, kN, o);  // writes a cache of 4 frames
  write_file(path, trajectory(12, false).substr(trajectory(4, false).size()), true);
  o.initial_index_bytes = 1;
  auto s = TrajectoryStore::open(path, kN, o);
  CHECK(s->last_stats().cache_loaded);
  CHECK(s->frame_count() == 5);  // the cached 4 and one more frame
  CHECK_FALSE(s->index_complete());
  index_in_steps(*s, 1);
  CHECK(s->frame_count() == 12);
}
