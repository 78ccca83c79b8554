// Strand colours from topology `color=` and the `palette` message (colours from colours.hpp).
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/dataset.hpp"
#include "synopset/net/palette_message.hpp"
#include "synopset/renderer/colours.hpp"

using namespace synopset;
namespace rd = synopset::renderer;

TEST_CASE("topology color= is honoured unless it could pass for a status, then one warning names file:line",
          "[net][colours]") {
  // Strand 1 asks for a blue (kept), strand 2 for the old palette's red #e15759 (replaced), strand 3
  // for the cvd palette's correct green as oxView's integer 0x009e73 = 40563 (replaced), strand 4
  // for nothing (generated).
  const auto top = trajectory::parse_topology(
      "8 4 5->3\nACG color=#3355aa\nGT color=#E15759\n\nAC color=40563\nA\n", "my.top");
  std::vector<std::string> warnings;
  const auto colours = net::strand_colours(top, "dir/my.top", warnings);
  REQUIRE(colours.size() == 4);
  CHECK(rd::to_hex(colours[0]) == "#3355aa");
  CHECK(colours[1] == rd::strand_colour(1));
  CHECK(colours[2] == rd::strand_colour(2));
  CHECK(colours[3] == rd::strand_colour(3));
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].rfind("dir/my.top:3: strand 2 color=#e15759", 0) == 0);
  CHECK(warnings[1].rfind("dir/my.top:5: strand 3 color=#009e73", 0) == 0);
}

TEST_CASE("the palette message holds the active palette's colours, as in the fixture", "[net][colours]") {
  const auto cvd = net::palette_message(rd::Palette::cvd);
  CHECK(cvd.name == protocol::ColourPalette::cvd);
  CHECK(cvd.status.at("incorrect") == "#d55e00");
  CHECK(cvd.base.at("A") == rd::to_hex(rd::base_colour(rd::Base::A)));
  std::ifstream in(std::string(SYNOPSET_SOURCE_DIR) + "/protocol/fixtures/palette.json");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(nlohmann::json::parse(protocol::to_json(cvd)) == nlohmann::json::parse(text.str()));
  const auto standard = net::palette_message(rd::Palette::standard);
  CHECK(standard.name == protocol::ColourPalette::standard);
  CHECK(standard.status.at("incorrect") ==
        rd::to_hex(rd::status_colour(rd::Status::incorrect, rd::Palette::standard)));
  CHECK(standard.base == cvd.base);
  CHECK(standard.element == cvd.element);
  // A stream without a hello palette draws with the server's default.
  playback::ViewState view;
  CHECK(net::to_renderer(protocol::ColourPalette::cvd) == rd::Palette::cvd);
  view.palette = protocol::ColourPalette::cvd;
  CHECK(net::to_renderer(*view.palette) == rd::Palette::cvd);
}
