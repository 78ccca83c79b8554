// Atomistic templates (issue 5): applied to an ideal B-DNA duplex (Open Babel, a sequence other than
// the one the table was made from) the templates put every atom where the reference has it.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "synopset/renderer/atom_templates.hpp"

using namespace synopset::renderer;

namespace {

struct RefResidue {
  Base base = Base::A;
  std::map<std::string, glm::vec3> atoms;  // Angstrom
};

std::vector<RefResidue> read_reference(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<RefResidue> out;
  std::string line;
  int last = -1;
  while (std::getline(in, line)) {
    if (line.rfind("ATOM", 0) != 0) continue;
    const int resi = std::stoi(line.substr(22, 4));
    if (resi != last) {
      RefResidue r;
      const char b = line[19];
      r.base = b == 'A' ? Base::A : b == 'G' ? Base::G : b == 'C' ? Base::C : Base::T;
      out.push_back(r);
      last = resi;
    }
    std::string name = line.substr(12, 4);
    name.erase(name.find_last_not_of(' ') + 1);
    out.back().atoms[name] = {std::stof(line.substr(30, 8)), std::stof(line.substr(38, 8)),
                              std::stof(line.substr(46, 8))};
  }
  return out;
}

// The oxDNA frame of a nucleotide from its atoms, the convention the table states: r = mean of the
// heavy atoms, a3 = ring normal oriented C3'->C5', a1 from the ring's pair vectors, orthogonalised.
void ox_frame(const RefResidue& r, glm::vec3& pos, glm::vec3& a1, glm::vec3& a3) {
  glm::vec3 sum(0.0f);
  for (const auto& [n, p] : r.atoms) sum += p;
  pos = sum / static_cast<float>(r.atoms.size());
  const char* ring[] = {"C2", "C4", "C5", "C6", "N1", "N3"};
  const glm::vec3 ref = r.atoms.at("C5'") - r.atoms.at("C3'");
  a3 = glm::vec3(0.0f);
  for (const char* x : ring)
    for (const char* y : ring)
      for (const char* z : ring) {
        if (x == y || y == z || x == z) continue;
        glm::vec3 n = glm::normalize(glm::cross(glm::normalize(r.atoms.at(x) - r.atoms.at(y)),
                                                glm::normalize(r.atoms.at(x) - r.atoms.at(z))));
        a3 += glm::dot(n, ref) >= 0.0f ? n : -n;
      }
  a3 = glm::normalize(a3);
  const bool pyrimidine = r.base == Base::C || r.base == Base::T;
  const std::pair<const char*, const char*> pairs[2][3] = {{{"N1", "C4"}, {"C2", "N3"}, {"C6", "C5"}},
                                                           {{"N3", "C6"}, {"C2", "N1"}, {"C4", "C5"}}};
  a1 = glm::vec3(0.0f);
  for (const auto& [p, q] : pairs[pyrimidine ? 1 : 0]) a1 += glm::normalize(r.atoms.at(p) - r.atoms.at(q));
  a1 = glm::normalize(a1 - glm::dot(a1, a3) * a3);
}

}  // namespace

TEST_CASE("atom templates: table contents", "[atom]") {
  const AtomTemplates& t = atom_templates();
  CHECK(t.of(Base::A).size() == 21);  // 11 sugar-phosphate + 10 base heavy atoms
  CHECK(t.of(Base::G).size() == 22);
  CHECK(t.of(Base::C).size() == 19);
  CHECK(t.of(Base::T).size() == 20);
  CHECK(t.max_atoms() == 22);
  for (const auto& atoms : t.by_base) {
    for (const TemplateAtom& a : atoms) {
      const float bondi = a.element == 'C'   ? 1.70f
                          : a.element == 'N' ? 1.55f
                          : a.element == 'O' ? 1.52f
                                             : 1.80f;
      CHECK(a.radius * kAngstromPerUnit == Approx(bondi));
      CHECK(glm::length(a.local) < 1.2f);  // within ~10 A of the nucleotide's centre
    }
  }
}

TEST_CASE("atom templates reproduce an ideal duplex within 1 A", "[atom]") {
  const auto ref =
      read_reference(std::string(SYNOPSET_FIXTURES) + "/../../renderer/data/atom_reference_duplex.pdb");
  REQUIRE(ref.size() == 24);
  const AtomTemplates& t = atom_templates();
  float worst = 0.0f;
  std::size_t compared = 0;
  for (const RefResidue& r : ref) {
    glm::vec3 pos, a1, a3;
    ox_frame(r, pos, a1, a3);
    pos /= kAngstromPerUnit;  // oxDNA units, as a trajectory gives it
    const glm::vec3 a2 = glm::cross(a3, a1);
    REQUIRE(t.of(r.base).size() == r.atoms.size());
    for (const TemplateAtom& a : t.of(r.base)) {
      const glm::vec3 placed = place_atom(a, pos, a1, a2, a3) * kAngstromPerUnit;
      worst = std::max(worst, glm::distance(placed, r.atoms.at(a.name)));
      ++compared;
    }
  }
  INFO("worst atom deviation " << worst << " A over " << compared << " atoms");
  CHECK(compared > 450);
  CHECK(worst < 1.0f);
}

TEST_CASE("atom template table errors name file and line", "[atom]") {
  CHECK_THROWS_WITH(
      parse_atom_templates("# c\nbase\tatom\telement\tx\ty\tz\tradius\nA\tP\tP\t1\tx\t0\t1.8\n", "t.tsv"),
      Catch::Contains("t.tsv:3"));
  CHECK_THROWS_WITH(
      parse_atom_templates("base\tatom\telement\tx\ty\tz\tradius\nA\tP\tP\t1\t0\t0\t1.8\n", "t.tsv"),
      Catch::Contains("no atoms for base G"));
  CHECK_THROWS_WITH(parse_atom_templates("nonsense\n", "t.tsv"), Catch::Contains("t.tsv:1"));
}
