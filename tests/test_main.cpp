// Catch2 main shared by the test programs: runs the session, then reports a run whose only failures were
// absent external data (DataMissing, test_data.hpp) as skipped (exit status kSkipExitCode), not failed.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <iostream>

#include "test_data.hpp"

int main(int argc, char* argv[]) {
  const int failed = Catch::Session().run(argc, argv);
  const int missing = synopset::test::data_missing_count();
  // Catch's status is the number of failed assertions; each DataMissing ended its test case with one.
  if (missing > 0 && failed <= missing) {
    std::cout << "SKIPPED: " << missing << " test case run(s) lacked their data (see the lines above)\n";
    return synopset::test::kSkipExitCode;
  }
  return failed;
}
