#include "synopset/structure/frame_structure.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "synopset/analysis/model.hpp"
#include "synopset/analysis/occupancy.hpp"
#include "synopset/renderer/atom_templates.hpp"
#include "synopset/scene/scene_builder.hpp"

namespace synopset::structure {
namespace {

/// The residue name of the template level 7 draws for a base (custom types draw A's).
const char* residue_name(renderer::Base base) {
  switch (base) {
    case renderer::Base::C:
      return "DC";
    case renderer::Base::G:
      return "DG";
    case renderer::Base::T:
      return "DT";
    default:
      return "DA";
  }
}

int parse_strand_id(std::string_view s, std::string_view whole) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
    throw std::invalid_argument("strands: '" + std::string(s) + "' in '" + std::string(whole) +
                                "' is not a strand id (1-based integers and ranges A-B, comma-separated)");
  return v;
}

bool has_strand(const trajectory::Topology& topology, int id) {
  for (const auto& s : topology.strands)
    if (s.id == id) return true;
  return false;
}

void append_residue(const renderer::Scene& scene, std::size_t nt, std::int32_t seq, std::uint32_t chain,
                    double bfactor, Structure& out) {
  const renderer::Base base = nt < scene.base.size() ? scene.base[nt] : renderer::Base::other;
  const renderer::NucleotideAxes axes = renderer::nucleotide_axes(scene.a1[nt], scene.a3[nt]);
  const auto residue = static_cast<std::uint32_t>(out.residues.size());
  out.residues.push_back({residue_name(base), chain, seq, static_cast<std::int32_t>(nt)});
  for (const renderer::TemplateAtom& t : renderer::atom_templates().of(base)) {
    const glm::vec3 p = renderer::place_atom(t, scene.positions[nt], axes.a1, axes.a2, axes.a3);
    out.atoms.push_back(
        {t.name, t.element, residue, glm::dvec3(p) * double(renderer::kAngstromPerUnit), bfactor});
  }
}

std::vector<double> bfactors(const std::shared_ptr<const scene::Source>& source, const renderer::Scene& scene,
                             const StructureRequest& r) {
  std::vector<double> out;
  if (r.bfactor == BFactor::occupancy) {
    if (!r.occupancy.empty()) return r.occupancy;
    const std::size_t frames = source->store()->frame_count();
    const std::size_t to = r.to == 0 ? frames : r.to;
    if (r.from >= to || to > frames)
      throw std::invalid_argument("occupancy frames [" + std::to_string(r.from) + ", " + std::to_string(to) +
                                  ") must be a non-empty range within the " + std::to_string(frames) +
                                  " frames");
    return analysis::occupancy_fractions(analysis::count_occupancy(*source->store(), source->topology(),
                                                                   source->design(), source->settings(),
                                                                   r.from, to, *parallel::default_budget()))
        .correct;
  }
  for (const renderer::Status s : scene.status)
    out.push_back(status_bfactor(static_cast<analysis::Status>(s)));
  return out;
}

}  // namespace

double status_bfactor(analysis::Status status) {
  switch (status) {
    case analysis::Status::correct:
      return 1.0;
    case analysis::Status::single:
      return 0.75;
    case analysis::Status::unbonded:
      return 0.5;
    case analysis::Status::incorrect:
    case analysis::Status::single_bonded:
      return 0.0;
  }
  return 0.0;
}

std::vector<int> parse_strand_list(std::string_view text, const trajectory::Topology& topology) {
  std::vector<int> ids;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string_view item = text.substr(at, comma - at);
    const std::size_t dash = item.find('-');
    const int first = parse_strand_id(item.substr(0, dash), text);
    const int last = dash == std::string_view::npos ? first : parse_strand_id(item.substr(dash + 1), text);
    if (last < first)
      throw std::invalid_argument("strands: the range '" + std::string(item) + "' is reversed");
    for (int id = first; id <= last; ++id) {
      if (!has_strand(topology, id))
        throw std::invalid_argument("strands: the topology has no strand " + std::to_string(id) +
                                    " (it has " + std::to_string(topology.strand_count()) + " strands)");
      ids.push_back(id);
    }
    at = comma + 1;
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

renderer::Scene level7_scene(const std::shared_ptr<const scene::Source>& source, std::size_t frame) {
  scene::View view;
  view.frame = static_cast<std::int64_t>(frame);
  view.level = 7.0;
  renderer::Scene scene;
  scene::SceneBuilder(source).build(view, scene);
  return scene;
}

Structure structure_of_scene(const renderer::Scene& scene, const std::vector<double>& bfactor,
                             const std::vector<int>& strands) {
  if (scene.a1.size() != scene.size() || scene.a3.size() != scene.size())
    throw std::invalid_argument("structure_of_scene: the scene has no orientations (a level above 4 has)");
  Structure out;
  for (const renderer::SceneStrand& strand : scene.strands) {
    if (!strands.empty() && !std::binary_search(strands.begin(), strands.end(), strand.id)) continue;
    const auto chain = static_cast<std::uint32_t>(out.chains.size());
    out.chains.push_back({chain_id(chain), strand.id});
    std::int32_t seq = 0;
    for (const std::int32_t nt : strand.nucleotides) {
      const auto i = static_cast<std::size_t>(nt);
      append_residue(scene, i, ++seq, chain, i < bfactor.size() ? bfactor[i] : 0.0, out);
    }
  }
  return out;
}

Structure frame_structure(const std::shared_ptr<const scene::Source>& source, const StructureRequest& r) {
  const std::size_t frames = source->store()->frame_count();
  if (r.frame >= frames)
    throw std::out_of_range("frame " + std::to_string(r.frame) + " is beyond the last frame (" +
                            std::to_string(frames) + " frames, 0-based)");
  for (const int id : r.strands)
    if (!has_strand(source->topology(), id))
      throw std::invalid_argument("strands: the topology has no strand " + std::to_string(id));
  const renderer::Scene scene = level7_scene(source, r.frame);
  std::vector<int> strands = r.strands;
  std::sort(strands.begin(), strands.end());
  Structure out = structure_of_scene(scene, bfactors(source, scene, r), strands);
  Provenance& p = out.provenance;
  p.dataset = r.dataset;
  p.frame = r.frame;
  p.step = source->store()->step(r.frame);
  p.model = std::string(analysis::to_string(source->settings().model));
  p.units = kDisplayFrameUnits;
  p.bfactor = r.bfactor == BFactor::status
                  ? std::string(kStatusBFactors)
                  : "occupancy: fraction of frames " + std::to_string(r.from) + " to " +
                        std::to_string((r.to == 0 ? frames : r.to) - 1) + " bonded to the design partner";
  return out;
}

}  // namespace synopset::structure
