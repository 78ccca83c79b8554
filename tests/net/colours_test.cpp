// The `palette` message (colours from colours.hpp).
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "synopset/net/palette_message.hpp"
#include "synopset/renderer/colours.hpp"

using namespace synopset;
namespace rd = synopset::renderer;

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
