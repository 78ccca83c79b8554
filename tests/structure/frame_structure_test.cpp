// The structure of a frame (pure): exactly the level-7 spheres the scene pipeline draws, times 8.518,
// one chain per strand, one residue per nucleotide, B-factors from statuses or occupancy. Data: the
// trimmed oxDNA runs of tests/data (always), the Snodin sample (skipped when absent).
#include <catch2/catch.hpp>

#include <set>

#include "../net/temp_dir.hpp"
#include "many_strands.hpp"
#include "representation.hpp"  // renderer/src: build_draw_list, what the renderer draws
#include "structure_parsers.hpp"
#include "synopset/analysis/occupancy.hpp"
#include "synopset/analysis/status.hpp"
#include "synopset/renderer/atom_templates.hpp"
#include "synopset/scene/scene_builder.hpp"
#include "synopset/structure/frame_structure.hpp"
#include "synopset/structure/writers.hpp"
#include "test_data.hpp"

using namespace synopset;
using namespace synopset::structure;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const scene::Source> load(const fs::path& dir, const char* top, const char* traj,
                                          const fs::path& cache, const char* design = nullptr) {
  scene::SourceFiles f;
  f.topology = dir / top;
  f.trajectory = dir / traj;
  if (design) f.design = dir / design;
  f.model_dir = dir;
  trajectory::StoreOptions so;
  so.cache_dir = cache;
  std::vector<std::string> warnings;
  return scene::Source::load(f, so, warnings);
}

fs::path run(const char* name) {
  return fs::path(SYNOPSET_TRIMMED_RUNS) / name;
}

/// The level-7 spheres the renderer draws for a frame, the camera zoomed out so that none is culled.
std::vector<renderer::SphereInstance> drawn_spheres(const std::shared_ptr<const scene::Source>& source,
                                                    std::size_t frame) {
  scene::View view;
  view.frame = static_cast<std::int64_t>(frame);
  view.level = 7.0;
  view.camera.zoom = 0.25;
  renderer::Scene scene;
  scene::SceneBuilder(source).build(view, scene);
  const renderer::DrawList list = renderer::build_draw_list(scene);
  REQUIRE(list.layers.size() == 1);
  return list.layers[0].spheres;
}

char base_letter_of(const std::string& residue) {
  return residue.size() == 2 ? residue[1] : '?';
}

/// Counts, chains, residues and coordinates of `s` against the topology and the drawn spheres, and
/// the same once more through the PDB text.
void check_is_level7(const std::shared_ptr<const scene::Source>& source, std::size_t frame,
                     const Structure& s) {
  const auto& top = source->topology();
  std::size_t expected_atoms = 0;
  for (int b : top.base_type)
    expected_atoms += renderer::atom_templates().of(static_cast<renderer::Base>(b)).size();
  CHECK(s.atoms.size() == expected_atoms);
  CHECK(s.residues.size() == top.size());
  REQUIRE(s.chains.size() == top.strand_count());
  std::size_t r = 0;
  for (std::size_t c = 0; c < s.chains.size(); ++c) {
    CHECK(s.chains[c].strand == top.strands[c].id);
    CHECK(s.chains[c].id == chain_id(c));
    int seq = 0;
    for (const std::int32_t nt : top.strands[c].five_to_three) {
      const Residue& res = s.residues[r++];
      CHECK(res.chain == c);
      CHECK(res.seq == ++seq);
      CHECK(res.nucleotide == nt);
      const char letter = top.base_letter[std::size_t(nt)];
      CHECK(base_letter_of(res.name) == (letter == 'U' ? 'T' : letter));
    }
  }
  const auto spheres = drawn_spheres(source, frame);
  REQUIRE(spheres.size() == s.atoms.size());
  const double k = renderer::kAngstromPerUnit;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const glm::dvec3 centre = glm::dvec3(glm::vec3(spheres[i].centre_radius)) * k;
    CHECK(s.atoms[i].position_A.x == Approx(centre.x).margin(1e-4));
    CHECK(s.atoms[i].position_A.y == Approx(centre.y).margin(1e-4));
    CHECK(s.atoms[i].position_A.z == Approx(centre.z).margin(1e-4));
  }
  const test::PdbFile pdb = test::parse_pdb(write_pdb(s));
  REQUIRE(pdb.atoms.size() == spheres.size());
  CHECK(pdb.ters == s.chains.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const glm::dvec3 centre = glm::dvec3(glm::vec3(spheres[i].centre_radius)) * k;
    CHECK(pdb.atoms[i].x == Approx(centre.x).margin(5.1e-4));
    CHECK(pdb.atoms[i].y == Approx(centre.y).margin(5.1e-4));
    CHECK(pdb.atoms[i].z == Approx(centre.z).margin(5.1e-4));
    CHECK(pdb.atoms[i].name == s.atoms[i].name);
  }
  const test::CifFile cif = test::parse_mmcif(write_mmcif(s));
  CHECK(cif.loop("_atom_site.").rows.size() == s.atoms.size());
}

}  // namespace

