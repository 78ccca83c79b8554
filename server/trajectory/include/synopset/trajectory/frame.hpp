#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace synopset::trajectory {

/// One trajectory frame as structure-of-arrays, in topology order. Positions stay in double: raw
/// coordinates can reach +-10^3 box units. Velocities are not kept.
struct Frame {
  std::int64_t step = 0;           ///< the `t = ` value
  glm::dvec3 box{0.0};             ///< the `b = ` box lengths
  std::array<double, 3> energy{};  ///< the `E = ` values (Etot U K); zeros when absent
  bool has_energy = false;
  int columns = 0;             ///< 9 or 15
  std::vector<glm::dvec3> r;   ///< centre of mass
  std::vector<glm::dvec3> a1;  ///< backbone -> base unit vector
  std::vector<glm::dvec3> a3;  ///< base normal

  std::size_t size() const { return r.size(); }
  void resize(std::size_t n) {
    r.resize(n);
    a1.resize(n);
    a3.resize(n);
  }
};

}  // namespace synopset::trajectory
