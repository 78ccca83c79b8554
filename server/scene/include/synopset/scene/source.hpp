#pragma once
// A dataset as the scene pipeline sees it: loaded once, shared by every scene drawn from it.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "synopset/analysis/design.hpp"
#include "synopset/analysis/model.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"

namespace synopset::scene {

/// The files a dataset's scenes come from (absolute or relative to the working directory).
struct SourceFiles {
  std::filesystem::path topology;
  std::filesystem::path trajectory;
  std::filesystem::path design;    ///< pairs, .dance or configuration (told by content); empty: inferred
  std::filesystem::path layout2d;  ///< empty: generated
  std::filesystem::path layout3d;  ///< empty: generated
  std::string model;               ///< "oxdna2" / "oxdna1"; empty: from model_dir's input* files, else oxdna2
  std::filesystem::path model_dir;  ///< where input* files are looked for (the dataset's directory)
};

/// The parts every scene of a dataset shares, computed once (issue 18): strands with their identity
/// colours, base types, the world frame R (principal axes of the design structure), the design
/// structure in that frame, the layouts fitted to it, and its bounding radius.
struct SceneTemplate {
  std::vector<renderer::SceneStrand> strands;
  std::vector<renderer::Base> base;
  renderer::Layout layout2d;  ///< normalised (SPEC §2)
  renderer::Layout layout3d;  ///< world units, aligned with design_positions
  float structure_radius = 1.0f;
  renderer::WorldFrame world;
  std::vector<glm::vec3> design_positions;  ///< the design structure in the world frame, centred
};

/// A loaded dataset: topology, trajectory store, pairing settings (model), design and scene template.
/// Immutable once loaded, so thread-safe to share; the store itself may take in appended frames
/// (TrajectoryStore::refresh) while scenes are built from it.
class Source {
 public:
  /// Loads everything in order: topology, store (opened with `store_options`; at least one complete
  /// frame), model, design (the file's, else inferred), scene template. What does not stop it is added
  /// to `warnings`, one line each: an incomplete last frame, a strand colour replaced, a layout file
  /// that cannot be used (generated instead). Throws trajectory::ParseError, analysis::AnalysisError or
  /// std::runtime_error naming the file.
  static std::shared_ptr<const Source> load(const SourceFiles& files,
                                            const trajectory::StoreOptions& store_options,
                                            std::vector<std::string>& warnings);
  /// The same dataset with another design (a provisional inferred design replaced once the whole file is
  /// indexed): shares base's store, copies its topology and settings, and computes the design structure,
  /// world frame and layouts anew (warnings as for load). Throws like load.
  static std::shared_ptr<const Source> with_design(const Source& base, analysis::Design design,
                                                   const trajectory::StoreOptions& store_options,
                                                   std::vector<std::string>& warnings);

  const SourceFiles& files() const { return files_; }
  const trajectory::Topology& topology() const { return topology_; }
  /// The trajectory; the same object for the Source's life.
  const std::shared_ptr<trajectory::TrajectoryStore>& store() const { return store_; }
  const analysis::PairingSettings& settings() const { return settings_; }
  const analysis::Design& design() const { return design_; }
  const SceneTemplate& scene_template() const { return template_; }

 private:
  Source() = default;
  SourceFiles files_;
  trajectory::Topology topology_;
  std::shared_ptr<trajectory::TrajectoryStore> store_;
  analysis::PairingSettings settings_;
  analysis::Design design_;
  SceneTemplate template_;
};

/// Identity colours of a topology's strands (colours.hpp: choose_strand_colour): each strand's
/// `color=` unless it could pass for a status colour, then (and without one) the generated colour.
/// Each replaced colour adds one warning "topology_file:line: ..." to `warnings`.
std::vector<glm::vec3> strand_colours(const trajectory::Topology& topology, const std::string& topology_file,
                                      std::vector<std::string>& warnings);

/// The design structure that fixes the world frame and feeds generated layouts (before the world frame
/// is applied): the design file's configuration when the design was read from one (recognised by its
/// content, Design::source "configuration"), else the trajectory frame analysis::structure_frame picks;
/// strands made whole and wrapped around their periodic centre (PbcMode::center). A design configuration
/// is read with `store_options`' cache directory and budget.
std::vector<glm::vec3> design_structure(const SourceFiles& files, const trajectory::Topology& topology,
                                        const analysis::Design& design,
                                        const trajectory::TrajectoryStore& store,
                                        const analysis::PairingSettings& settings,
                                        const trajectory::StoreOptions& store_options);

/// The scene template of a dataset (see SceneTemplate); unusable layout files add a warning each and
/// are generated instead (generated 3D layouts follow `design`'s pairs: renderer::auto_layout3d).
SceneTemplate make_scene_template(const SourceFiles& files, const trajectory::Topology& topology,
                                  const analysis::Design& design, std::vector<glm::vec3> design_positions,
                                  std::vector<std::string>& warnings);

}  // namespace synopset::scene
