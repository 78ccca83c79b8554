// `synopset export` run as a process: a dataset directory or TOPOLOGY TRAJECTORY in, PDB or mmCIF out
// (read back with the strict parsers), B-factor choices, strand selections and every refusal.
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include "../net/temp_dir.hpp"
#include "../structure/many_strands.hpp"
#include "../structure/structure_parsers.hpp"
#include "run_synopset.hpp"
#include "test_data.hpp"

namespace fs = std::filesystem;
using synopset::testing::ProcessResult;
using synopset::testing::TempDir;

namespace {

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ProcessResult run_export(const TempDir& tmp, const std::string& args) {
  return synopset::testing::run_synopset("export " + args, tmp.path());
}

const fs::path kDuplex = synopset::test::fixtures("oxdna-runs/duplex20-melt");

std::string remarks_of(const synopset::test::PdbFile& f) {
  std::string all;
  for (const auto& r : f.remarks) all += r + "\n";
  return all;
}

}  // namespace

TEST_CASE("export a dataset directory as PDB: chains and residues and provenance", "[export_command]") {
  TempDir tmp;
  const fs::path out = tmp.path() / "f5.pdb";
  const ProcessResult r = run_export(tmp, q(kDuplex) + " --frame 5 --format pdb -o " + q(out));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto pdb = synopset::test::parse_pdb(slurp(out));
  std::set<char> chains;
  std::set<std::pair<char, int>> residues;
  for (const auto& a : pdb.atoms) {
    chains.insert(a.chain);
    residues.insert({a.chain, a.seq});
    CHECK((a.residue == "DA" || a.residue == "DC" || a.residue == "DG" || a.residue == "DT"));
  }
  CHECK(chains == std::set<char>{'A', 'B'});
  CHECK(residues.size() == 40);
  const std::string remarks = remarks_of(pdb);
  CHECK(remarks.find("DATASET: duplex20-melt") != std::string::npos);
  CHECK(remarks.find("FRAME: 5  STEP: ") != std::string::npos);
  CHECK(remarks.find("MODEL: oxdna2") != std::string::npos);
  CHECK(remarks.find("UNITS: Angstrom") != std::string::npos);
  CHECK(r.err.find(std::to_string(pdb.atoms.size()) + " atoms") != std::string::npos);

  // TOPOLOGY TRAJECTORY gives the same atoms; the format follows the output's name.
  const fs::path cif = tmp.path() / "f5.cif";
  const ProcessResult r2 = run_export(
      tmp, q(kDuplex / "generated.top") + " " + q(kDuplex / "trajectory.dat") + " --frame 5 -o " + q(cif));
  INFO(r2.err);
  REQUIRE(r2.status == 0);
  const auto c = synopset::test::parse_mmcif(slurp(cif));
  const auto& atoms = c.loop("_atom_site.");
  REQUIRE(atoms.rows.size() == pdb.atoms.size());
  const std::size_t x = atoms.column("_atom_site.Cartn_x"), z = atoms.column("_atom_site.Cartn_z");
  for (std::size_t i = 0; i < pdb.atoms.size(); i += 97) {
    CHECK(std::stod(atoms.rows[i][x]) == pdb.atoms[i].x);
    CHECK(std::stod(atoms.rows[i][z]) == pdb.atoms[i].z);
  }
  // Standard output.
  const ProcessResult r3 = run_export(tmp, q(kDuplex) + " --frame 5 --format pdb -o -");
  REQUIRE(r3.status == 0);
  CHECK(r3.out == slurp(out));
}

TEST_CASE("export: --bfactor occupancy and --strands", "[export_command]") {
  TempDir tmp;
  const fs::path out = tmp.path() / "occ.pdb";
  const ProcessResult r = run_export(
      tmp, q(kDuplex) + " --frame 50 --bfactor occupancy --from 0 --to 60 --strands 2 -o " + q(out));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto pdb = synopset::test::parse_pdb(slurp(out));
  CHECK(pdb.ters == 1);
  std::set<double> b;
  for (const auto& a : pdb.atoms) b.insert(a.bfactor);
  CHECK(b.size() >= 2);  // duplex20-melt melts over these frames
  CHECK(remarks_of(pdb).find("B-FACTOR: occupancy") != std::string::npos);
  CHECK(remarks_of(pdb).find("CHAIN=STRAND: A=2") != std::string::npos);
}

