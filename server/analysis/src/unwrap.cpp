#include "synopset/analysis/unwrap.hpp"

#include <cmath>

namespace synopset::analysis {

glm::dvec3 minimum_image(const glm::dvec3& d, const glm::dvec3& box) {
  return {d.x - box.x * std::nearbyint(d.x / box.x), d.y - box.y * std::nearbyint(d.y / box.y),
          d.z - box.z * std::nearbyint(d.z / box.z)};
}

void make_strands_whole(const trajectory::Topology& topology, trajectory::Frame& frame) {
  for (const auto& strand : topology.strands) {
    const auto& ids = strand.nucleotides;
    for (std::size_t k = 1; k < ids.size(); ++k) {
      const glm::dvec3& prev = frame.r[ids[k - 1]];
      frame.r[ids[k]] = prev + minimum_image(frame.r[ids[k]] - prev, frame.box);
    }
  }
}

void strand_centres_into(const trajectory::Topology& topology, const trajectory::Frame& frame,
                         std::vector<glm::dvec3>& out) {
  out.resize(topology.strands.size());
  for (std::size_t s = 0; s < topology.strands.size(); ++s) {
    glm::dvec3 sum(0.0);
    for (auto id : topology.strands[s].nucleotides) sum += frame.r[id];
    const auto n = topology.strands[s].nucleotides.size();
    out[s] = n ? sum / static_cast<double>(n) : sum;
  }
}

void unwrap_against(const trajectory::Topology& topology, const std::vector<glm::dvec3>& reference_centres,
                    trajectory::Frame& frame, std::vector<glm::dvec3>& centres) {
  make_strands_whole(topology, frame);
  strand_centres_into(topology, frame, centres);
  for (std::size_t s = 0; s < topology.strands.size() && s < reference_centres.size(); ++s) {
    // Whole box lengths only, so positions inside a strand keep their exact relative values.
    const glm::dvec3 d = centres[s] - reference_centres[s];
    const glm::dvec3 shift =
        -frame.box * glm::dvec3(std::nearbyint(d.x / frame.box.x), std::nearbyint(d.y / frame.box.y),
                                std::nearbyint(d.z / frame.box.z));
    if (shift == glm::dvec3(0.0)) continue;
    for (auto id : topology.strands[s].nucleotides) frame.r[id] += shift;
    centres[s] += shift;
  }
}

void Unwrapper::next(trajectory::Frame& frame) {
  if (!have_previous_) {
    make_strands_whole(topology_, frame);
    strand_centres_into(topology_, frame, centres_);
    have_previous_ = true;
    return;
  }
  unwrap_against(topology_, centres_, frame, scratch_);
  centres_.swap(scratch_);
}

}  // namespace synopset::analysis
