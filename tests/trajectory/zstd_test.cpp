// zstd-compressed trajectories (issue 20 item 4): oxDNA's `trajectory_compression` format (8-byte header,
// one zstd frame per configuration) and bare zstd frames, made here with libzstd; the real oxDNA sample.
#include <zstd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"
#include "test_util.hpp"
#include "zstd_util.hpp"

using namespace synopset::trajectory;
using synopset::test::kOxdHeader;
using synopset::test::read_file;
using synopset::test::TempDir;
using synopset::test::write_file;
using synopset::test::zstd_frame;

namespace {

constexpr std::size_t kN = 4;

// Frame f's text: step 100 * (f + 1), kN rows of 15 columns; `eol` ends every line.
std::string frame_text(std::size_t f, const std::string& eol = "\n") {
  std::string s =
      "t = " + std::to_string(100 * (f + 1)) + eol + "b = 12.5 12.5 12.5" + eol + "E = -1 -1.1 0.1" + eol;
  for (std::size_t i = 0; i < kN; ++i)
    s += std::to_string(f) + ".5 " + std::to_string(i) + ".25 -3 0 1 0 0 0 1 0.1 0.2 0.3 0 0 0" + eol;
  return s;
}

// Frames [first, first + count) as one zstd frame each; `sizes` gets each zstd frame's size.
std::string zstd_frames(std::size_t first, std::size_t count, std::vector<std::size_t>* sizes = nullptr,
                        const std::string& eol = "\n") {
  std::string s;
  for (std::size_t f = first; f < first + count; ++f) {
    const std::string z = zstd_frame(frame_text(f, eol));
    if (sizes) sizes->push_back(z.size());
    s += z;
  }
  return s;
}

StoreOptions options_in(const TempDir& dir) {
  StoreOptions o;
  o.cache_dir = dir / "cache";
  return o;
}

void check_frames(const TrajectoryStore& s, std::size_t count) {
  REQUIRE(s.frame_count() == count);
  Frame f;
  for (std::size_t k = 0; k < count; ++k) {
    INFO("frame " << k);
    CHECK(s.step(k) == static_cast<std::int64_t>(100 * (k + 1)));
    s.read_frame(k, f);
    CHECK(f.step == static_cast<std::int64_t>(100 * (k + 1)));
    CHECK(f.columns == 15);
    CHECK(f.r[3].x == Approx(static_cast<double>(k) + 0.5));
    CHECK(f.r[3].y == Approx(3.25));
    CHECK(f.box.z == 12.5);
  }
}

}  // namespace

TEST_CASE("oxDNA's compressed format and bare zstd frames read like the same text", "[store][zstd]") {
  TempDir dir;
  write_file(dir / "plain.dat", [] {
    std::string s;
    for (std::size_t f = 0; f < 12; ++f) s += frame_text(f);
    return s;
  }());
  // Any name: the first bytes tell the format.
  write_file(dir / "oxd.dat", kOxdHeader + zstd_frames(0, 12));
  write_file(dir / "bare.bin", zstd_frames(0, 12));
  write_file(dir / "crlf.zst", kOxdHeader + zstd_frames(0, 12, nullptr, "\r\n"));
  auto plain = TrajectoryStore::open(dir / "plain.dat", kN, options_in(dir));
  for (const char* name : {"oxd.dat", "bare.bin", "crlf.zst"}) {
    SECTION(name) {
      auto s = TrajectoryStore::open(dir / name, kN, options_in(dir));
      check_frames(*s, 12);
      CHECK(s->tail_warning().empty());
      CHECK(s->columns() == 15);
      CHECK(s->indexed_bytes() == std::filesystem::file_size(dir / name));
      CHECK_NOTHROW(s->validate());
      // Spans are the compressed zstd frames; no line numbers are known without decompressing.
      const auto span0 = s->frame_span(0);
      CHECK(span0.begin == (std::string(name) == "bare.bin" ? 0u : 8u));
      CHECK(span0.line == 0);
      CHECK(s->frame_span(11).end == s->indexed_bytes());
      Frame a, b;
      for (std::size_t k = 0; k < 12; ++k) {
        s->read_frame(k, a);
        plain->read_frame(k, b);
        CHECK(a.r == b.r);
        CHECK(a.a1 == b.a1);
        CHECK(a.a3 == b.a3);
        CHECK(a.energy == b.energy);
      }
      CHECK(TrajectoryStore::has_several_frames(dir / name));
    }
  }
}

TEST_CASE("a compressed file with one configuration has one frame", "[store][zstd]") {
  TempDir dir;
  write_file(dir / "one.dat", kOxdHeader + zstd_frames(0, 1));
  CHECK_FALSE(TrajectoryStore::has_several_frames(dir / "one.dat"));
  auto s = TrajectoryStore::open(dir / "one.dat", kN, options_in(dir));
  check_frames(*s, 1);
}

