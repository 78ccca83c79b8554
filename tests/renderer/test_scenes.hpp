#pragma once
// Scenes for the renderer tests: a small synthetic fixture and Snodin's plane from ../shared/data.
#include <string>

#include "synopset/renderer/image.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer::test {

/// Three strands (12, 8, 20 nucleotides) with a fixed pattern of all five statuses, no layouts.
Scene small_scene(int width, int height);
/// Snodin's plane: topology, first frame's positions (re-centred), the authors' 2D and 3D layouts,
/// statuses from a fixed pattern (tests of the analysis check real statuses).
Scene snodin_scene(int width, int height);
/// Snodin's plane as the scene builders make it (issue 18): snodin_scene turned into its world frame
/// (principal_world_frame), both layouts rigidly fitted to it, the camera at yaw 0.6, pitch 0.3.
Scene snodin_world_scene(int width, int height);
/// Three straight strands of 10 along x, `spacing` units apart, every base facing the camera (a1 = +z,
/// the eye of yaw 0 looks down -z: no nucleotide hides another's site), statuses by pattern_status, the
/// camera fitted to them.
Scene facing_strands(int width, int height, float spacing);
/// Status pattern used by the fixtures: nucleotide i gets pattern_status(i).
Status pattern_status(int i);

/// Writes `image` as <name>.png in the working directory (ctest runs tests in the build tree, so the
/// image lands next to the test output) and returns its path.
std::string save_image(const Image& image, const std::string& name);

}  // namespace synopset::renderer::test
