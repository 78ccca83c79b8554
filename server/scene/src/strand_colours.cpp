#include "synopset/renderer/colours.hpp"
#include "synopset/scene/source.hpp"

namespace synopset::scene {

std::vector<glm::vec3> strand_colours(const trajectory::Topology& topology, const std::string& topology_file,
                                      std::vector<std::string>& warnings) {
  std::vector<glm::vec3> out;
  for (const auto& st : topology.strands) {
    const auto choice = renderer::choose_strand_colour(st.colour, out.size());
    if (choice.replaced)
      warnings.push_back(topology_file + ":" + std::to_string(st.line) + ": strand " + std::to_string(st.id) +
                         " color=" + renderer::to_hex(renderer::from_rgb24(*st.colour)) +
                         " could pass for a status colour; drawn in " + renderer::to_hex(choice.colour) +
                         " instead");
    out.push_back(choice.colour);
  }
  return out;
}

}  // namespace synopset::scene
