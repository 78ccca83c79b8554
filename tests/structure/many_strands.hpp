#pragma once
// A generated dataset beyond PDB's limits, for the tests: `strands` straight single strands of `length`
// nucleotides each, far apart (nothing pairs), two frames, in the classic oxDNA format.
#include <filesystem>
#include <fstream>

namespace synopset::test {

/// Writes DIR/many.top and DIR/trajectory.dat; returns DIR.
inline std::filesystem::path write_many_strands(const std::filesystem::path& dir, int strands, int length) {
  std::filesystem::create_directories(dir);
  std::ofstream top(dir / "many.top");
  top << strands * length << " " << strands << "\n";
  for (int s = 0; s < strands; ++s)
    for (int k = 0; k < length; ++k) {
      const int i = s * length + k;
      top << s + 1 << " "
          << "ACGT"[i % 4] << " " << (k == 0 ? -1 : i - 1) << " " << (k + 1 == length ? -1 : i + 1) << "\n";
    }
  std::ofstream traj(dir / "trajectory.dat");
  const int side = 8;  // strands on an 8 x 8 grid, 6 units apart, along z
  for (int frame = 0; frame < 2; ++frame) {
    traj << "t = " << frame * 1000 << "\nb = 500 500 500\nE = 0 0 0\n";
    for (int s = 0; s < strands; ++s)
      for (int k = 0; k < length; ++k)
        traj << 6.0 * (s % side) << " " << 6.0 * (s / side) << " " << 0.39 * k + 0.01 * frame
             << " 1 0 0 0 0 1 0 0 0 0 0 0\n";
  }
  return dir;
}

}  // namespace synopset::test
