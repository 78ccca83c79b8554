#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <fstream>
#include <string>
#include <vector>

#include "frame_scan.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "zstd_frames.hpp"

namespace synopset::trajectory {
namespace {

// Two `t =` header lines (reads only until the second).
bool text_has_several_frames(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  int headers = 0;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 1, "t") == 0) {
      const auto eq = line.find_first_not_of(" \t", first + 1);
      if (eq != std::string::npos && line[eq] == '=' && ++headers >= 2) return true;
    }
  }
  return false;
}

// Bytes after the first zstd frame (one configuration per zstd frame): reads only the first frame.
bool zstd_has_several_frames(int fd, std::uint64_t begin, std::uint64_t size) {
  std::vector<char> buf(std::size_t{1} << 20);
  for (;;) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(buf.size(), size - begin));
    if (n == 0 || !read_exact(fd, begin, buf.data(), n)) return false;
    const std::size_t r = ZSTD_findFrameCompressedSize(buf.data(), n);
    if (!ZSTD_isError(r)) return begin + r < size;
    if (n < buf.size()) return false;  // the first frame is cut by the end of the file, or corrupt
    buf.resize(buf.size() * 2);
  }
}

}  // namespace

bool TrajectoryStore::has_several_frames(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  bool several = false;
  try {
    const std::uint64_t size = ::fstat(fd, &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
    const FileEncoding enc = detect_encoding(fd, size, file.string());
    several = enc.encoding == Encoding::kZstd ? zstd_has_several_frames(fd, enc.data_begin, size)
                                              : text_has_several_frames(file);
  } catch (const std::exception&) {
    several = false;  // an oxDNA header of another version: not a trajectory we read
  }
  ::close(fd);
  return several;
}

}  // namespace synopset::trajectory