TEST_CASE("export: bad arguments give clear errors and write nothing", "[export_command]") {
  TempDir tmp;
  const fs::path out = tmp.path() / "x.pdb";
  const auto fails = [&](const std::string& args, const std::string& says) {
    const ProcessResult r = run_export(tmp, args);
    INFO(args << " -> " << r.err);
    CHECK(r.status != 0);
    CHECK(r.err.find(says) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  };
  const std::string d = q(kDuplex);
  fails(d + " --frame 60 -o " + q(out), "out of range");
  fails(d + " --frame -1 -o " + q(out), "out of range");
  fails(d + " --frame 0 --from 3 -o " + q(out), "--from and --to go with --bfactor occupancy");
  fails(d + " --frame 0 --bfactor occupancy --from 9 --to 3 -o " + q(out), "non-empty range");
  fails(d + " --frame 0 --bfactor occupancy --to 61 -o " + q(out), "non-empty range");
  fails(d + " --frame 0 --strands 3 -o " + q(out), "no strand 3");
  fails(d + " --frame 0 --strands 2-1 -o " + q(out), "reversed");
  fails(d + " --frame 0 --format xyz -o " + q(out), "--format");
  fails(d + " --frame 0 --bfactor rainbow -o " + q(out), "--bfactor");
  fails(d + " --frame 0 -o " + q(tmp.path() / "x.txt"), "--format pdb|cif is needed");
  fails(q(kDuplex / "generated.top") + " --frame 0 -o " + q(out), "not a directory");
  fails(q(tmp.path() / "nowhere") + " --frame 0 -o " + q(out), "not a directory");
}

TEST_CASE("export: 63 strands beyond PDB are refused with use cif and mmCIF writes them", "[export_command]") {
  TempDir tmp;
  const fs::path data = synopset::test::write_many_strands(tmp.path() / "many", 63, 80);
  const fs::path out = tmp.path() / "many.pdb";
  const ProcessResult r = run_export(tmp, q(data) + " --frame 1 -o " + q(out));
  CHECK(r.status == 1);
  CHECK(r.err.find("63 chains") != std::string::npos);
  CHECK(r.err.find("use cif") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  const ProcessResult atoms = run_export(tmp, q(data) + " --frame 1 --strands 1-62 -o " + q(out));
  CHECK(atoms.status == 1);
  CHECK(atoms.err.find("atoms") != std::string::npos);
  CHECK(atoms.err.find("use cif") != std::string::npos);
  const fs::path cif = tmp.path() / "many.cif";
  const ProcessResult ok = run_export(tmp, q(data) + " --frame 1 --format cif -o " + q(cif));
  INFO(ok.err);
  REQUIRE(ok.status == 0);
  const auto c = synopset::test::parse_mmcif(slurp(cif));
  CHECK(c.loop("_struct_asym.").rows.size() == 63);
  CHECK(c.loop("_atom_site.").rows.size() > 99999);
}

TEST_CASE("export the Snodin sample with its .dance design", "[export_command][snodin]") {
  TempDir tmp;
  const fs::path d = synopset::test::shared_data("snodin-plane-37C");
  const fs::path out = tmp.path() / "plane.pdb";
  const ProcessResult r =
      run_export(tmp, q(d / "generated.top") + " " + q(d / "trajectory_sim_10Frame.dat") + " --design " +
                          q(d / "sim_10Frame.dance") + " --frame 9 -o " + q(out));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto pdb = synopset::test::parse_pdb(slurp(out));
  CHECK(pdb.ters == 13);
  std::set<std::pair<char, int>> residues;
  for (const auto& a : pdb.atoms) residues.insert({a.chain, a.seq});
  CHECK(residues.size() == 768);
}
