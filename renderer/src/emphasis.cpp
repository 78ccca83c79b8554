#include "emphasis.hpp"

#include <algorithm>
#include <unordered_map>

#include "synopset/renderer/colours.hpp"

namespace synopset::renderer::detail {
namespace {

/// faded_colour of packed colours, remembered: a draw list has few distinct colours and many entries.
class FadeMemo {
 public:
  explicit FadeMemo(glm::vec3 background) : background_(background) {}
  Rgba8 operator()(Rgba8 c) {
    auto [it, added] = memo_.try_emplace(c, 0u);
    if (added) {
      const glm::vec4 v = unpack_rgba(c);
      it->second = pack_rgba(faded_colour(glm::vec3(v), background_), v.a);
    }
    return it->second;
  }

 private:
  glm::vec3 background_;
  std::unordered_map<Rgba8, Rgba8> memo_;
};

}  // namespace

bool status_shown(const Scene& scene, Status status) {
  if (scene.status_filter == 0) return true;
  if (scene.status_filter & status_bit(status)) return true;
  return status == Status::single_bonded && (scene.status_filter & status_bit(Status::incorrect));
}

bool has_selection(const Scene& scene) {
  return std::any_of(scene.selected.begin(), scene.selected.end(), [](std::uint8_t s) { return s != 0; });
}

std::vector<std::uint8_t> faded_nucleotides(const Scene& scene) {
  const bool selection = has_selection(scene);
  if (!selection && scene.status_filter == 0) return {};
  std::vector<std::uint8_t> faded(scene.status.size(), 0);
  for (std::size_t i = 0; i < faded.size(); ++i) {
    const bool outside = selection && (i >= scene.selected.size() || scene.selected[i] == 0);
    faded[i] = outside || !status_shown(scene, scene.status[i]) ? 1 : 0;
  }
  return faded;
}

void fade_draw_list(const std::vector<std::uint8_t>& faded, DrawList& list) {
  if (faded.empty()) return;
  FadeMemo fade(list.background);
  auto is_faded = [&](std::int32_t nt) { return nt >= 0 && std::size_t(nt) < faded.size() && faded[nt]; };
  for (DrawLayer& layer : list.layers) {
    const std::size_t entries = std::min(layer.colour_nucleotides.size(), layer.inside_colours.size());
    for (std::size_t i = 0; i < entries; ++i) {
      if (!is_faded(layer.colour_nucleotides[i])) continue;
      layer.inside_colours[i] = fade(layer.inside_colours[i]);
      if (i < layer.contour_colours.size()) layer.contour_colours[i] = fade(layer.contour_colours[i]);
    }
    for (MeshBatch& batch : layer.meshes) {
      const std::size_t n = std::min(batch.nucleotides.size(), batch.instances.size());
      for (std::size_t j = 0; j < n; ++j) {
        if (!is_faded(batch.nucleotides[j])) continue;
        batch.instances[j].colour = fade(batch.instances[j].colour);
        batch.instances[j].contour = fade(batch.instances[j].contour);
      }
    }
  }
}

std::array<int, 5> selected_status_counts(const Scene& scene) {
  std::array<int, 5> counts{};
  const std::size_t n = std::min(scene.selected.size(), scene.status.size());
  for (std::size_t i = 0; i < n; ++i)
    if (scene.selected[i]) ++counts[std::size_t(scene.status[i])];
  return counts;
}

}  // namespace synopset::renderer::detail
