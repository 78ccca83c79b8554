// The trajectory store on malformed fixtures (tests/data), its index cache, and files that grow, shrink
// or are replaced while open.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_util.hpp"

using namespace synopset::trajectory;
using synopset::test::read_file;
using synopset::test::TempDir;
using synopset::test::write_file;

namespace {

const std::string kFixtures = SYNOPSET_FIXTURES;

// `count` frames of `n` rows starting at frame number `first`; steps are 100 * (frame + 1).
std::string frames_text(std::size_t first, std::size_t count, std::size_t n = 4) {
  std::string s;
  for (std::size_t f = first; f < first + count; ++f) {
    s += "t = " + std::to_string(100 * (f + 1)) + "\nb = 12.5 12.5 12.5\nE = -1 -1.1 0.1\n";
    for (std::size_t i = 0; i < n; ++i)
      s += std::to_string(f) + ".5 " + std::to_string(i) + ".25 -3 0 1 0 0 0 1 0.1 0.2 0.3 0 0 0\n";
  }
  return s;
}

StoreOptions options_in(const TempDir& dir) {
  StoreOptions o;
  o.cache_dir = dir / "cache";
  return o;
}

std::unique_ptr<TrajectoryStore> open_fixture(const std::string& name, std::size_t n = 4) {
  static TempDir cache;
  return TrajectoryStore::open(kFixtures + "/" + name, n, options_in(cache));
}

}  // namespace

TEST_CASE("fixtures that must be read", "[store][fixtures]") {
  for (const char* name : {"tiny_ok.dat", "crlf.dat", "mixed_eol.dat", "blank_lines.dat"}) {
    SECTION(name) {
      auto s = open_fixture(name);
      REQUIRE(s->frame_count() == 3);
      CHECK(s->step(2) == 3000);
      CHECK(s->columns() == 15);
      CHECK(s->tail_warning().empty());
      CHECK_NOTHROW(s->validate());
      Frame f;
      s->read_frame(2, f);
      CHECK(f.r[3].x == Approx(2.3));
      CHECK(f.r[3].y == Approx(0.6));
      CHECK(f.box.y == 10);
    }
  }
  SECTION("nine columns, no E line") {
    auto s = open_fixture("nine_col.dat");
    REQUIRE(s->frame_count() == 2);
    CHECK(s->columns() == 9);
    Frame f;
    s->read_frame(1, f);
    CHECK_FALSE(f.has_energy);
    CHECK(f.a3[2].z == 1);
  }
}

TEST_CASE("a truncated last frame is left out with a warning", "[store][fixtures]") {
  for (const char* name : {"truncated_last.dat", "truncated_rows.dat"}) {
    SECTION(name) {
      auto s = open_fixture(name);
      CHECK(s->frame_count() == 3);
      CHECK_THAT(s->tail_warning(), Catch::Contains("incomplete last frame 3") && Catch::Contains("line 22"));
      CHECK_NOTHROW(s->validate());
      Frame f;
      CHECK_THROWS_AS(s->read_frame(3, f), ParseError);
    }
  }
}

TEST_CASE("malformed fixtures give file:line: frame K: errors", "[store][fixtures]") {
  Frame f;
  SECTION("14-column row in frame 1 (found when frame 1 is read)") {
    auto s = open_fixture("col14.dat");
    CHECK_NOTHROW(s->read_frame(0, f));
    CHECK_THROWS_WITH(s->read_frame(1, f),
                      Catch::Contains("col14.dat:12: frame 1:") && Catch::Contains("got 14"));
    CHECK_THROWS_WITH(s->validate(), Catch::Contains("col14.dat:12: frame 1:"));
  }
  SECTION("NaN") {
    CHECK_THROWS_WITH(open_fixture("nan.dat"), Catch::Contains("nan.dat:6: frame 0: non-finite"));
  }
  SECTION("header typo (in the last frame, parsed when opening)") {
    CHECK_THROWS_WITH(open_fixture("header_typo.dat"),
                      Catch::Contains("header_typo.dat:9: frame 1: expected 'b = "));
  }
  SECTION("trajectory rows disagree with the topology's N") {
    CHECK_THROWS_WITH(
        open_fixture("wrong_n.dat"),
        Catch::Contains("wrong_n.dat:1:") && Catch::Contains("3 nucleotide rows but the topology has 4"));
    const Topology five = read_topology(kFixtures + "/tiny5.top");
    CHECK_THROWS_WITH(open_fixture("tiny_ok.dat", five.size()),
                      Catch::Contains("4 nucleotide rows but the topology has 5"));
  }
  SECTION("empty file and binary junk") {
    CHECK_THROWS_WITH(open_fixture("empty.dat"), Catch::Contains("empty.dat:1: empty trajectory"));
    CHECK_THROWS_WITH(open_fixture("junk.bin"),
                      Catch::Contains("junk.bin:") && Catch::Contains("not an oxDNA"));
  }
  SECTION("missing file") {
    CHECK_THROWS_WITH(open_fixture("does-not-exist.dat"), Catch::Contains("cannot open trajectory"));
  }
}

