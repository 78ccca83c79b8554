#pragma once
// Private: the answer to `pick` (issue 22): what a stream image shows at a pixel, as a `picked` message.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "synopset/net/dataset.hpp"
#include "synopset/net/render_service.hpp"
#include "synopset/protocol/messages.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::net {

/// One pick of a stream image: the scene that image was drawn from and where it was clicked.
struct PickJob {
  std::shared_ptr<Dataset> dataset;              ///< ready
  std::shared_ptr<const renderer::Scene> scene;  ///< the scene of image `seq`, as rendered
  protocol::Pick pick;
  std::uint32_t seq = 0;
  std::int64_t frame = 0;  ///< the frame drawn
  std::int64_t step = 0;
};

/// The `picked` answer: renderer::pick on the job's scene (the geometry drawn, any level), then for a
/// nucleotide its strand id and 5' position from the scene's strands, its base from the topology, its
/// status as drawn, its design partner, and its lowest-energy partner and E_HB from the frame's pairs
/// (analysis::find_pairs, lowest_energy_partners_into: the pairing the statuses come from). Throws
/// trajectory::ParseError when the frame cannot be read.
protocol::Picked picked_message(const PickJob& job);

/// Runs `job` on the render thread (its stream queue: never refused; the stream's policy keeps at most
/// one pick per member in flight) and calls `done` there with `picked`, or with `error` {pick_failed}
/// when the frame cannot be read. Never throws.
void submit_pick(RenderService& service, PickJob job, std::function<void(protocol::ServerMessage)> done);

}  // namespace synopset::net
