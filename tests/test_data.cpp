// Where the tests find their data at run time, and the DataMissing count (test_data.hpp).
#include "test_data.hpp"

#include <atomic>
#include <cstdlib>
#include <iostream>

namespace synopset::test {
namespace {

std::atomic<int> g_missing{0};

}  // namespace

DataMissing::DataMissing(const std::string& what) : std::runtime_error(what) {
  ++g_missing;
}

std::filesystem::path shared_data_root() {
  const std::filesystem::path repo = SYNOPSET_SOURCE_DIR;
  const char* env = std::getenv("SYNOPSET_TEST_DATA");
  const std::filesystem::path p =
      env != nullptr && *env != '\0' ? std::filesystem::path(env) : "../shared/data";
  return (repo / p).lexically_normal();  // an absolute p replaces repo
}

std::filesystem::path shared_data(std::string_view relative) {
  const std::filesystem::path p = shared_data_root() / relative;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) {
    const std::string why = "SKIPPED: test data " + p.string() +
                            " not found (set SYNOPSET_TEST_DATA, or run scripts/fetch-test-data.sh)";
    std::cout << why << std::endl;
    throw DataMissing(why);
  }
  return p;
}

std::filesystem::path fixtures(std::string_view relative) {
  return std::filesystem::path(SYNOPSET_FIXTURES) / relative;
}

int data_missing_count() {
  return g_missing.load();
}

}  // namespace synopset::test
