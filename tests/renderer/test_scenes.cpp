#include "test_scenes.hpp"

#include <array>
#include <filesystem>

#include "synopset/renderer/camera_auto.hpp"
#include "synopset/renderer/colours.hpp"
#include "synopset/renderer/layout.hpp"
#include "synopset/renderer/level_chains.hpp"
#include "synopset/renderer/orientation.hpp"
#include "synopset/trajectory/topology.hpp"
#include "synopset/trajectory/trajectory_store.hpp"
#include "test_data.hpp"

namespace synopset::renderer::test {

Status pattern_status(int i) {
  static const Status kPattern[] = {
      Status::correct, Status::correct,  Status::incorrect,     Status::unbonded, Status::single,
      Status::correct, Status::unbonded, Status::single_bonded, Status::correct,  Status::unbonded};
  return kPattern[i % 10];
}

namespace {

/// A width x height scene of three strands of these lengths (identity colours, consecutive indices).
Scene strands_scene(int width, int height, const std::array<int, 3>& lengths) {
  Scene scene;
  scene.width = width;
  scene.height = height;
  int next = 0;
  for (int s = 0; s < 3; ++s) {
    SceneStrand strand;
    strand.id = s + 1;
    strand.colour = strand_colour(std::size_t(s));
    for (int i = 0; i < lengths[std::size_t(s)]; ++i) strand.nucleotides.push_back(next++);
    scene.strands.push_back(strand);
  }
  return scene;
}

}  // namespace

Scene small_scene(int width, int height) {
  Scene scene = strands_scene(width, height, {12, 8, 20});
  for (int i = 0; i < 40; ++i) {
    scene.positions.push_back(glm::vec3(float(i % 12) * 0.4f, float(i / 12) * 2.5f, 0.0f));
    scene.status.push_back(pattern_status(i));
    scene.base.push_back(Base(i % 4));
  }
  scene.structure_radius = 6.0f;
  return scene;
}

Scene facing_strands(int width, int height, float spacing) {
  Scene scene = strands_scene(width, height, {10, 10, 10});
  for (int i = 0; i < 30; ++i) {
    scene.positions.push_back(glm::vec3(0.8f * float(i % 10) - 3.6f, spacing * float(i / 10 - 1), 0.0f));
    scene.a1.push_back(glm::vec3(0, 0, 1));
    scene.a3.push_back(glm::vec3(1, 0, 0));
    scene.status.push_back(pattern_status(i));
    scene.base.push_back(Base(i % 4));
  }
  scene.structure_radius = bounding_radius(scene.positions);
  scene.camera = fit_camera(Camera{}, scene.positions, float(width) / float(height));
  return scene;
}

Scene snodin_scene(int width, int height) {
  const std::filesystem::path dir = synopset::test::shared_data("snodin-plane-37C");
  const auto top = trajectory::read_topology(dir / "generated.top");
  trajectory::StoreOptions opts;
  opts.use_cache = false;
  auto store = trajectory::TrajectoryStore::open(dir / "trajectory_sim_10Frame.dat", top.size(), opts);
  trajectory::Frame frame;
  store->read_frame(0, frame);
  Scene scene;
  scene.width = width;
  scene.height = height;
  std::vector<StrandShape> shapes;
  for (std::size_t s = 0; s < top.strands.size(); ++s) {
    SceneStrand strand;
    strand.id = top.strands[s].id;
    strand.nucleotides = top.strands[s].five_to_three;
    strand.colour = strand_colour(s);
    scene.strands.push_back(strand);
    shapes.push_back({strand.id, int(strand.nucleotides.size()), !top.new_format});
  }
  glm::dvec3 mean(0.0);
  for (const auto& r : frame.r) mean += r;
  mean /= double(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    scene.positions.push_back(glm::vec3(frame.r[i] - mean));
    scene.a1.push_back(glm::vec3(frame.a1[i]));
    scene.a3.push_back(glm::vec3(frame.a3[i]));
    scene.status.push_back(pattern_status(int(i)));
    scene.base.push_back(top.base_type[i] >= 0 && top.base_type[i] < 4 ? Base(top.base_type[i])
                                                                       : Base::other);
  }
  scene.structure_radius = bounding_radius(scene.positions);
  scene.layout2d = resolve_layout(read_layout(dir / "plane.finalShape"), shapes);
  scene.layout3d = layout3d_to_world(resolve_layout(read_layout(dir / "plane.finalShape3D"), shapes),
                                     scene.structure_radius);
  return scene;
}

Scene snodin_world_scene(int width, int height) {
  Scene s = snodin_scene(width, height);
  const WorldFrame frame = principal_world_frame(s.positions);
  orient_scene(frame.rotation, frame.centre, s);
  std::vector<std::vector<std::int32_t>> strands;
  for (const auto& st : s.strands) strands.push_back(st.nucleotides);
  s.layout3d = align_layout3d(s.layout3d, strands, s.positions);
  s.layout2d = align_layout2d(s.layout2d, strands, s.positions);
  s.camera.yaw = 0.6f;
  s.camera.pitch = 0.3f;
  return s;
}

std::string save_image(const Image& image, const std::string& name) {
  const std::string path = (std::filesystem::current_path() / (name + ".png")).string();
  write_image(path, image);
  return path;
}

}  // namespace synopset::renderer::test
