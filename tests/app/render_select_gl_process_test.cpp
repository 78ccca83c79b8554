// `synopset render --select FILE --filter ...` (issue 22 item 2): the index file's nucleotides are drawn
// as without a selection, the rest fades toward the background; a bad index file is refused by name.
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include "run_synopset.hpp"
#include "server_fixture.hpp"
#include "synopset/renderer/image.hpp"

using namespace synopset;
using namespace synopset::testing;
namespace fs = std::filesystem;

namespace {

renderer::Image render(const fs::path& dir, const fs::path& work, const std::string& extra) {
  const fs::path png = work / "out.png";
  const auto r = run_synopset("render '" + dir.string() + "' --frame 3 --level 6 --size 320x200 " + extra +
                                  " -o '" + png.string() + "'",
                              work);
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::ifstream in(png, std::ios::binary);
  return renderer::decode_png({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
}

/// Pixels that differ, and of those how many are lighter (nearer the white background) in `b`.
std::pair<long, long> changed_and_lighter(const renderer::Image& a, const renderer::Image& b) {
  long changed = 0, lighter = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    if (a.rgba[i] == b.rgba[i] && a.rgba[i + 1] == b.rgba[i + 1] && a.rgba[i + 2] == b.rgba[i + 2]) continue;
    const int sa = a.rgba[i] + a.rgba[i + 1] + a.rgba[i + 2], sb = b.rgba[i] + b.rgba[i + 1] + b.rgba[i + 2];
    ++changed;
    lighter += sb > sa;
  }
  return {changed, lighter};
}

}  // namespace

TEST_CASE("render --select and --filter fade what lies outside them and a bad index file is refused",
          "[app][gl][select]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "demo";
  demo::write_demo(dir, {.nucleotides = 768, .frames = 8});  // 768 nucleotides as index files name them
  const renderer::Image plain = render(dir, tmp.path(), "");
  // Every nucleotide selected: the same image.
  {
    std::ofstream all(tmp.path() / "all.txt");
    for (int i = 0; i < 768; ++i) all << i << (i % 20 == 19 ? "\n" : " ");
  }
  CHECK(render(dir, tmp.path(), "--select '" + (tmp.path() / "all.txt").string() + "'").rgba == plain.rgba);
  // The first 100 nucleotides: the rest fades, lighter over the white background.
  {
    std::ofstream some(tmp.path() / "some.txt");
    for (int i = 0; i < 100; ++i) some << i << " ";
  }
  const auto [changed, lighter] = changed_and_lighter(
      plain, render(dir, tmp.path(), "--select '" + (tmp.path() / "some.txt").string() + "'"));
  INFO(changed << " pixels changed, " << lighter << " lighter");
  CHECK(changed > 1000);
  CHECK(lighter >= changed * 9 / 10);
  const auto [filtered, filtered_lighter] =
      changed_and_lighter(plain, render(dir, tmp.path(), "--filter correct,single"));
  CHECK(filtered > 100);
  CHECK(filtered_lighter >= filtered * 9 / 10);
  // An index beyond the nucleotides, or no index at all: refused, naming the file and the entry.
  {
    std::ofstream bad(tmp.path() / "bad.txt");
    bad << "1 2\n768\n";
  }
  const auto refused =
      run_synopset("render '" + dir.string() + "' --frame 3 --level 6 --select '" +
                       (tmp.path() / "bad.txt").string() + "' -o '" + (tmp.path() / "x.png").string() + "'",
                   tmp.path());
  CHECK(refused.status == 1);
  CHECK(refused.err.find("bad.txt: '768' is not a nucleotide index (0 to 767)") != std::string::npos);
  CHECK_FALSE(fs::exists(tmp.path() / "x.png"));
  const auto unknown = run_synopset("render '" + dir.string() + "' --frame 3 --level 6 --filter green -o '" +
                                        (tmp.path() / "x.png").string() + "'",
                                    tmp.path());
  CHECK(unknown.status != 0);
}
