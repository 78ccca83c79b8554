#pragma once
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "synopset/scene/source.hpp"

namespace synopset::net {

/// A dataset directory cannot be served: no or several candidates for a role, a bad manifest, a bad
/// id. what() names the directory (or manifest file) and lists the candidates.
class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The files of one dataset (SPEC §5), absolute or relative to the working directory.
struct DatasetFiles {
  std::filesystem::path dir;
  std::string id;    ///< [A-Za-z0-9._-]: the manifest's id or the directory name
  std::string name;  ///< display name (manifest `name`, else the id)
  std::filesystem::path topology;
  std::filesystem::path trajectory;
  std::filesystem::path design;    ///< empty: infer from the trajectory
  std::filesystem::path layout2d;  ///< empty: generate
  std::filesystem::path layout3d;  ///< empty: generate
  std::string model;               ///< "oxdna2" / "oxdna1", empty: from input* files, else oxdna2
  std::vector<int> strand_order;   ///< 1-based strand ids, empty: topology order
};

/// Finds a dataset's files: from `dataset.json` when present (keys id, name, topology, trajectory,
/// design, layout2d, layout3d, model, strand_order; paths relative to the directory), otherwise by
/// name (topology *.top; trajectory = the .dat/.conf/.oxdna with more than one frame; a one-frame
/// configuration = design configuration; *.dance or *pairs*.txt = design, preferred over a
/// configuration; *.finalShape / *.finalShape3D = layouts; hb_*, frame_steps*, input*, energy*, log*,
/// last_conf* ignored). Throws DatasetError on ambiguity, listing the candidates.
/// Manifest paths must stay inside `dir` (no absolute paths, no `..` leaving it; symbolic links inside
/// the directory are followed) unless `allow_outside_paths`.
DatasetFiles discover_dataset(const std::filesystem::path& dir, bool allow_outside_paths = false);

/// The scene pipeline's view of a dataset's files; the model is `model` (`serve --model`, `--model` of
/// a command) unless empty, else the manifest's; input* files are looked for in the dataset directory.
scene::SourceFiles source_files(const DatasetFiles& files, const std::string& model = {});

/// The part of an error message that may be published (REST, WebSocket): a leading file path shortened
/// to its basename (`basename:line: message`) and quoted file text cut (", got '...'", ": '...'").
/// The full message belongs in the server log.
std::string public_error(const std::string& message);

}  // namespace synopset::net
