// bench_bonds: SynopBond table throughput (SPEC §6: >= 5,000 frames/s for 768 nt on 2 cores), split into
// parsing (TrajectoryStore::read_frame) and pairing (cell list + statuses + strand counts), on the Snodin
// sample replicated to >= 20,000 frames and on a 10^5-nucleotide demo structure.
// Options: --data-dir DIR (uses DIR/demo-100k when present), --tmp-dir DIR, --quick, --frames N.
#include <sys/statvfs.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/analysis/synopbond_table.hpp"
#include "synopset/demo/demo_writer.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"

namespace fs = std::filesystem;
namespace an = synopset::analysis;
namespace tr = synopset::trajectory;
using namespace synopset::bench;

namespace {

struct Args {
  fs::path data_dir, tmp_dir = fs::temp_directory_path();
  bool quick = false;
  std::size_t frames = 20000;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const bool has_value = i + 1 < argc;
    if (s == "--data-dir" && has_value)
      a.data_dir = argv[++i];
    else if (s == "--tmp-dir" && has_value)
      a.tmp_dir = argv[++i];
    else if (s == "--frames" && has_value)
      a.frames = std::stoul(argv[++i]);
    else if (s == "--quick")
      a.quick = true;
  }
  if (a.quick) a.frames = std::min<std::size_t>(a.frames, 2000);
  return a;
}

double free_gb(const fs::path& dir) {
  struct statvfs st {};
  if (statvfs(dir.c_str(), &st) != 0) return 0;
  return static_cast<double>(st.f_bavail) * st.f_frsize / 1e9;
}

// The Snodin sample's 10 frames repeated with increasing steps.
std::uint64_t replicate(const fs::path& source, const fs::path& out_path, std::size_t frames) {
  std::ifstream in(source, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  std::vector<std::string> bodies;  // each frame without its `t = ` line
  for (std::size_t p = 0; p < text.size();) {
    const std::size_t next = text.find("\nt = ", p);
    const std::size_t end = next == std::string::npos ? text.size() : next + 1;
    bodies.push_back(text.substr(text.find('\n', p) + 1, end - text.find('\n', p) - 1));
    p = end;
  }
  std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
  std::uint64_t bytes = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::string head = "t = " + std::to_string(1000 * (f + 1)) + "\n";
    out << head << bodies[f % bodies.size()];
    bytes += head.size() + bodies[f % bodies.size()].size();
  }
  return bytes;
}

// Parse-only rate on one thread over frames [0, n).
double parse_rate(const tr::TrajectoryStore& store, std::size_t n) {
  tr::Frame f;
  const double t0 = now_s();
  for (std::size_t i = 0; i < n; ++i) store.read_frame(i, f);
  return static_cast<double>(n) / (now_s() - t0);
}

// Pairing-only rate on one thread: pairs + statuses + strand counts on preloaded frames.
double pairing_rate(const tr::Topology& top, const an::Design& design, const std::vector<tr::Frame>& frames,
                    std::size_t n, std::size_t& pairs_seen) {
  an::PairFinder finder(top, {});
  std::vector<an::Pair> pairs;
  std::vector<an::Status> status;
  std::vector<std::int32_t> scratch;
  an::StrandCounts counts;
  pairs_seen = 0;
  const double t0 = now_s();
  for (std::size_t i = 0; i < n; ++i) {
    const tr::Frame& f = frames[i % frames.size()];
    finder.find_into(f, pairs);
    an::compute_status_into(top, design, pairs, status, scratch);
    an::count_strands_into(top, status, pairs, counts);
    pairs_seen += pairs.size();
  }
  return static_cast<double>(n) / (now_s() - t0);
}

double table_rate(const tr::TrajectoryStore& store, const tr::Topology& top, const an::Design& design,
                  int threads) {
  an::BondTableOptions o;
  o.budget = std::make_shared<synopset::parallel::ThreadBudget>(threads);
  o.use_cache = false;
  an::SynopBondTable table(store, top, design, o);
  const double t0 = now_s();
  table.run();
  return static_cast<double>(table.frames_done()) / (now_s() - t0);
}

Figure figure(const std::string& name, const std::vector<double>& v, const std::string& unit,
              std::string goal, std::string note) {
  Figure f;
  f.figure = name;
  f.stats = stats_of(v);
  f.value = f.stats.median;
  f.unit = unit;
  f.goal = std::move(goal);
  f.note = std::move(note);
  return f;
}

