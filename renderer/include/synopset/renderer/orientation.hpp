#pragma once
#include <array>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// Eigenvectors (unit, orthogonal) of a symmetric 3x3 matrix by Jacobi rotations, sorted by decreasing
/// eigenvalue; `values` (optional) gets the eigenvalues in the same order.
std::array<glm::dvec3, 3> symmetric_eigenvectors(glm::dmat3 a, glm::dvec3* values = nullptr);

/// The principal-axes basis of a point set (issue 18, SPEC §8 camera): the proper rotation R that maps
/// a point p (taken about the points' mean m) to R (p - m) with the longest axis along +x, the middle
/// one along +y and the thinnest along +z, so the front camera (looking down -z) sees the structure
/// flat and wide. Signs are deterministic: each of the first two axes points to the side with the
/// larger third moment (the heavier tail), ties broken by its largest component being positive; the
/// third is their cross product, so det R = +1. Fewer than 3 points, or all coincident: identity.
glm::mat3 principal_frame(const std::vector<glm::vec3>& points);

/// A rigid change of world frame: p -> rotation * (p - centre).
struct WorldFrame {
  glm::mat3 rotation{1.0f};
  glm::vec3 centre{0.0f};
  glm::vec3 apply(glm::vec3 p) const { return rotation * (p - centre); }
};

/// The world frame of a dataset, chosen once (issue 18): principal_frame of its design positions,
/// about their mean. CLI, REST and streams all apply this one frame to every frame's positions.
WorldFrame principal_world_frame(const std::vector<glm::vec3>& design_positions);

/// The proper rotation Q minimising sum |Q (from_i - cf) - (to_i - ct)|^2 (Kabsch; cf, ct the
/// centroids): rotation only, no scale, no reflection. Sizes must match; fewer than 2 pairs: identity.
/// Degenerate sets (collinear, coplanar) get a rotation that still minimises the sum.
glm::mat3 kabsch_rotation(const std::vector<glm::vec3>& from, const std::vector<glm::vec3>& to);

/// Root mean square distance between corresponding points (sizes must match; 0 for none).
float rmsd(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b);

/// Mean of the points (double accumulation; the origin for none).
glm::vec3 centroid(const std::vector<glm::vec3>& points);

/// p -> rotation * (p - centre) for every point.
void rotate_points(const glm::mat3& rotation, glm::vec3 centre, std::vector<glm::vec3>& points);

/// Rotates a scene's per-nucleotide geometry about `centre` by the dataset's principal frame: the
/// positions, backbone and smoothed backbone sites are mapped by p -> rotation * (p - centre) and the
/// a1 / a3 vectors are rotated. Layouts, camera and the rest are left alone (layouts are fitted once
/// per dataset, see fit_layout3d).
void orient_scene(const glm::mat3& rotation, glm::vec3 centre, Scene& scene);

}  // namespace synopset::renderer
