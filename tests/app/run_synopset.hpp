#pragma once
// `synopset SUBCOMMAND ...` run through the shell, as a user runs it: exit status, stdout and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace synopset::testing {

/// What a run of the executable gave.
struct ProcessResult {
  int status = -1;  ///< exit status; -1 when it did not exit normally
  std::string out, err;
};

/// Runs `synopset ARGS --cache-dir DIR/cache` (ARGS quoted for the shell by the caller), with stdout
/// and stderr into files under `dir`, and returns them.
inline ProcessResult run_synopset(const std::string& args, const std::filesystem::path& dir) {
  const auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string out = (dir / "out").string(), err = (dir / "err").string();
  const std::string cmd = std::string("'") + SYNOPSET_BINARY + "' " + args + " --cache-dir '" +
                          (dir / "cache").string() + "' >'" + out + "' 2>'" + err + "'";
  ProcessResult r;
  const int rc = std::system(cmd.c_str());
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace synopset::testing
