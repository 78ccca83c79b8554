#include "synopset/net/palette_message.hpp"

#include "synopset/renderer/colours.hpp"

namespace synopset::net {

renderer::Palette to_renderer(protocol::ColourPalette palette) {
  return palette == protocol::ColourPalette::cvd ? renderer::Palette::cvd : renderer::Palette::standard;
}

renderer::Palette session_palette(const playback::ViewState& view, const Dataset& dataset) {
  return view.palette ? to_renderer(*view.palette) : dataset.options().palette;
}

protocol::Palette palette_message(renderer::Palette palette) {
  using renderer::Base;
  using renderer::Status;
  using renderer::to_hex;
  protocol::Palette m;
  m.name =
      palette == renderer::Palette::cvd ? protocol::ColourPalette::cvd : protocol::ColourPalette::standard;
  const std::pair<const char*, Status> statuses[] = {{"correct", Status::correct},
                                                     {"single", Status::single},
                                                     {"unbonded", Status::unbonded},
                                                     {"incorrect", Status::incorrect}};
  for (const auto& [name, s] : statuses) m.status[name] = to_hex(renderer::status_colour(s, palette));
  const std::pair<const char*, Base> bases[] = {
      {"A", Base::A}, {"C", Base::C}, {"G", Base::G}, {"T", Base::T}, {"other", Base::other}};
  for (const auto& [name, b] : bases) m.base[name] = to_hex(renderer::base_colour(b));
  for (const char* e : {"C", "N", "O", "P", "H"}) m.element[e] = to_hex(renderer::element_colour(e[0]));
  m.element["other"] = to_hex(renderer::element_colour('?'));
  return m;
}

}  // namespace synopset::net
