#include "synopset/net/dataset_registry.hpp"

namespace synopset::net {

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
