// libFuzzer harness: design files (`.dance`, pairs files, one-frame configurations) read by
// load_design against a fixed topology of two 20-nt strands. Only AnalysisError and ParseError may
// escape; a design's pairs are in range.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/topology.hpp"

namespace {

synopset::trajectory::Topology two_strands() {
  std::string text = "40 2\n";
  for (int i = 0; i < 40; ++i) {
    const int strand = i < 20 ? 1 : 2;
    const int first = strand == 1 ? 0 : 20;
    const int prev = i == first ? -1 : i - 1;
    const int next = i == first + 19 ? -1 : i + 1;
    text += std::to_string(strand) + " " + "ACGT"[i % 4] + " " + std::to_string(prev) + " " +
            std::to_string(next) + "\n";
  }
  return synopset::trajectory::parse_topology(text, "fuzz.top");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace synopset;
  static const trajectory::Topology top = two_strands();
  // load_design reads a file: one per process, rewritten for every input, removed at exit.
  static const struct TempFile {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("synopset-fuzz-design-" + std::to_string(::getpid()));
    ~TempFile() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  } file;
  const std::filesystem::path& path = file.path;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    const analysis::Design d = analysis::load_design(path, top);
    for (const auto& [i, j] : d.pairs())
      if (i < 0 || j < 0 || i >= 40 || j >= 40) std::abort();
    (void)d.designed_per_strand(top);
  } catch (const analysis::AnalysisError&) {
  } catch (const trajectory::ParseError&) {
  }
  return 0;
}