TEST_CASE("index cache: reuse, tail-only indexing, invalidation", "[store][cache]") {
  TempDir dir;
  const auto path = dir / "traj.dat";
  const auto opts = options_in(dir);
  write_file(path, frames_text(0, 5));
  {
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK_FALSE(s->last_stats().cache_loaded);
    CHECK(s->last_stats().bytes_scanned == std::filesystem::file_size(path));
  }
  REQUIRE(std::filesystem::exists(TrajectoryStore::cache_path(path, opts)));
  CHECK(TrajectoryStore::cache_path(path, opts).parent_path() == opts.cache_dir);
  SECTION("reopen uses the cache and scans nothing") {
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK(s->last_stats().cache_loaded);
    CHECK(s->last_stats().bytes_scanned == 0);
    CHECK(s->frame_count() == 5);
    CHECK(s->step(4) == 500);
  }
  SECTION("appended frames: only the tail is indexed") {
    const auto before = std::filesystem::file_size(path);
    write_file(path, frames_text(5, 3), true);
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK(s->last_stats().cache_loaded);
    CHECK(s->last_stats().bytes_scanned == std::filesystem::file_size(path) - before);
    REQUIRE(s->frame_count() == 8);
    CHECK(s->step(7) == 800);
    Frame f;
    s->read_frame(7, f);
    CHECK(f.r[0].x == 7.5);
  }
  SECTION("changed head: full reindex") {
    std::string text = read_file(path);
    text[text.find("0.5 1.25")] = '9';
    write_file(path, text);
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK_FALSE(s->last_stats().cache_loaded);
    CHECK_THAT(s->last_stats().cache_note, Catch::Contains("stale"));
    CHECK(s->last_stats().bytes_scanned == text.size());
    Frame f;
    s->read_frame(0, f);
    CHECK(f.r[1].x == 9.5);
  }
  SECTION("changed last indexed frame: full reindex") {
    std::string text = read_file(path);
    text[text.rfind("4.5 3.25")] = '6';
    write_file(path, text);
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK_FALSE(s->last_stats().cache_loaded);
  }
  SECTION("shrunk file: reindex, no crash") {
    write_file(path, frames_text(0, 2));
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK_FALSE(s->last_stats().cache_loaded);
    CHECK(s->frame_count() == 2);
  }
  SECTION("another topology size ignores the cache") {
    write_file(path, frames_text(0, 5, 3));
    auto s = TrajectoryStore::open(path, 3, opts);
    CHECK_FALSE(s->last_stats().cache_loaded);
    CHECK(s->frame_count() == 5);
  }
  SECTION("a corrupt cache file is ignored") {
    const auto cache = TrajectoryStore::cache_path(path, opts);
    std::filesystem::resize_file(cache, std::filesystem::file_size(cache) - 8);
    auto s = TrajectoryStore::open(path, 4, opts);
    CHECK_FALSE(s->last_stats().cache_loaded);
    CHECK_THAT(s->last_stats().cache_note, Catch::Contains("corrupt"));
    CHECK(s->frame_count() == 5);
  }
}

