#include "synopset/net/dataset_registry.hpp"

#include <cctype>

#include "synopset/net/http_types.hpp"

namespace synopset::net {
namespace {

/// A dataset id for a directory that could not be read: its name, other characters as '_'.
std::string failed_id(const std::filesystem::path& dir) {
  std::filesystem::path p = std::filesystem::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::string id = p.filename().string().substr(0, 128);
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  return valid_dataset_id(id) ? id : "dataset";
}

}  // namespace

std::shared_ptr<Dataset> open_dataset(const std::filesystem::path& dir, const DatasetOptions& options) {
  try {
    return std::make_shared<Dataset>(discover_dataset(dir, options.allow_outside_paths), options);
  } catch (const DatasetError& e) {
    DatasetFiles files;
    files.dir = dir;
    files.id = failed_id(dir);
    files.name = files.id;
    return Dataset::failed(std::move(files), e.what());
  }
}

void DatasetRegistry::add(std::shared_ptr<Dataset> dataset) {
  if (find(dataset->id()))
    throw DatasetError(dataset->files().dir.string() + ": dataset id '" + dataset->id() +
                       "' is already served (set a different \"id\" in its dataset.json)");
  datasets_.push_back(std::move(dataset));
}

std::shared_ptr<Dataset> DatasetRegistry::find(const std::string& id) const {
  for (const auto& d : datasets_)
    if (d->id() == id) return d;
  return nullptr;
}

void DatasetRegistry::start_all() {
  for (const auto& d : datasets_) d->start();
}

}  // namespace synopset::net
