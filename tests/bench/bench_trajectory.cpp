// Trajectory store benchmark (SPEC §6 "Open", "Frame access", "Memory"): on a generated trajectory of a
// few GB, index throughput vs `cat FILE > /dev/null` (interleaved), reopen with the index cache, one-frame
// parse, random seek + parse p50/p99 (pread vs mmap), peak RSS and RssAnon; the same frames compressed
// (oxDNA's zstd format) against text: index and read_frame. Prints BENCH lines.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "bench_util.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/trajectory/frame_parser.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace fs = std::filesystem;
using namespace synopset;
using bench::Figure;
using bench::now_s;
using bench::print_figure;
using bench::stats_of;

namespace {

struct Args {
  fs::path tmp_dir = "/tmp";
  double size_gb = 3.0;
  bool full = false, quick = false;
  int reps = 5;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (s == "--tmp-dir")
      a.tmp_dir = value();
    else if (s == "--size-gb")
      a.size_gb = std::atof(value().c_str());
    else if (s == "--full")
      a.full = true;
    else if (s == "--quick")
      a.quick = true;
    else if (s == "--reps")
      a.reps = std::atoi(value().c_str());
    else if (s == "--data-dir")
      value();  // accepted (convention); this bench makes its own file
  }
  if (a.full) a.size_gb = std::max(a.size_gb, 12.0);
  if (a.quick) {
    a.size_gb = std::min(a.size_gb, 0.5);
    a.reps = std::min(a.reps, 3);
  }
  return a;
}

double free_gb(const fs::path& dir) {
  struct statvfs st {};
  if (::statvfs(dir.c_str(), &st) != 0) return 0;
  return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize) / 1e9;
}

double time_cat(const fs::path& file) {
  const std::string cmd = "cat '" + file.string() + "' > /dev/null";
  const double t0 = now_s();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cat failed");
  return now_s() - t0;
}

double time_index(const fs::path& file, std::size_t n, int threads) {
  trajectory::StoreOptions o;
  o.use_cache = false;
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(threads);
  const double t0 = now_s();
  auto s = trajectory::TrajectoryStore::open(file, n, o);
  return now_s() - t0;
}

void bench_index(const fs::path& file, std::size_t n, const Args& a) {
  const double gb = static_cast<double>(fs::file_size(file)) / 1e9;
  time_cat(file);  // warm the page cache once; both variants then read the same cached pages
  std::vector<double> cat, idx, idx1;
  for (int r = 0; r < a.reps; ++r) {  // interleaved: cat, index, index on one thread
    cat.push_back(time_cat(file));
    idx.push_back(time_index(file, n, 0));
    idx1.push_back(time_index(file, n, 1));
    std::cerr << "  rep " << r << ": cat " << cat.back() << " s, index " << idx.back()
              << " s, index(1 thread) " << idx1.back() << " s\n";
  }
  const auto c = stats_of(cat), i = stats_of(idx), i1 = stats_of(idx1);
  Figure f{"index_throughput",  "GB/s", ">= 0.7 x cat", "cat FILE > /dev/null", "", gb / i.median,
           c.median / i.median, {}};
  f.stats = {gb / i.median, gb / i.max, gb / i.min, 0, i.n};
  f.note = std::to_string(gb).substr(0, 5) + " GB file, page cache warm; cat " +
           std::to_string(gb / c.median).substr(0, 5) + " GB/s";
  print_figure(f);
  Figure f1{"index_throughput_1thread", "GB/s", "", "cat FILE > /dev/null", "", gb / i1.median,
            c.median / i1.median,       {}};
  f1.stats = {gb / i1.median, gb / i1.max, gb / i1.min, 0, i1.n};
  print_figure(f1);
  Figure fc{"cat_throughput", "GB/s", "", "", "", gb / c.median, NAN, {}};
  fc.stats = {gb / c.median, gb / c.max, gb / c.min, 0, c.n};
  print_figure(fc);
}

