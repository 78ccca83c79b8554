#include "synopset/demo/script.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "random.hpp"

namespace synopset::demo {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dmat3 rotation(double about_x, double about_y) {
  const double cx = std::cos(about_x), sx = std::sin(about_x), cy = std::cos(about_y), sy = std::sin(about_y);
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  const glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  return ry * rx;
}

glm::dvec3 jitter(Random& rng, double sigma) {
  return sigma * glm::dvec3(rng.normal(), rng.normal(), rng.normal());
}

}  // namespace

Script::Script(const Tile& tile, std::size_t frames, Kind kind, std::uint64_t seed)
    : tile_(tile), frames_(std::max<std::size_t>(frames, 1)), kind_(kind), seed_(seed) {
  box_ = std::ceil(2.5 * tile.bounding_radius() + 30.0);
  const double n = static_cast<double>(frames_);
  ramp_ = std::max(3.0, n / 150.0);
  const std::size_t strands = tile.strands().size();
  times_.assign(2 * strands, 0.0);
  phases_.assign(2 * strands, 0.0);
  for (std::size_t s = 1; s < strands; ++s) {
    Random rng(seed, 0xdeadbeefull, s);
    const double first = n * (0.06 + 0.72 * rng.uniform());
    const double second = first + n * (0.01 + 0.08 * rng.uniform());
    const bool swap = rng.uniform() < 0.5;
    times_[2 * s] = swap ? second : first;
    times_[2 * s + 1] = swap ? first : second;
    phases_[2 * s] = 2 * kPi * rng.uniform();
    phases_[2 * s + 1] = 2 * kPi * rng.uniform();
  }
}

double Script::unbound_for(std::int32_t strand, int domain, std::size_t f) const {
  const double t = times_[2 * static_cast<std::size_t>(strand) + static_cast<std::size_t>(domain)];
  const double x = static_cast<double>(f);
  return kind_ == Kind::kDisassembly ? x - t : t - x;
}

bool Script::attached(std::int32_t strand, int domain, std::size_t f) const {
  return strand == 0 || unbound_for(strand, domain, f) < 0;
}

void Script::frame(std::size_t f, std::vector<Nucleotide>& out, double& attached_fraction) const {
  const auto& design = tile_.design();
  out.resize(design.size());
  const double x = static_cast<double>(f);
  const glm::dmat3 rot =
      rotation(0.10 * std::sin(2 * kPi * x / 1100.0), 0.14 * std::sin(2 * kPi * x / 700.0));
  const glm::dvec3 centre(0.5 * box_);
  const glm::dvec3 normal(0, 0, 1);
  std::size_t bound = 0, domains = 0;
  for (const auto& [first, length] : tile_.strands()) {
    const std::int32_t s = tile_.strand_of()[static_cast<std::size_t>(first)];
    double u[2] = {-1, -1};
    if (s > 0) {
      u[0] = unbound_for(s, 0, f);
      u[1] = unbound_for(s, 1, f);
      domains += 2;
      bound += (u[0] < 0) + (u[1] < 0);
    }
    // A free staple (both domains unbound) drifts off the tile and wanders.
    const double free_for = std::min(u[0], u[1]);
    glm::dvec3 drift(0.0);
    if (free_for >= 0) {
      const double p0 = phases_[2 * static_cast<std::size_t>(s)],
                   p1 = phases_[2 * static_cast<std::size_t>(s) + 1];
      const double away = std::min(0.3 * box_, 2.0 + 0.05 * free_for) * (1 - std::exp(-free_for / ramp_));
      const double side = std::min(5.0, 0.02 * free_for);
      drift = {side * std::sin(0.013 * free_for + p0), side * std::cos(0.017 * free_for + p1), away};
    }
    for (std::int32_t k = 0; k < length; ++k) {
      const auto i = static_cast<std::size_t>(first + k);
      Random rng(seed_, f, i);
      const int domain = k < Tile::kDomain ? 0 : 1;
      Nucleotide nt = design[i];
      double sigma = 0.02;
      if (s > 0 && u[domain] >= 0) {
        // Peel a dangling domain away from the tile, more at its free end than at the crossover.
        const int q = domain == 0 ? Tile::kDomain - 1 - k : k - Tile::kDomain;
        const double peel = (1 - std::exp(-u[domain] / ramp_)) * (1.0 + 2.5 * (q + 1) / Tile::kDomain);
        nt.r += peel * normal + drift;
        sigma = 0.05;
      }
      nt.r += jitter(rng, sigma);
      nt.a1 = glm::normalize(nt.a1 + jitter(rng, 0.03));
      glm::dvec3 a3 = nt.a3 + jitter(rng, 0.03);
      nt.a3 = glm::normalize(a3 - glm::dot(a3, nt.a1) * nt.a1);
      out[i] = {centre + rot * nt.r, rot * nt.a1, rot * nt.a3};
    }
  }
  attached_fraction = domains ? static_cast<double>(bound) / static_cast<double>(domains) : 1.0;
}

}  // namespace synopset::demo