TEST_CASE("a zstd frame cut by the end of the file is an incomplete last frame; refresh takes in the rest",
          "[store][zstd][grow]") {
  TempDir dir;
  const std::string all = kOxdHeader + zstd_frames(0, 9);
  std::vector<std::size_t> sizes;
  const std::string first5 = kOxdHeader + zstd_frames(0, 5, &sizes);
  const std::string sixth = zstd_frame(frame_text(5));
  write_file(dir / "t.dat", first5 + sixth.substr(0, sixth.size() / 2));
  auto s = TrajectoryStore::open(dir / "t.dat", kN, options_in(dir));
  check_frames(*s, 5);
  CHECK(s->tail_warning().find("incomplete last frame 5 at byte " + std::to_string(first5.size())) !=
        std::string::npos);
  CHECK(s->indexed_bytes() == first5.size());
  write_file(dir / "t.dat", all.substr(first5.size() + sixth.size() / 2), true);
  const RefreshResult r = s->refresh();
  CHECK(r.new_frames == 4);
  CHECK_FALSE(r.reindexed);
  CHECK(r.warning.empty());
  CHECK(s->tail_warning().empty());
  check_frames(*s, 9);
  CHECK(s->last_stats().bytes_scanned == all.size() - first5.size());
}

TEST_CASE("a compressed file's index cache is reused and extended; a text file's cache is not taken for it",
          "[store][zstd][cache]") {
  TempDir dir;
  write_file(dir / "t.dat", kOxdHeader + zstd_frames(0, 6));
  {
    auto s = TrajectoryStore::open(dir / "t.dat", kN, options_in(dir));
    check_frames(*s, 6);
  }
  const std::string more = zstd_frames(6, 3);
  write_file(dir / "t.dat", more, true);
  {
    auto s = TrajectoryStore::open(dir / "t.dat", kN, options_in(dir));
    CHECK(s->last_stats().cache_loaded);
    CHECK(s->last_stats().bytes_scanned == more.size());
    check_frames(*s, 9);
  }
  // The same name holding the text of the same run: its cache must not be used for the other encoding,
  // neither way round.
  std::string text;
  for (std::size_t f = 0; f < 9; ++f) text += frame_text(f);
  write_file(dir / "t.dat", text);
  {
    auto s = TrajectoryStore::open(dir / "t.dat", kN, options_in(dir));
    CHECK_FALSE(s->last_stats().cache_loaded);
    check_frames(*s, 9);
    CHECK(s->frame_span(1).line == 1 + 3 + kN);
  }
  write_file(dir / "t.dat", kOxdHeader + zstd_frames(0, 9));
  auto s = TrajectoryStore::open(dir / "t.dat", kN, options_in(dir));
  CHECK_FALSE(s->last_stats().cache_loaded);
  check_frames(*s, 9);
  CHECK(s->frame_span(1).line == 0);
}

TEST_CASE("a corrupt zstd frame in the middle fails alone with 'file: frame K:'", "[store][zstd][corrupt]") {
  TempDir dir;
  std::vector<std::size_t> sizes;
  std::string bytes = kOxdHeader + zstd_frames(0, 8, &sizes);
  std::size_t at = 8;
  for (std::size_t k = 0; k < 4; ++k) at += sizes[k];
  // Frame 4's payload, past its frame and block headers, overwritten.
  for (std::size_t i = at + 12; i < at + sizes[4] - 4; ++i) bytes[i] = static_cast<char>(0xa5 ^ (i * 7));
  const std::string file = (dir / "t.dat").string();
  write_file(file, bytes);
  auto s = TrajectoryStore::open(file, kN, options_in(dir));
  REQUIRE(s->frame_count() == 8);
  Frame f;
  try {
    s->read_frame(4, f);
    FAIL("frame 4 read");
  } catch (const ParseError& e) {
    CHECK(e.frame() == 4);
    CHECK(std::string(e.what()).rfind(file + ": frame 4: ", 0) == 0);
  }
  for (std::size_t k : {0, 1, 2, 3, 5, 6, 7}) {
    s->read_frame(k, f);
    CHECK(f.step == static_cast<std::int64_t>(100 * (k + 1)));
    CHECK(s->step(k) == static_cast<std::int64_t>(100 * (k + 1)));
  }
  // Its step line could not be decoded: it keeps its place and the warning names it.
  CHECK(s->step(4) == 400);
  CHECK(s->tail_warning().find("(4)") != std::string::npos);
  CHECK_THROWS_AS(s->validate(), ParseError);
}

