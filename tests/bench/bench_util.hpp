#pragma once
// Small helpers shared by bench programs: timing, medians, /proc/self/status, BENCH lines, calibration.
#include <time.h>
#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace synopset::bench {

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU time of the calling thread (ms): unlike wall time, it does not grow when other processes share the
/// cores.
inline double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// CPU time (user + system) of the whole process so far, in seconds.
inline double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Stats {
  double median = 0, min = 0, max = 0, p99 = 0;
  std::size_t n = 0;
};

inline Stats stats_of(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.n = v.size();
  s.min = v.front();
  s.max = v.back();
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  s.p99 = v[std::min(v.size() - 1,
                     static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size()))) - 1)];
  return s;
}

/// A value from /proc/self/status in MB (e.g. "VmHWM", "RssAnon"); -1 when missing.
inline double proc_status_mb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) {
      std::istringstream ss(line.substr(key.size() + 1));
      double kb = 0;
      ss >> kb;
      return kb / 1024.0;
    }
  return -1;
}

inline std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) >= 32) o += c;
  }
  return o + "\"";
}

inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// One figure, printed as a `BENCH {...}` line on stdout (tests/bench/README.md).
struct Figure {
  std::string figure, unit, goal, baseline, note;
  double value = 0;
  double baseline_ratio = NAN;
  Stats stats;
};

inline void print_figure(const Figure& f) {
  std::string s = "BENCH {\"figure\": " + json_string(f.figure) + ", \"value\": " + json_number(f.value) +
                  ", \"unit\": " + json_string(f.unit);
  if (!f.goal.empty()) s += ", \"goal\": " + json_string(f.goal);
  if (!f.baseline.empty()) s += ", \"baseline\": " + json_string(f.baseline);
  s += ", \"baseline_ratio\": " + json_number(f.baseline_ratio);
  if (f.stats.n > 0)
    s += ", \"min\": " + json_number(f.stats.min) + ", \"max\": " + json_number(f.stats.max) +
         ", \"n\": " + std::to_string(f.stats.n);
  if (!f.note.empty()) s += ", \"note\": " + json_string(f.note);
  std::printf("%s}\n", s.c_str());
  std::fflush(stdout);
}

/// Wall time (ms) of a fixed integer workload run on `threads` threads at once, each doing the same
/// work: with two real cores two threads take as long as one; in the machine's one-core state twice.
inline double fixed_loop_ms(int threads = 2, int iterations = 40'000'000) {
  auto work = [iterations] {
    volatile std::uint64_t sink = 0;
    std::uint64_t x = 88172645463325252ull;
    for (int i = 0; i < iterations; ++i) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
    }
    sink = x;
    (void)sink;
  };
  const double t0 = now_s();
  std::vector<std::thread> ts;
  for (int i = 0; i < threads; ++i) ts.emplace_back(work);
  for (auto& t : ts) t.join();
  return 1000.0 * (now_s() - t0);
}

/// The calibration the bench programs print before and after their figures (two threads).
inline double calibration_ms() { return fixed_loop_ms(2); }

}  // namespace synopset::bench
