#pragma once
// bench_server --only-compare (bench_compare.cpp): the cost of a comparison's two lockstep views.
#include <memory>
#include <vector>

#include "../net/ws_client.hpp"
#include "synopset/net/dataset.hpp"
#include "synopset/net/render_service.hpp"

namespace synopset::bench {

/// Plays every client at a speed where each render shows a new frame for `seconds` (each reads and acks in
/// its own thread), then pauses them; frames delivered per second, per client.
std::vector<double> per_client_fps(std::vector<std::unique_ptr<testing::WsClient>>& clients, double seconds);

struct CompareArgs {
  bool quick = false;
  int width = 1280, height = 720;
  int level = 4;
};

/// Serves two 768-nt demo runs (seeds 1 and 2) and prints, interleaved over rounds, the delivered frames/s
/// of one view alone, of two independent views and of two views of one comparison in lockstep (BENCH lines).
void compare_views(const CompareArgs& a, const net::DatasetOptions& dopt, net::RenderService& render);

}  // namespace synopset::bench