TEST_CASE("a frame's structure is the level-7 spheres times 8.518 with a chain per strand", "[structure]") {
  testing::TempDir tmp;
  SECTION("duplex20-melt") {
    const auto source = load(run("duplex20-melt"), "generated.top", "trajectory.dat", tmp.path());
    StructureRequest r;
    r.frame = 30;
    r.dataset = "duplex20-melt";
    const Structure s = frame_structure(source, r);
    check_is_level7(source, 30, s);
    CHECK(s.provenance.frame == 30);
    CHECK(s.provenance.step == source->store()->step(30));
    CHECK(s.provenance.model == "oxdna2");
    CHECK(s.provenance.dataset == "duplex20-melt");
  }
  SECTION("tetrahedron-25C: four circular strands, a design pairs file") {
    const auto source =
        load(run("tetrahedron-25C"), "tetra.top", "trajectory.dat", tmp.path(), "designed_pairs.txt");
    StructureRequest r;
    r.frame = 5;
    check_is_level7(source, 5, frame_structure(source, r));
  }
  SECTION("hairpin-vmmc: oxDNA1, one strand") {
    const auto source = load(run("hairpin-vmmc"), "initial.top", "trajectory.dat", tmp.path());
    StructureRequest r;
    r.frame = 100;
    const Structure s = frame_structure(source, r);
    check_is_level7(source, 100, s);
    CHECK(s.provenance.model == "oxdna1");
  }
}

TEST_CASE("the Snodin sample's structure is its level-7 spheres", "[structure][snodin]") {
  const fs::path dir = test::shared_data("snodin-plane-37C");
  testing::TempDir tmp;
  const auto source =
      load(dir, "generated.top", "trajectory_sim_10Frame.dat", tmp.path(), "sim_10Frame.dance");
  StructureRequest r;
  r.frame = 9;
  const Structure s = frame_structure(source, r);
  CHECK(s.chains.size() == 13);
  check_is_level7(source, 9, s);
}

TEST_CASE("B-factors: the frame's statuses or the occupancy over from to to", "[structure]") {
  testing::TempDir tmp;
  const auto source = load(run("duplex20-melt"), "generated.top", "trajectory.dat", tmp.path());
  const auto& top = source->topology();
  StructureRequest r;
  r.frame = 40;
  const Structure s = frame_structure(source, r);
  trajectory::Frame f;
  source->store()->read_frame(40, f);
  const auto b = analysis::analyse_frame(top, source->design(), f, 40, source->settings());
  std::set<double> seen;
  for (const Atom& a : s.atoms) {
    const auto nt = std::size_t(s.residues[a.residue].nucleotide);
    CHECK(a.bfactor == status_bfactor(b.status[nt]));
    seen.insert(a.bfactor);
  }
  CHECK(seen.size() >= 2);  // melting: some pairs hold, some have opened
  CHECK(status_bfactor(analysis::Status::correct) == 1.0);
  CHECK(status_bfactor(analysis::Status::single) == 0.75);
  CHECK(status_bfactor(analysis::Status::unbonded) == 0.5);
  CHECK(status_bfactor(analysis::Status::incorrect) == 0.0);
  CHECK(status_bfactor(analysis::Status::single_bonded) == 0.0);

  r.bfactor = BFactor::occupancy;
  r.from = 10;
  r.to = 50;
  const Structure o = frame_structure(source, r);
  // The occupancy counted here, frame by frame, independently of analysis::occupancy.
  std::vector<int> correct(top.size(), 0);
  for (std::size_t k = 10; k < 50; ++k) {
    source->store()->read_frame(k, f);
    const auto fb = analysis::analyse_frame(top, source->design(), f, std::int64_t(k), source->settings());
    for (std::size_t i = 0; i < top.size(); ++i) correct[i] += fb.status[i] == analysis::Status::correct;
  }
  std::set<double> values;
  for (const Atom& a : o.atoms) {
    const auto nt = std::size_t(o.residues[a.residue].nucleotide);
    CHECK(a.bfactor == Approx(correct[nt] / 40.0));
    values.insert(a.bfactor);
  }
  CHECK(values.size() >= 2);
  CHECK(o.provenance.bfactor.find("occupancy") != std::string::npos);
  CHECK(o.provenance.bfactor.find("10 to 49") != std::string::npos);
  // Coordinates do not depend on the B-factor.
  REQUIRE(o.atoms.size() == s.atoms.size());
  CHECK(o.atoms.back().position_A == s.atoms.back().position_A);

  r.from = 50;
  r.to = 50;
  CHECK_THROWS_AS(frame_structure(source, r), std::invalid_argument);
  r.from = 0;
  r.to = source->store()->frame_count() + 1;
  CHECK_THROWS_WITH(frame_structure(source, r), Catch::Contains("non-empty range"));
}

