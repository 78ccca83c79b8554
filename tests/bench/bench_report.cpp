// Collects the BENCH lines of bench programs into one table and a JSON file (tests/bench/run), and
// measures the machine's state (`bench_report calibrate`).
//   bench_report calibrate                      -> one JSON object on stdout
//   bench_report report OUT.json CAL_BEFORE CAL_AFTER NAME=FILE...   (FILE: a program's stdout)
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_util.hpp"

using nlohmann::ordered_json;

namespace {

// The same fixed loop on one thread and on two at once: equal times mean two real cores, twice the time
// means the machine is in its one-core state.
ordered_json calibrate() {
  std::vector<double> one, two;
  for (int r = 0; r < 3; ++r) {
    one.push_back(synopset::bench::fixed_loop_ms(1, 60'000'000));
    two.push_back(synopset::bench::fixed_loop_ms(2, 60'000'000));
  }
  const double a = synopset::bench::stats_of(one).median, b = synopset::bench::stats_of(two).median;
  return {{"one_thread_ms", a},
          {"two_threads_ms", b},
          {"ratio", b / a},
          {"state", b / a < 1.4 ? "two-core" : "one-core"}};
}

std::string fmt(const ordered_json& v, int prec = 3) {
  if (!v.is_number()) return v.is_null() ? "-" : v.dump();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v.get<double>());
  return buf;
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s += std::string(w - s.size(), ' ');
  return s;
}

int report(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: bench_report report OUT.json CAL_BEFORE.json CAL_AFTER.json NAME=FILE...\n";
    return 2;
  }
  ordered_json out;
  auto read_json = [](const std::string& p) {
    std::ifstream in(p);
    ordered_json j;
    try {
      in >> j;
    } catch (...) {
      j = nullptr;
    }
    return j;
  };
  out["calibration_before"] = read_json(argv[3]);
  out["calibration_after"] = read_json(argv[4]);
  out["programs"] = ordered_json::array();
  out["figures"] = ordered_json::array();
  for (int i = 5; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    const std::string name = arg.substr(0, eq), file = arg.substr(eq + 1);
    std::ifstream in(file);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      if (line.rfind("BENCH ", 0) != 0) continue;
      try {
        ordered_json f = ordered_json::parse(line.substr(6));
        f["program"] = name;
        out["figures"].push_back(f);
        ++n;
      } catch (...) {
        std::cerr << name << ": unparsable BENCH line: " << line << "\n";
      }
    }
    out["programs"].push_back({{"name", name}, {"figures", n}});
  }
  std::ofstream(argv[2]) << out.dump(2) << "\n";
  // Columns as wide as their longest cell.
  std::vector<std::vector<std::string>> rows{
      {"figure", "value", "unit", "goal", "vs baseline", "min-max", "n", "program"}};
  for (const auto& f : out["figures"])
    rows.push_back({f.value("figure", "?"), fmt(f.value("value", ordered_json())), f.value("unit", ""),
                    f.value("goal", ""), f.contains("baseline_ratio") ? fmt(f["baseline_ratio"]) : "-",
                    f.contains("min") ? fmt(f["min"]) + " - " + fmt(f["max"]) : "-",
                    f.contains("n") ? fmt(f["n"]) : "-", f.value("program", "")});
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size() + 2);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string line;
    for (std::size_t c = 0; c < rows[i].size(); ++c) line += pad(rows[i][c], width[c]);
    std::cout << line << "\n";
    if (i == 0) std::cout << std::string(line.size(), '-') << "\n";
  }
  for (const char* k : {"calibration_before", "calibration_after"})
    if (out[k].is_object())
      std::cout << k << ": " << out[k].value("state", "?") << " (1 thread " << fmt(out[k]["one_thread_ms"])
                << " ms, 2 threads " << fmt(out[k]["two_threads_ms"]) << " ms)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "calibrate") {
    std::cout << calibrate().dump() << "\n";
    return 0;
  }
  if (mode == "report") return report(argc, argv);
  std::cerr << "usage: bench_report calibrate | report OUT.json CAL_BEFORE CAL_AFTER NAME=FILE...\n";
  return 2;
}