void bench_reopen(const fs::path& file, std::size_t n, const fs::path& cache, const Args& a) {
  trajectory::StoreOptions o;
  o.cache_dir = cache;
  trajectory::TrajectoryStore::open(file, n, o);  // writes the cache
  std::vector<double> ms;
  for (int r = 0; r < std::max(a.reps, 5); ++r) {
    const double t0 = now_s();
    auto s = trajectory::TrajectoryStore::open(file, n, o);
    ms.push_back(1000 * (now_s() - t0));
    if (!s->last_stats().cache_loaded)
      std::cerr << "  warning: cache not used: " << s->last_stats().cache_note << "\n";
  }
  const auto s = stats_of(ms);
  Figure f{"reopen_with_cache", "ms", "< 200 ms", "", "", s.median, NAN, s};
  print_figure(f);
}

// One frame parsed from memory (no I/O), and the same bytes only read with pread (baseline).
void bench_parse(const trajectory::TrajectoryStore& store, const std::string& label) {
  const std::size_t k = store.frame_count() / 2;
  const auto span = store.frame_span(k);
  std::string text(span.end - span.begin, '\0');
  const int fd = ::open(store.path().c_str(), O_RDONLY);
  std::vector<double> parse_ms, read_ms, cpu_ms;
  trajectory::Frame f;
  const int reps = store.nucleotides() > 10000 ? 20 : 300;
  for (int r = 0; r < reps; ++r) {
    double t0 = now_s();
    if (::pread(fd, text.data(), text.size(), static_cast<off_t>(span.begin)) !=
        static_cast<ssize_t>(text.size()))
      throw std::runtime_error("pread");
    read_ms.push_back(1000 * (now_s() - t0));
    t0 = now_s();
    const double c0 = bench::thread_cpu_ms();
    trajectory::parse_frame(text, store.nucleotides(), {store.path().string(), span.line, 0}, f);
    cpu_ms.push_back(bench::thread_cpu_ms() - c0);
    parse_ms.push_back(1000 * (now_s() - t0));
  }
  ::close(fd);
  const auto p = stats_of(parse_ms), rd = stats_of(read_ms);
  Figure fig{"frame_parse_" + label,       "ms", store.nucleotides() <= 1000 ? "< 1 ms" : "",
             "pread of the frame's bytes", "",   p.median,
             p.median / rd.median,         p};
  fig.note = std::to_string(text.size() / 1024) + " KB of text, " +
             std::to_string(static_cast<int>(text.size() / 1e6 / (p.median / 1000))) + " MB/s";
  print_figure(fig);
  const auto c = stats_of(cpu_ms);
  Figure cf{"frame_parse_" + label + "_cpu", "ms", "", "", "", c.median, NAN, c};
  cf.note = "CPU time of the parsing thread (wall time above also counts waiting for a shared core)";
  print_figure(cf);
}

