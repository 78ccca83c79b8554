#pragma once
// The `palette` message and a stream's palette choice (colours from renderer/colours.hpp).
#include "synopset/net/dataset.hpp"
#include "synopset/playback/view_state.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::net {

/// The renderer's palette for a protocol choice.
renderer::Palette to_renderer(protocol::ColourPalette palette);
/// The palette a stream draws with: the controller's hello choice, else the dataset's default
/// (`serve --palette`, DatasetOptions::palette).
renderer::Palette session_palette(const playback::ViewState& view, const Dataset& dataset);
/// The `palette` message: status, base and element colours of `palette` as "#rrggbb".
protocol::Palette palette_message(renderer::Palette palette);

}  // namespace synopset::net
