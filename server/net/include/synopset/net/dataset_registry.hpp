#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "synopset/net/dataset.hpp"

namespace synopset::net {

/// The datasets a server serves, by id. Filled before the server starts; read-only afterwards, so
/// lookups need no lock.
class DatasetRegistry {
 public:
  /// Adds a dataset; throws DatasetError when its id is taken.
  void add(std::shared_ptr<Dataset> dataset);
  /// The dataset with this id, or null.
  std::shared_ptr<Dataset> find(const std::string& id) const;
  const std::vector<std::shared_ptr<Dataset>>& all() const { return datasets_; }
  /// Starts every dataset's background loading.
  void start_all();

 private:
  std::vector<std::shared_ptr<Dataset>> datasets_;
};

/// The dataset in `dir` (discover_dataset with options.allow_outside_paths), or, when the directory
/// cannot be served (no trajectory, ambiguous files, a bad manifest), a failed one named after the
/// directory, so that `serve` goes on with the others.
std::shared_ptr<Dataset> open_dataset(const std::filesystem::path& dir, const DatasetOptions& options);

}  // namespace synopset::net