// Random frames: pread + parse (what the store does) against parsing straight from an mmap, interleaved.
void bench_seek(const trajectory::TrajectoryStore& store, const Args& a, double& hwm_before_map) {
  const std::size_t frames = store.frame_count();
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<std::size_t> pick(0, frames - 1);
  const std::size_t samples = a.quick ? 500 : 2000;
  hwm_before_map = bench::proc_status_mb("VmHWM");
  const int fd = ::open(store.path().c_str(), O_RDONLY);
  const std::size_t len = fs::file_size(store.path());
  void* map = ::mmap(nullptr, len, PROT_READ, MAP_SHARED, fd, 0);
  std::vector<double> pread_ms, mmap_ms, cpu_ms;
  trajectory::Frame f;
  for (std::size_t s = 0; s < samples; ++s) {
    std::size_t k = pick(rng);
    double t0 = now_s();
    const double c0 = bench::thread_cpu_ms();
    store.read_frame(k, f);
    cpu_ms.push_back(bench::thread_cpu_ms() - c0);
    pread_ms.push_back(1000 * (now_s() - t0));
    k = pick(rng);
    const auto span = store.frame_span(k);
    t0 = now_s();
    trajectory::parse_frame(
        std::string_view(static_cast<const char*>(map) + span.begin, span.end - span.begin),
        store.nucleotides(), {store.path().string(), span.line, 0}, f);
    mmap_ms.push_back(1000 * (now_s() - t0));
  }
  ::munmap(map, len);
  ::close(fd);
  const auto p = stats_of(pread_ms), m = stats_of(mmap_ms);
  Figure f50{"seek_parse_p50", "ms", "", "", "", p.median, NAN, p};
  f50.note = "random frames, pread + parse (the store's path)";
  print_figure(f50);
  Figure f99{"seek_parse_p99", "ms", "< 5 ms", "", "", p.p99, NAN, p};
  print_figure(f99);
  const auto c = stats_of(cpu_ms);
  Figure fc{"seek_parse_cpu_p99", "ms", "", "", "", c.p99, NAN, c};
  fc.note = "CPU time of the reading thread (p50 " + std::to_string(c.median).substr(0, 5) +
            " ms): wall p99 also counts waiting for a shared core";
  print_figure(fc);
  Figure fm{"seek_parse_mmap_p50", "ms", "", "pread + parse p50", "", m.median, m.median / p.median, m};
  fm.note = "parse straight from a shared mapping; p99 " + std::to_string(m.p99).substr(0, 5) + " ms";
  print_figure(fm);
}

