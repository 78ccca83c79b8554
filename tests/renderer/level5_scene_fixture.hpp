#pragma once
// Test helper: a renderer Scene from a real oxDNA frame (unwrapped by the analysis code, wrapped for
// display with the given --pbc mode), as the server / `synopset render` fills it.
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include "synopset/analysis/display.hpp"
#include "synopset/analysis/unwrap.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/scene.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"

namespace synopset::test {

struct Dataset {
  trajectory::Topology topology;
  std::unique_ptr<trajectory::TrajectoryStore> store;
  std::filesystem::path cache;

  Dataset(const std::string& dir, const std::string& top, const std::string& traj) {
    const std::filesystem::path d = shared_data(dir);
    topology = trajectory::read_topology(d / top);
    cache = std::filesystem::temp_directory_path() / ("synopset-levels-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(cache);
    trajectory::StoreOptions opts;
    opts.cache_dir = cache;
    store = trajectory::TrajectoryStore::open(d / traj, topology.size(), opts);
  }
  ~Dataset() {
    store.reset();
    std::error_code ec;
    std::filesystem::remove_all(cache, ec);
  }
};

/// Scene of frame `index` (frames before it are unwrapped first so images are continuous).
inline renderer::Scene scene_of(const Dataset& ds, std::size_t index, analysis::PbcMode mode) {
  analysis::Unwrapper unwrap(ds.topology);
  trajectory::Frame f;
  for (std::size_t i = 0; i <= index; ++i) {
    ds.store->read_frame(i, f);
    unwrap.next(f);
  }
  std::vector<glm::dvec3> r = f.r;
  analysis::wrap_for_display(r, f.box, mode);
  renderer::Scene scene;
  const std::size_t n = r.size();
  scene.positions.resize(n);
  scene.a1.resize(n);
  scene.a3.resize(n);
  scene.status.assign(n, renderer::Status::unbonded);
  scene.base.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Each nucleotide moved by whole boxes; its sites move with it.
    scene.positions[i] = glm::vec3(r[i]);
    scene.a1[i] = glm::vec3(f.a1[i]);
    scene.a3[i] = glm::vec3(f.a3[i]);
    const int b = ds.topology.base_type[i];
    scene.base[i] = b >= 0 && b <= 3 ? renderer::Base(b) : renderer::Base::other;
  }
  for (std::size_t s = 0; s < ds.topology.strands.size(); ++s) {
    renderer::SceneStrand st;
    st.id = ds.topology.strands[s].id;
    st.nucleotides = ds.topology.strands[s].five_to_three;
    st.circular = ds.topology.strands[s].circular;
    st.colour = renderer::strand_colour(s);
    scene.strands.push_back(st);
  }
  return scene;
}

}  // namespace synopset::test