TEST_CASE("growing file: refresh indexes only the tail, incomplete frames wait", "[store][grow]") {
  TempDir dir;
  const auto path = dir / "grow.dat";
  auto opts = options_in(dir);
  int progress_calls = 0;
  double last_progress = -1;
  opts.progress = [&](double f) {
    ++progress_calls;
    last_progress = f;
  };
  write_file(path, frames_text(0, 2));
  auto s = TrajectoryStore::open(path, 4, opts);
  CHECK(progress_calls > 0);
  CHECK(last_progress == 1.0);
  REQUIRE(s->frame_count() == 2);
  const std::string next = frames_text(2, 1);
  write_file(path, next.substr(0, next.size() / 2), true);  // cut mid-row
  RefreshResult r = s->refresh();
  CHECK(r.new_frames == 0);
  CHECK_FALSE(r.reindexed);
  CHECK_THAT(r.warning, Catch::Contains("incomplete last frame 2"));
  CHECK(s->frame_count() == 2);
  write_file(path, next.substr(next.size() / 2), true);
  r = s->refresh();
  CHECK(r.new_frames == 1);
  CHECK(r.warning.empty());
  CHECK(s->tail_warning().empty());
  CHECK(s->last_stats().bytes_scanned == next.size());
  REQUIRE(s->frame_count() == 3);
  Frame f;
  s->read_frame(2, f);
  CHECK(f.step == 300);
  r = s->refresh();  // nothing new
  CHECK(r.new_frames == 0);
  CHECK(s->last_stats().bytes_scanned == 0);
}

TEST_CASE("a file that shrinks or is replaced while open never crashes", "[store][grow]") {
  TempDir dir;
  const auto path = dir / "t.dat";
  write_file(path, frames_text(0, 6));
  auto s = TrajectoryStore::open(path, 4, options_in(dir));
  REQUIRE(s->frame_count() == 6);
  Frame f;
  SECTION("shrink") {
    std::filesystem::resize_file(path, read_file(path).find("t = 400"));
    CHECK_THROWS_WITH(s->read_frame(5, f), Catch::Contains("changed while reading"));
    const RefreshResult r = s->refresh();
    CHECK(r.reindexed);
    CHECK_THAT(r.warning, Catch::Contains("shrank"));
    CHECK(s->frame_count() == 3);
    CHECK_THROWS_AS(s->read_frame(5, f), ParseError);
    CHECK_NOTHROW(s->read_frame(2, f));
  }
  SECTION("replace by rename") {
    write_file(dir / "new.dat", frames_text(10, 2));
    std::filesystem::rename(dir / "new.dat", path);
    const RefreshResult r = s->refresh();
    CHECK(r.reindexed);
    CHECK_THAT(r.warning, Catch::Contains("replaced"));
    REQUIRE(s->frame_count() == 2);
    CHECK(s->step(0) == 1100);
  }
  SECTION("same length, different content") {
    std::string text = read_file(path);
    text[text.find("0.5 0.25")] = '7';
    write_file(path, text);
    const RefreshResult r = s->refresh();
    CHECK(r.reindexed);
    CHECK(s->frame_count() == 6);
  }
}

TEST_CASE("multi-threaded scan over chunk borders finds the same frames as one thread", "[store][scan]") {
  TempDir dir;
  const auto path = dir / "big.dat";
  // ~45 MB: several 4 MiB chunks per thread and two 16 MiB+ parts; CRLF in every other frame, blank lines.
  {
    std::ofstream out(path, std::ios::binary);
    for (std::size_t f = 0; f < 380; ++f) {
      std::string text = frames_text(f, 1, 1000);
      if (f % 2 == 1) {
        std::string crlf;
        for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        text = crlf;
      }
      if (f % 7 == 3) text += "\n  \n";
      out << text;
    }
  }
  StoreOptions one = options_in(dir), two = options_in(dir);
  one.use_cache = two.use_cache = false;
  one.budget = std::make_shared<synopset::parallel::ThreadBudget>(1);
  two.budget = std::make_shared<synopset::parallel::ThreadBudget>(2);
  auto a = TrajectoryStore::open(path, 1000, one);
  auto b = TrajectoryStore::open(path, 1000, two);
  REQUIRE(a->frame_count() == 380);
  REQUIRE(b->frame_count() == 380);
  for (std::size_t k = 0; k < 380; ++k) {
    REQUIRE(a->step(k) == static_cast<std::int64_t>(100 * (k + 1)));
    REQUIRE(b->step(k) == a->step(k));
    REQUIRE(b->frame_span(k).begin == a->frame_span(k).begin);
    REQUIRE(b->frame_span(k).line == a->frame_span(k).line);
  }
  // Line numbers are true line numbers: frame k starts after k frames of 1003 lines (+2 blank lines
  // after every frame with k % 7 == 3).
  std::size_t line = 1;
  for (std::size_t k = 0; k < 380; ++k) {
    CHECK(b->frame_span(k).line == line);
    line += 1003 + (k % 7 == 3 ? 2 : 0);
  }
  CHECK_NOTHROW(b->validate());
  Frame f;
  b->read_frame(379, f);
  CHECK(f.r[999].x == 379.5);
}