void bench_768(const Args& a, const fs::path& work) {
  const fs::path d = synopset::test::shared_data("snodin-plane-37C");
  const tr::Topology top = tr::read_topology(d / "generated.top");
  const double need_gb = 0.22 * static_cast<double>(a.frames) / 1000.0 + 0.5;
  if (free_gb(work) < need_gb) throw std::runtime_error("not enough free disk in " + work.string());
  const fs::path traj = work / "snodin-replicated.dat";
  const double t0 = now_s();
  const std::uint64_t bytes = replicate(d / "trajectory_sim_10Frame.dat", traj, a.frames);
  std::cerr << "bench_bonds: wrote " << a.frames << " frames (" << bytes / 1e9 << " GB) in " << now_s() - t0
            << " s\n";
  tr::StoreOptions so;
  so.cache_dir = work / "cache";
  auto store = tr::TrajectoryStore::open(traj, top.size(), so);
  std::vector<tr::Frame> frames(10);
  for (std::size_t i = 0; i < 10; ++i) store->read_frame(i, frames[i]);
  const an::Design design = an::load_design(d / "sim_10Frame.dance", top);
  const int reps = a.quick ? 2 : 3;
  const std::size_t sample = std::min<std::size_t>(a.frames, a.quick ? 2000 : 5000);
  std::vector<double> parse, pairing, t1, t2;
  std::size_t pairs_seen = 0;
  for (int r = 0; r < reps; ++r) {  // interleaved: parse, pairing, table 1 thread, table 2 threads
    parse.push_back(parse_rate(*store, sample));
    pairing.push_back(pairing_rate(top, design, frames, sample, pairs_seen));
    t1.push_back(table_rate(*store, top, design, 1));
    t2.push_back(table_rate(*store, top, design, 2));
    std::cerr << "bench_bonds: 768 nt rep " << r << ": parse " << parse.back() << ", pairing "
              << pairing.back() << ", table 1t " << t1.back() << ", 2t " << t2.back() << " frames/s\n";
  }
  const std::string n = std::to_string(a.frames) + " frames of the Snodin sample (768 nt), page cache warm";
  print_figure(figure("bonds_768_table_2threads", t2, "frames/s", ">= 5000 frames/s (768 nt, 2 cores)", n));
  Figure f1 = figure("bonds_768_table_1thread", t1, "frames/s", "", n);
  print_figure(f1);
  print_figure(figure("bonds_768_parse_1thread", parse, "frames/s", "parse < 1 ms/frame",
                      "TrajectoryStore::read_frame only, " + std::to_string(sample) + " frames"));
  Figure fp = figure("bonds_768_pairing_1thread", pairing, "frames/s", "",
                     "cell list + statuses + strand counts on parsed frames, " +
                         std::to_string(pairs_seen / sample) + " pairs/frame");
  print_figure(fp);
  const double parse_ms = 1000.0 / stats_of(parse).median, pair_ms = 1000.0 / stats_of(pairing).median;
  Figure share;
  share.figure = "bonds_768_parse_share";
  share.value = parse_ms / (parse_ms + pair_ms);
  share.unit = "fraction";
  share.note =
      "parse " + json_number(parse_ms) + " ms + pairing " + json_number(pair_ms) + " ms per frame (1 thread)";
  print_figure(share);
  fs::remove(traj);
}

void bench_100k(const Args& a, const fs::path& work) {
  fs::path dir = a.data_dir / "demo-100k";
  if (a.data_dir.empty() || !fs::exists(dir / synopset::demo::kManifestFile)) {
    dir = work / "demo-100k";
    synopset::demo::DemoOptions o;
    o.nucleotides = 100000;
    o.frames = a.quick ? 10 : 40;
    synopset::demo::write_demo(dir, o);
  }
  const tr::Topology top = tr::read_topology(dir / synopset::demo::kTopologyFile);
  tr::StoreOptions so;
  so.cache_dir = work / "cache";
  auto store = tr::TrajectoryStore::open(dir / synopset::demo::kTrajectoryFile, top.size(), so);
  const an::Design design = an::load_design(dir / synopset::demo::kPairsFile, top);
  const std::size_t n = store->frame_count();
  std::vector<tr::Frame> frames(std::min<std::size_t>(n, 4));
  for (std::size_t i = 0; i < frames.size(); ++i) store->read_frame(i * (n / frames.size()), frames[i]);
  std::vector<double> parse, pairing, t2;
  std::size_t pairs_seen = 0;
  for (int r = 0; r < (a.quick ? 1 : 3); ++r) {
    parse.push_back(parse_rate(*store, std::min<std::size_t>(n, 10)));
    pairing.push_back(pairing_rate(top, design, frames, 10, pairs_seen));
    t2.push_back(table_rate(*store, top, design, 2));
  }
  const std::string note = std::to_string(top.size()) + " nt, " + std::to_string(top.strand_count()) +
                           " strands, " + std::to_string(n) + " demo frames";
  print_figure(figure("bonds_100k_table_2threads", t2, "frames/s", "", note));
  print_figure(figure("bonds_100k_parse_1thread", parse, "frames/s", "", note));
  print_figure(figure("bonds_100k_pairing_1thread", pairing, "frames/s", "",
                      note + ", " + std::to_string(pairs_seen / 10) + " pairs/frame"));
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  std::string tmpl = (a.tmp_dir / "bench-bonds-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) {
    std::cerr << "bench_bonds: cannot make a directory in " << a.tmp_dir << "\n";
    return 1;
  }
  const fs::path work = tmpl;
  int status = 0;
  try {
    const double cal0 = calibration_ms();
    bench_768(a, work);
    bench_100k(a, work);
    const double cal1 = calibration_ms();
    Figure cal;
    cal.figure = "bonds_calibration";
    cal.value = 0.5 * (cal0 + cal1);
    cal.unit = "ms";
    cal.note = "fixed 2-thread loop before " + json_number(cal0) + " ms, after " + json_number(cal1) +
               " ms (about 240 ms with two real cores)";
    print_figure(cal);
  } catch (const std::exception& e) {
    std::cerr << "bench_bonds: " << e.what() << "\n";
    status = 1;
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  return status;
}