TEST_CASE("bytes that are not a zstd frame end the index there with a warning", "[store][zstd][corrupt]") {
  TempDir dir;
  std::vector<std::size_t> sizes;
  std::string bytes = kOxdHeader + zstd_frames(0, 8, &sizes);
  std::size_t at = 8;
  for (std::size_t k = 0; k < 3; ++k) at += sizes[k];
  bytes.replace(at, 4, "junk");  // frame 3's magic
  write_file(dir / "t.dat", bytes);
  auto s = TrajectoryStore::open(dir / "t.dat", kN, options_in(dir));
  check_frames(*s, 3);
  CHECK(s->tail_warning().find("frame 3 at byte " + std::to_string(at) + ": not a zstd frame") !=
        std::string::npos);
  CHECK(s->indexed_bytes() == at);
}

TEST_CASE("an error inside a compressed configuration names the frame and the line in it",
          "[store][zstd][corrupt]") {
  TempDir dir;
  std::string bad = frame_text(2);
  bad.replace(bad.find("2.5 1.25"), 3, "x.5");  // row 2 = line 5 of the configuration
  write_file(dir / "t.dat", kOxdHeader + zstd_frames(0, 2) + zstd_frame(bad) + zstd_frames(3, 2));
  const std::string file = (dir / "t.dat").string();
  auto s = TrajectoryStore::open(file, kN, options_in(dir));
  REQUIRE(s->frame_count() == 5);
  CHECK(s->step(2) == 300);
  Frame f;
  try {
    s->read_frame(2, f);
    FAIL("frame 2 read");
  } catch (const ParseError& e) {
    CHECK(e.frame() == 2);
    CHECK(std::string(e.what()).rfind(file + ": frame 2: line 5 of its configuration: ", 0) == 0);
  }
  s->read_frame(3, f);
  CHECK(f.step == 400);
}

TEST_CASE("a zstd frame holding several configurations is refused with the reason", "[store][zstd]") {
  TempDir dir;
  write_file(dir / "t.dat", zstd_frame(frame_text(0) + frame_text(1) + frame_text(2)));
  CHECK_THROWS_WITH(TrajectoryStore::open(dir / "t.dat", kN, options_in(dir)),
                    Catch::Contains(": frame 0: its zstd frame holds more than one configuration"));
}

TEST_CASE("an oxDNA compressed header of another version is refused", "[store][zstd]") {
  TempDir dir;
  write_file(dir / "t.dat", std::string("OXD\x01\x02\x03\x00\x00", 8) + zstd_frames(0, 2));
  CHECK_THROWS_WITH(TrajectoryStore::open(dir / "t.dat", kN, options_in(dir)),
                    Catch::Contains("header version 2 (only version 1 is read)"));
}

TEST_CASE("the real oxDNA compressed sample reads frame for frame like its decompressed twin",
          "[store][zstd][real]") {
  const std::filesystem::path d = synopset::test::shared_data("oxdna-runs/duplex20-zstd-85C");
  TempDir cache;
  const Topology top = read_topology(d / "generated.top");
  REQUIRE(top.size() == 40);
  REQUIRE(read_file(d / "trajectory.zst.dat").substr(0, 8) == std::string("OXD\x01\x01\x03\x00\x00", 8));
  auto z = TrajectoryStore::open(d / "trajectory.zst.dat", top.size(), options_in(cache));
  auto t = TrajectoryStore::open(d / "trajectory.dat", top.size(), options_in(cache));
  REQUIRE(t->frame_count() == 100);
  REQUIRE(z->frame_count() == 100);
  CHECK(z->tail_warning().empty());
  CHECK(z->indexed_bytes() == std::filesystem::file_size(d / "trajectory.zst.dat"));
  CHECK(z->columns() == t->columns());
  Frame a, b;
  for (std::size_t k = 0; k < 100; ++k) {
    INFO("frame " << k);
    REQUIRE(z->step(k) == t->step(k));
    z->read_frame(k, a);
    t->read_frame(k, b);
    CHECK(a.step == b.step);
    CHECK(a.box == b.box);
    CHECK(a.energy == b.energy);
    CHECK(a.r == b.r);
    CHECK(a.a1 == b.a1);
    CHECK(a.a3 == b.a3);
  }
}

TEST_CASE("steps of many zstd frames are decoded on several threads, progress counts bytes",
          "[store][zstd]") {
  TempDir dir;
  write_file(dir / "t.dat", kOxdHeader + zstd_frames(0, 300));
  for (int threads : {1, 4}) {
    StoreOptions o;
    o.use_cache = false;
    o.budget = std::make_shared<synopset::parallel::ThreadBudget>(threads);
    std::vector<double> seen;
    o.progress = [&](double p) { seen.push_back(p); };
    auto s = TrajectoryStore::open(dir / "t.dat", kN, o);
    INFO(threads << " threads");
    check_frames(*s, 300);
    REQUIRE(!seen.empty());
    CHECK(seen.back() == 1.0);
    CHECK(std::is_sorted(seen.begin(), seen.end()));
  }
}
