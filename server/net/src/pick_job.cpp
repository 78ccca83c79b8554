#include "pick_job.hpp"

#include <algorithm>

#include "rest_pair.hpp"
#include "synopset/analysis/hbond.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/renderer/pick.hpp"
#include "synopset/trajectory/parse_error.hpp"

namespace synopset::net {
namespace {

/// renderer::Status mirrors analysis::Status (static_assert in scene_builder.cpp).
std::string status_name(renderer::Status status) {
  return std::string(analysis::to_string(static_cast<analysis::Status>(status)));
}

/// Strand id and position from the 5' end of nucleotide i in the scene's strands (false if in none).
bool locate(const renderer::Scene& scene, std::int32_t i, protocol::Picked& out) {
  for (const auto& strand : scene.strands) {
    const auto it = std::find(strand.nucleotides.begin(), strand.nucleotides.end(), i);
    if (it == strand.nucleotides.end()) continue;
    out.strand = strand.id;
    out.from_5p = it - strand.nucleotides.begin();
    return true;
  }
  return false;
}

/// Partner and E_HB of nucleotide i in `frame` from the pair search the statuses come from.
void add_partner(const Dataset& d, std::int64_t frame, std::int32_t i, protocol::Picked& out) {
  trajectory::Frame f;
  d.store()->read_frame(static_cast<std::size_t>(frame), f);
  const auto& top = d.topology();
  const auto pairs = analysis::find_pairs(top, f, d.settings());
  std::vector<std::int32_t> partner;
  analysis::lowest_energy_partners_into(top.size(), pairs, partner);
  const std::int32_t p = partner[static_cast<std::size_t>(i)];
  if (p < 0) return;
  out.partner = p;
  const analysis::Pair key{std::min(i, p), std::max(i, p), 0.0};
  const auto it = std::lower_bound(pairs.begin(), pairs.end(), key, [](const auto& a, const auto& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  if (it != pairs.end() && *it == key) out.e_hb = it->energy;
}

}  // namespace

protocol::Picked picked_message(const PickJob& job) {
  protocol::Picked out;
  out.x = job.pick.x;
  out.y = job.pick.y;
  out.seq = job.seq;
  out.frame = job.frame;
  out.step = job.step;
  const renderer::Scene& scene = *job.scene;
  const renderer::PickResult hit = renderer::pick(scene, job.pick.x, job.pick.y);
  if (hit.band) out.status = status_name(*hit.band);
  const std::int32_t i = hit.nucleotide;
  if (i < 0 || static_cast<std::size_t>(i) >= job.dataset->topology().size() || !locate(scene, i, out))
    return out;
  out.nucleotide = i;
  out.base = base_name(job.dataset->topology(), i);
  if (static_cast<std::size_t>(i) < scene.status.size()) out.status = status_name(scene.status[i]);
  const auto& design = job.dataset->design().partner;
  if (static_cast<std::size_t>(i) < design.size() && design[i] >= 0) out.design_partner = design[i];
  add_partner(*job.dataset, job.frame, i, out);
  return out;
}

void submit_pick(RenderService& service, PickJob job, std::function<void(protocol::ServerMessage)> done) {
  service.post([job = std::move(job), done = std::move(done)](RenderContext&) {
    try {
      done(picked_message(job));
    } catch (const std::exception& e) {
      done(protocol::Error{"pick_failed", e.what()});
    }
  });
}

}  // namespace synopset::net