TEST_CASE("a strand selection writes those strands only and relabels them from A", "[structure]") {
  testing::TempDir tmp;
  const auto source =
      load(run("tetrahedron-25C"), "tetra.top", "trajectory.dat", tmp.path(), "designed_pairs.txt");
  const auto& top = source->topology();
  StructureRequest r;
  r.frame = 2;
  r.strands = parse_strand_list("4,2", top);
  CHECK(r.strands == std::vector<int>{2, 4});
  const Structure s = frame_structure(source, r);
  REQUIRE(s.chains.size() == 2);
  CHECK(s.chains[0].id == "A");
  CHECK(s.chains[0].strand == 2);
  CHECK(s.chains[1].strand == 4);
  CHECK(s.residues.size() == top.strands[1].five_to_three.size() + top.strands[3].five_to_three.size());
  CHECK(s.residues.front().nucleotide == top.strands[1].five_to_three.front());
  // The same atoms as the whole structure's strands 2 and 4.
  r.strands.clear();
  const Structure all = frame_structure(source, r);
  std::size_t first = 0;
  while (all.residues[all.atoms[first].residue].chain != 1) ++first;
  CHECK(s.atoms.front().position_A == all.atoms[first].position_A);

  CHECK(parse_strand_list("1-3", top) == std::vector<int>{1, 2, 3});
  CHECK(parse_strand_list("3,1-2,2", top) == std::vector<int>{1, 2, 3});
  CHECK_THROWS_WITH(parse_strand_list("5", top),
                    Catch::Contains("no strand 5") && Catch::Contains("4 strands"));
  CHECK_THROWS_WITH(parse_strand_list("3-1", top), Catch::Contains("reversed"));
  CHECK_THROWS_WITH(parse_strand_list("a", top),
                    Catch::Contains("'a'") && Catch::Contains("not a strand id"));
  CHECK_THROWS_AS(parse_strand_list("", top), std::invalid_argument);
  CHECK_THROWS_AS(parse_strand_list("1,,2", top), std::invalid_argument);
  CHECK_THROWS_AS(parse_strand_list("1-", top), std::invalid_argument);
  r.strands = {7};
  CHECK_THROWS_AS(frame_structure(source, r), std::invalid_argument);
  r.strands.clear();
  r.frame = source->store()->frame_count();
  CHECK_THROWS_AS(frame_structure(source, r), std::out_of_range);
}

TEST_CASE("63 strands of 80 nt: PDB refuses (chains then atoms) and mmCIF holds it", "[structure]") {
  testing::TempDir tmp;
  const fs::path dir = test::write_many_strands(tmp.path() / "many", 63, 80);
  const auto source = load(dir, "many.top", "trajectory.dat", tmp.path());
  StructureRequest r;
  r.frame = 1;
  const Structure s = frame_structure(source, r);
  CHECK(s.chains.size() == 63);
  CHECK(s.atoms.size() > kPdbMaxSerial);
  CHECK_THROWS_WITH(write_pdb(s), Catch::Contains("63 chains") && Catch::Contains("use cif"));
  const test::CifFile cif = test::parse_mmcif(write_mmcif(s));
  const auto& atoms = cif.loop("_atom_site.");
  CHECK(atoms.rows.size() == s.atoms.size());
  CHECK(atoms.rows.back()[atoms.column("_atom_site.label_asym_id")] == "AA");
  r.strands = parse_strand_list("1-62", source->topology());
  const Structure s62 = frame_structure(source, r);
  CHECK(s62.atoms.size() + 62 > kPdbMaxSerial);
  CHECK_THROWS_WITH(write_pdb(s62), Catch::Contains("atoms") && Catch::Contains("use cif"));
  r.strands = parse_strand_list("1-10", source->topology());
  CHECK(test::parse_pdb(write_pdb(frame_structure(source, r))).atoms.size() > 0);
}
