#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "synopset/demo/script.hpp"
#include "synopset/parallel/thread_budget.hpp"

namespace synopset::demo {

/// What `synopset demo` makes.
struct DemoOptions {
  std::size_t nucleotides = 768;  ///< target size; the tile rounds it (see Tile)
  std::size_t frames = 2000;
  Kind kind = Kind::kAssembly;
  std::uint64_t seed = 1;
  /// Where the frames' text is made (default: one worker per core); the bytes do not depend on it.
  std::shared_ptr<parallel::ThreadBudget> budget = parallel::default_budget();
  std::uint64_t first_step = 1000, step_interval = 1000;
  /// Write the trajectory as oxDNA's compressed format (`trajectory_compression = true`): an 8-byte
  /// header, then one zstd frame (level 3) per configuration, to kCompressedTrajectoryFile.
  bool compress = false;
  /// Called from the writing thread with the fraction of frames written.
  std::function<void(double)> progress;
};

/// What was written.
struct DemoResult {
  std::size_t nucleotides = 0, strands = 0, frames = 0;
  std::uint64_t trajectory_bytes = 0;  ///< bytes of the trajectory file (compressed when compress)
  std::filesystem::path trajectory;    ///< the trajectory file written
  double seconds = 0;                  ///< wall time of the whole write
};

/// File names inside the output directory.
inline constexpr const char* kTopologyFile = "demo.top";
inline constexpr const char* kTrajectoryFile = "trajectory.dat";
inline constexpr const char* kCompressedTrajectoryFile = "trajectory.zst.dat";  ///< with compress
inline constexpr const char* kPairsFile = "design_pairs.txt";
inline constexpr const char* kLayout2dFile = "demo.finalShape";
inline constexpr const char* kLayout3dFile = "demo.finalShape3D";
inline constexpr const char* kManifestFile = "dataset.json";  ///< written last: its presence means complete

/// Writes a classic topology, a 15-column trajectory, the design pairs (`i j`, 0-based, i < j), 2D and 3D
/// layouts and a dataset.json manifest into out_dir (created if needed). Deterministic per options
/// (threads do not change the bytes). Throws std::runtime_error when a file cannot be written.
DemoResult write_demo(const std::filesystem::path& out_dir, const DemoOptions& options);

/// Appends the text of trajectory frame f (header and rows) to out.
void append_frame_text(const Script& script, std::size_t f, const DemoOptions& options, std::string& out);

}  // namespace synopset::demo
