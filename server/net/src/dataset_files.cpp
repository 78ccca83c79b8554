#include "synopset/net/dataset_files.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "synopset/analysis/model.hpp"
#include "synopset/net/http_types.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::net {
namespace fs = std::filesystem;
namespace {

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool ignored(const std::string& name) {
  for (const char* p : {"hb_", "frame_steps", "input", "energy", "log", "last_conf", "."})
    if (starts_with(name, p)) return true;
  return name == "dataset.json";
}

std::string list(const std::vector<fs::path>& files) {
  std::string out;
  for (const auto& f : files) out += (out.empty() ? "" : ", ") + f.filename().string();
  return out;
}

/// Exactly one of `candidates` (or none when optional); else a DatasetError naming the role.
fs::path pick(const fs::path& dir, const char* role, std::vector<fs::path> candidates, bool required) {
  std::sort(candidates.begin(), candidates.end());
  if (candidates.size() > 1)
    throw DatasetError(dir.string() + ": ambiguous " + role + ": " + list(candidates) +
                       " (write a dataset.json naming the files)");
  if (candidates.empty()) {
    if (required) throw DatasetError(dir.string() + ": no " + role + " found");
    return {};
  }
  return candidates.front();
}

std::string dir_name(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::string id_from(const fs::path& dir, const std::string& id, const std::string& where) {
  if (!valid_dataset_id(id))
    throw DatasetError(where + ": dataset id '" + id + "' must be 1-128 characters of [A-Za-z0-9._-]");
  (void)dir;
  return id;
}

/// A manifest path that stays inside the dataset directory: relative, and no `..` leaving it.
bool stays_inside(const fs::path& p) {
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) return false;
  const fs::path n = p.lexically_normal();
  return n.empty() || *n.begin() != "..";
}

DatasetFiles from_manifest(const fs::path& dir, const fs::path& manifest, bool allow_outside) {
  std::ifstream in(manifest);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw DatasetError(manifest.string() + ":1: not a JSON object");
  auto str = [&](const char* key) -> std::string {
    auto it = j.find(key);
    if (it == j.end() || it->is_null()) return {};
    if (!it->is_string()) throw DatasetError(manifest.string() + ": '" + key + "' must be a string");
    return it->get<std::string>();
  };
  auto path = [&](const char* key) -> fs::path {
    const std::string s = str(key);
    if (!s.empty() && !allow_outside && !stays_inside(s))
      throw DatasetError(manifest.string() + ": '" + key +
                         "' points outside the dataset directory (serve --allow-outside-paths allows it): '" +
                         s + "'");
    return s.empty() ? fs::path{} : dir / s;
  };
  DatasetFiles f;
  f.dir = dir;
  const std::string id = str("id");
  f.id = id_from(dir, id.empty() ? dir_name(dir) : id, manifest.string());
  f.name = str("name").empty() ? f.id : str("name");
  f.topology = path("topology");
  f.trajectory = path("trajectory");
  if (f.topology.empty() || f.trajectory.empty())
    throw DatasetError(manifest.string() + ": 'topology' and 'trajectory' are required");
  f.design = path("design");
  f.layout2d = path("layout2d");
  f.layout3d = path("layout3d");
  f.model = str("model");
  if (!f.model.empty() && !analysis::parse_model(f.model))
    throw DatasetError(manifest.string() + ": 'model' must be oxdna2 or oxdna1");
  if (auto it = j.find("strand_order"); it != j.end() && !it->is_null()) {
    if (!it->is_array()) throw DatasetError(manifest.string() + ": 'strand_order' must be an array");
    for (const auto& v : *it) {
      if (!v.is_number_integer() || v.get<int>() < 1)
        throw DatasetError(manifest.string() + ": 'strand_order' must list strand ids >= 1");
      f.strand_order.push_back(v.get<int>());
    }
  }
  for (const fs::path* p : {&f.topology, &f.trajectory})
    if (!fs::is_regular_file(*p))
      throw DatasetError(manifest.string() + ": no such file: '" + p->string() + "'");
  return f;
}

}  // namespace

std::string public_error(const std::string& message) {
  // "PATH[:LINE]: rest": the path becomes its basename (the line number stays with it).
  std::string head, rest = message;
  if (const auto colon = message.find(": "); colon != std::string::npos) {
    head = fs::path(message.substr(0, colon)).filename().string() + ": ";
    rest = message.substr(colon + 2);
  }
  for (const char* quote : {", got '", ": '"})
    if (const auto at = rest.find(quote); at != std::string::npos) rest.resize(at);
  // "unknown base 'X'", "unknown model 'X'": the quoted word is file text.
  if (const auto u = rest.find("unknown "); u != std::string::npos)
    if (const auto q = rest.find(" '", u); q != std::string::npos) rest.resize(q);
  return head + rest;
}

scene::SourceFiles source_files(const DatasetFiles& files, const std::string& model) {
  scene::SourceFiles f;
  f.topology = files.topology;
  f.trajectory = files.trajectory;
  f.design = files.design;
  f.layout2d = files.layout2d;
  f.layout3d = files.layout3d;
  f.model = !model.empty() ? model : files.model;
  f.model_dir = files.dir;
  return f;
}

DatasetFiles discover_dataset(const fs::path& dir, bool allow_outside_paths) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw DatasetError(dir.string() + ": not a directory");
  if (fs::is_regular_file(dir / "dataset.json"))
    return from_manifest(dir, dir / "dataset.json", allow_outside_paths);
  std::vector<fs::path> tops, trajs, configs, pair_files, dances, l2d, l3d;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (ignored(name)) continue;
    const std::string ext = e.path().extension().string();
    if (ext == ".top") {
      tops.push_back(e.path());
    } else if (ext == ".dat" || ext == ".conf" || ext == ".oxdna") {
      (trajectory::TrajectoryStore::has_several_frames(e.path()) ? trajs : configs).push_back(e.path());
    } else if (ext == ".dance") {
      dances.push_back(e.path());
    } else if (ext == ".txt" && name.find("pairs") != std::string::npos) {
      pair_files.push_back(e.path());
    } else if (ends_with(name, ".finalShape")) {
      l2d.push_back(e.path());
    } else if (ends_with(name, ".finalShape3D")) {
      l3d.push_back(e.path());
    }
  }
  if (ec) throw DatasetError(dir.string() + ": cannot list: " + ec.message());
  DatasetFiles f;
  f.dir = dir;
  f.id = id_from(dir, dir_name(dir), dir.string());
  f.name = f.id;
  f.topology = pick(dir, "topology (*.top)", tops, true);
  f.trajectory = pick(dir, "trajectory (configuration with more than one frame)", trajs, true);
  // Design, in order of preference: pairs file, .dance, one-frame configuration.
  if (!pair_files.empty()) {
    f.design = pick(dir, "design pairs file (*pairs*.txt)", pair_files, true);
  } else if (!dances.empty()) {
    f.design = pick(dir, "design (*.dance)", dances, true);
  } else {
    f.design = pick(dir, "design configuration (one-frame .dat/.conf/.oxdna)", configs, false);
  }
  f.layout2d = pick(dir, "2D layout (*.finalShape)", l2d, false);
  f.layout3d = pick(dir, "3D layout (*.finalShape3D)", l3d, false);
  return f;
}

}  // namespace synopset::net