// The same demo frames as text and as oxDNA's compressed format (one zstd frame per configuration):
// indexing without cache and read_frame at random frames (pread + decompress + parse), interleaved.
void bench_zstd(const fs::path& dir, demo::DemoOptions o, const Args& a) {
  o.frames = a.quick ? 500 : 4000;
  const auto plain = demo::write_demo(dir / "plain", o);
  o.compress = true;
  const auto packed = demo::write_demo(dir / "zstd", o);
  std::vector<double> text_s, zstd_s;
  for (int r = 0; r < a.reps; ++r) {
    text_s.push_back(time_index(plain.trajectory, plain.nucleotides, 0));
    zstd_s.push_back(time_index(packed.trajectory, packed.nucleotides, 0));
  }
  const auto t = stats_of(text_s), z = stats_of(zstd_s);
  const double frames = static_cast<double>(o.frames);
  Figure fi{"zstd_index_frames_per_s", "frames/s",          "", "index of the same frames as text", "",
            frames / z.median,         t.median / z.median, {}};
  fi.stats = {frames / z.median, frames / z.max, frames / z.min, 0, z.n};
  fi.note = std::to_string(o.frames) + " frames of 768 nt, " + std::to_string(packed.trajectory_bytes >> 20) +
            " MiB compressed, " + std::to_string(plain.trajectory_bytes >> 20) + " MiB as text (indexed at " +
            std::to_string(static_cast<int>(frames / t.median)) + " frames/s); page cache warm";
  print_figure(fi);
  trajectory::StoreOptions so;
  so.use_cache = false;
  auto ts = trajectory::TrajectoryStore::open(plain.trajectory, plain.nucleotides, so);
  auto zs = trajectory::TrajectoryStore::open(packed.trajectory, packed.nucleotides, so);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, o.frames - 1);
  std::vector<double> text_ms, zstd_ms;
  trajectory::Frame f;
  for (int s = 0; s < (a.quick ? 200 : 1000); ++s) {
    const std::size_t k = pick(rng);
    double t0 = now_s();
    ts->read_frame(k, f);
    text_ms.push_back(1000 * (now_s() - t0));
    t0 = now_s();
    zs->read_frame(k, f);
    zstd_ms.push_back(1000 * (now_s() - t0));
  }
  const auto tr = stats_of(text_ms), zr = stats_of(zstd_ms);
  Figure fr{"zstd_read_frame_768nt", "ms", "", "read_frame of the same frame as text", "", zr.median,
            zr.median / tr.median,   zr};
  fr.note =
      "random frames, pread + decompress + parse; as text " + std::to_string(tr.median).substr(0, 5) + " ms";
  print_figure(fr);
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  try {
    const double cal0 = bench::calibration_ms();
    fs::create_directories(a.tmp_dir);
    const fs::path dir = a.tmp_dir / ("synopset-bench-trajectory-" + std::to_string(::getpid()));
    double size_gb = a.size_gb;
    const double avail = free_gb(a.tmp_dir);
    if (size_gb * 1.05 + 2.0 > avail) {
      size_gb = std::max(0.0, (avail - 2.0) / 1.05);
      std::cerr << "bench_trajectory: only " << avail << " GB free in " << a.tmp_dir << ": using " << size_gb
                << " GB\n";
    }
    if (size_gb < 0.1) throw std::runtime_error("not enough free disk in " + a.tmp_dir.string());
    demo::DemoOptions o;
    o.nucleotides = 768;
    o.frames = static_cast<std::size_t>(size_gb * 1e9 / (768.0 * 131 + 80));
    o.kind = demo::Kind::kDisassembly;
    std::cerr << "bench_trajectory: generating " << o.frames << " frames (~" << size_gb << " GB) in " << dir
              << "\n";
    const double cpu0 = bench::process_cpu_s();
    const auto gen = demo::write_demo(dir, o);
    const double cpu_s = bench::process_cpu_s() - cpu0;
    Figure g{"demo_write", "MB/s", ">= 300 MB/s", "", "", gen.trajectory_bytes / 1e6 / gen.seconds, NAN, {}};
    g.note = "synopset demo, 768 nt, to " + a.tmp_dir.string() + " (disk write speed included)";
    print_figure(g);
    Figure gc{"demo_write_per_cpu_second", "MB/s", "", "", "", gen.trajectory_bytes / 1e6 / cpu_s, NAN, {}};
    gc.note = "bytes per second of process CPU time (all threads): the rate without disk or core contention";
    print_figure(gc);
    const fs::path traj = dir / demo::kTrajectoryFile;
    bench_index(traj, gen.nucleotides, a);
    bench_reopen(traj, gen.nucleotides, dir / "cache", a);
    trajectory::StoreOptions so;
    so.cache_dir = dir / "cache";
    auto store = trajectory::TrajectoryStore::open(traj, gen.nucleotides, so);
    bench_parse(*store, "768nt");
    double hwm = 0;
    bench_seek(*store, a, hwm);
    {  // a 10^5-nucleotide frame
      demo::DemoOptions big;
      big.nucleotides = 100000;
      big.frames = 6;
      const auto r = demo::write_demo(dir / "big", big);
      trajectory::StoreOptions bo;
      bo.cache_dir = dir / "cache";
      auto bs = trajectory::TrajectoryStore::open(dir / "big" / demo::kTrajectoryFile, r.nucleotides, bo);
      bench_parse(*bs, "1e5nt");
    }
    Figure rss{"bench_peak_rss", "MB", "", "", "", hwm, NAN, {}};
    rss.note = "VmHWM before the mmap comparison (mapped pages count in VmHWM), incl. generator buffers";
    print_figure(rss);
    Figure anon{"bench_rss_anon",
                "MB",
                "< 400 MB (server, 37 GB)",
                "",
                "",
                bench::proc_status_mb("RssAnon"),
                NAN,
                {}};
    anon.note = "RssAnon after the seeks and the 10^5-nt parse, store of " +
                std::to_string(store->frame_count()) +
                " frames open (before the zstd comparison, whose generator buffers would count)";
    print_figure(anon);
    bench_zstd(dir / "zstd-vs-text", o, a);
    store.reset();
    fs::remove_all(dir);
    const double cal1 = bench::calibration_ms();
    Figure cal{"calibration_trajectory", "ms", "", "", "", std::max(cal0, cal1), NAN, {}};
    cal.note = "2-thread fixed loop before " + std::to_string(static_cast<int>(cal0)) + " ms, after " +
               std::to_string(static_cast<int>(cal1)) + " ms";
    print_figure(cal);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_trajectory: " << e.what() << "\n";
    return 1;
  }
}
