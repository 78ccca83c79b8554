#include "synopset/analysis/display.hpp"

#include <cctype>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace synopset::analysis {

std::string_view to_string(PbcMode mode) {
  switch (mode) {
    case PbcMode::center:
      return "center";
    case PbcMode::box:
      return "box";
    case PbcMode::none:
      return "none";
  }
  return "center";
}

std::optional<PbcMode> parse_pbc_mode(std::string_view text) {
  std::string s(text);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "center" || s == "centre") return PbcMode::center;
  if (s == "box") return PbcMode::box;
  if (s == "none") return PbcMode::none;
  return std::nullopt;
}

glm::dvec3 periodic_centre(const std::vector<glm::dvec3>& r, const glm::dvec3& box) {
  glm::dvec3 out(0.0);
  if (r.empty()) return out;
  for (int k = 0; k < 3; ++k) {
    double c = 0, s = 0, plain = 0;
    const double scale = 2 * M_PI / box[k];
    for (const auto& p : r) {
      c += std::cos(p[k] * scale);
      s += std::sin(p[k] * scale);
      plain += p[k] - box[k] * std::floor(p[k] / box[k]);
    }
    if (std::hypot(c, s) < 1e-9 * static_cast<double>(r.size())) {
      out[k] = plain / static_cast<double>(r.size());
      continue;
    }
    double angle = std::atan2(s, c);
    if (angle < 0) angle += 2 * M_PI;
    out[k] = angle / scale;
  }
  return out;
}

void wrap_for_display(std::vector<glm::dvec3>& r, const glm::dvec3& box, PbcMode mode) {
  if (mode == PbcMode::none || r.empty()) return;
  const glm::dvec3 low = mode == PbcMode::box ? glm::dvec3(0.0) : periodic_centre(r, box) - 0.5 * box;
  for (auto& p : r)
    for (int k = 0; k < 3; ++k) p[k] -= box[k] * std::floor((p[k] - low[k]) / box[k]);
}

void backbone_breaks_into(const trajectory::Topology& topology, const trajectory::Frame& frame, Model model,
                          std::vector<std::uint8_t>& out, double max_distance) {
  const std::size_t n = topology.size();
  out.assign(n, 0);
  const double limit2 = max_distance * max_distance;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t j = topology.n3[i];
    if (j < 0) continue;
    const glm::dvec3 d = backbone_site(model, frame.r[i], frame.a1[i], frame.a3[i]) -
                         backbone_site(model, frame.r[j], frame.a1[j], frame.a3[j]);
    out[i] = glm::dot(d, d) > limit2 ? 1 : 0;
  }
}

void orthonormalise(glm::dvec3& a1, glm::dvec3& a3) {
  const double l1 = glm::length(a1);
  a1 = l1 > 1e-12 ? a1 / l1 : glm::dvec3(1, 0, 0);
  glm::dvec3 v = a3 - glm::dot(a3, a1) * a1;
  double l3 = glm::length(v);
  if (l3 < 1e-12) {  // a3 parallel to a1 or zero: any unit vector orthogonal to a1
    v = glm::cross(a1, std::fabs(a1.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
    l3 = glm::length(v);
  }
  a3 = v / l3;
}

void interpolate_frames_into(const trajectory::Frame& a, const trajectory::Frame& b, double t,
                             trajectory::Frame& out) {
  const trajectory::Frame& meta = t < 0.5 ? a : b;
  out.step = meta.step;
  out.box = meta.box;
  out.energy = meta.energy;
  out.has_energy = meta.has_energy;
  out.columns = meta.columns;
  const std::size_t n = std::min(a.size(), b.size());
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.r[i] = a.r[i] + t * (b.r[i] - a.r[i]);
    out.a1[i] = a.a1[i] + t * (b.a1[i] - a.a1[i]);
    out.a3[i] = a.a3[i] + t * (b.a3[i] - a.a3[i]);
    orthonormalise(out.a1[i], out.a3[i]);
  }
}

}  // namespace synopset::analysis
