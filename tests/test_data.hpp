#pragma once
// Where the tests find the real samples, and how a test whose data is absent is skipped.
//
// External data (the Snodin sample, the full oxDNA runs) lives under $SYNOPSET_TEST_DATA, read at run
// time: a path relative to the repository root or absolute; unset means ../shared/data. A test asks for
// what it reads with shared_data("snodin-plane-37C"); when that is missing it throws DataMissing, the
// test's output says "SKIPPED: <reason>", and the test program exits with kSkipExitCode (77) when every
// failure it had was a DataMissing, which CTest reports as skipped (SKIP_RETURN_CODE). A real failure in
// the same run still makes the program fail. The repository's own fixtures (tests/data) are fixtures().
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace synopset::test {

/// Exit status of a test program (or test script) whose data is absent; CTest's SKIP_RETURN_CODE.
inline constexpr int kSkipExitCode = 77;

/// Thrown by shared_data() when a file or directory of the external data is absent.
class DataMissing : public std::runtime_error {
 public:
  explicit DataMissing(const std::string& what);
};

/// Root of the external data: $SYNOPSET_TEST_DATA resolved against the repository root, else
/// <repository>/../shared/data. Never throws; the directory may not exist.
std::filesystem::path shared_data_root();

/// shared_data_root() / relative, which must exist; otherwise throws DataMissing (the test is skipped).
std::filesystem::path shared_data(std::string_view relative);

/// The repository's own fixtures: tests/data / relative (always present).
std::filesystem::path fixtures(std::string_view relative = {});

/// Number of DataMissing thrown in this process (test_main.cpp turns them into kSkipExitCode).
int data_missing_count();

}  // namespace synopset::test
