// The PDB and mmCIF writers (pure) on made-up structures: every record parses (strict fixed columns,
// CIF loops), values survive, PDB's limits refuse with "use cif", chain ids.
#include <catch2/catch.hpp>

#include <set>

#include "structure_parsers.hpp"
#include "synopset/structure/writers.hpp"

using namespace synopset;
using namespace synopset::structure;

namespace {

/// `chains` chains of `residues` residues of `atoms` atoms each, at distinct positions.
Structure made_up(std::size_t chains, int residues, int atoms) {
  Structure s;
  const char* names[] = {"P", "OP1", "C1'", "N9", "C5M"};
  for (std::size_t c = 0; c < chains; ++c) {
    s.chains.push_back({chain_id(c), static_cast<int>(c) + 1});
    for (int r = 0; r < residues; ++r) {
      s.residues.push_back(
          {"DG", static_cast<std::uint32_t>(c), r + 1, static_cast<std::int32_t>(s.residues.size())});
      for (int a = 0; a < atoms; ++a) {
        const std::string name = names[a % 5];
        const double k = static_cast<double>(s.atoms.size());
        s.atoms.push_back({name, name[0], static_cast<std::uint32_t>(s.residues.size() - 1),
                           glm::dvec3(0.25 * k - 3.1, -0.5 * k, 100.0 + 0.001 * k), 0.25 * (a % 5)});
      }
    }
  }
  s.provenance = {"tile 'x' \"y\"", 12, 3000000, "oxdna2", kDisplayFrameUnits, "status: 1.00 correct"};
  return s;
}

}  // namespace

TEST_CASE("chain ids are A-Z a-z 0-9 then two characters and never repeat", "[structure]") {
  CHECK(chain_id(0) == "A");
  CHECK(chain_id(25) == "Z");
  CHECK(chain_id(26) == "a");
  CHECK(chain_id(61) == "9");
  CHECK(chain_id(62) == "AA");
  CHECK(chain_id(63) == "AB");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < 5000; ++i) CHECK(seen.insert(chain_id(i)).second);
  CHECK(chain_id(62 + 62 * 62) == "AAA");
}

TEST_CASE("PDB: every record parses and carries the atom's values", "[structure]") {
  const Structure s = made_up(3, 4, 5);
  const test::PdbFile f = test::parse_pdb(write_pdb(s));
  REQUIRE(f.atoms.size() == s.atoms.size());
  CHECK(f.ters == 3);
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    const Atom& a = s.atoms[i];
    const Residue& r = s.residues[a.residue];
    CHECK(f.atoms[i].name == a.name);
    CHECK(f.atoms[i].element == std::string(" ") + a.element);
    CHECK(f.atoms[i].residue == r.name);
    CHECK(std::string(1, f.atoms[i].chain) == s.chains[r.chain].id);
    CHECK(f.atoms[i].seq == r.seq);
    CHECK(f.atoms[i].x == Approx(a.position_A.x).margin(5e-4));
    CHECK(f.atoms[i].y == Approx(a.position_A.y).margin(5e-4));
    CHECK(f.atoms[i].z == Approx(a.position_A.z).margin(5e-4));
    CHECK(f.atoms[i].occupancy == 1.0);
    CHECK(f.atoms[i].bfactor == Approx(a.bfactor).margin(5e-3));
  }
  // Provenance and the chains' strands in the REMARKs.
  std::string remarks;
  for (const auto& r : f.remarks) remarks += r + "\n";
  CHECK(remarks.find("DATASET: tile 'x' \"y\"") != std::string::npos);
  CHECK(remarks.find("FRAME: 12  STEP: 3000000") != std::string::npos);
  CHECK(remarks.find("MODEL: oxdna2") != std::string::npos);
  CHECK(remarks.find("UNITS: Angstrom") != std::string::npos);
  CHECK(remarks.find("B-FACTOR: status") != std::string::npos);
  CHECK(remarks.find("CHAIN=STRAND: A=1 B=2 C=3") != std::string::npos);
}

TEST_CASE("PDB: a long remark wraps within 80 columns", "[structure]") {
  Structure s = made_up(1, 1, 1);
  s.provenance.dataset = std::string(150, 'd') + " and more words that go on";
  const test::PdbFile f = test::parse_pdb(write_pdb(s));  // throws on a line that is not 80 columns
  std::string joined;
  for (const auto& r : f.remarks) joined += r + " ";
  CHECK(joined.find(std::string(150, 'd').substr(0, 60)) != std::string::npos);
  CHECK(joined.find("goes on") == std::string::npos);
  CHECK(joined.find("go on") != std::string::npos);
}

TEST_CASE("PDB: above 99999 atoms and TER records it is refused and says use cif", "[structure]") {
  // 99,998 atoms in one chain (+1 TER) fit exactly; one more atom does not.
  Structure fits = made_up(1, 1, 0);
  fits.atoms.assign(kPdbMaxSerial - 1, Atom{"C1'", 'C', 0, glm::dvec3(1.0), 1.0});
  CHECK_NOTHROW(check_pdb_limits(fits));
  const test::PdbFile f = test::parse_pdb(write_pdb(fits));
  CHECK(f.atoms.size() == kPdbMaxSerial - 1);
  Structure over = fits;
  over.atoms.push_back(over.atoms.back());
  CHECK_THROWS_WITH(write_pdb(over), Catch::Contains("99999") && Catch::Contains("use cif"));
  CHECK_THROWS_AS(write_pdb(over), FormatLimitError);
  // mmCIF takes it.
  const test::CifFile cif = test::parse_mmcif(write_mmcif(over));
  CHECK(cif.loop("_atom_site.").rows.size() == over.atoms.size());
}

TEST_CASE("PDB: more than 62 chains are refused and mmCIF names them with two characters", "[structure]") {
  CHECK_NOTHROW(write_pdb(made_up(62, 1, 1)));
  const Structure s = made_up(63, 1, 2);
  CHECK_THROWS_WITH(write_pdb(s), Catch::Contains("63 chains") && Catch::Contains("use cif"));
  const test::CifFile cif = test::parse_mmcif(write_mmcif(s));
  const auto& atoms = cif.loop("_atom_site.");
  const std::size_t chain = atoms.column("_atom_site.auth_asym_id");
  CHECK(atoms.rows.back()[chain] == "AA");
  CHECK(atoms.rows.front()[chain] == "A");
  CHECK(cif.loop("_struct_asym.").rows.size() == 63);
  CHECK(cif.loop("_struct_asym.").rows.back()[2] == "strand 63");
}

TEST_CASE("PDB: coordinates beyond its 8 columns are refused", "[structure]") {
  Structure s = made_up(1, 1, 2);
  s.atoms[1].position_A.x = -1000.0;
  CHECK_THROWS_WITH(write_pdb(s), Catch::Contains("coordinate") && Catch::Contains("use cif"));
  s.atoms[1].position_A.x = -999.999;
  CHECK(test::parse_pdb(write_pdb(s)).atoms[1].x == -999.999);
  CHECK_NOTHROW(test::parse_mmcif(write_mmcif(s)));
}

TEST_CASE("mmCIF: provenance items and one entity per chain and every atom row", "[structure]") {
  const Structure s = made_up(2, 3, 5);
  const test::CifFile f = test::parse_mmcif(write_mmcif(s));
  CHECK(f.block.find("frame12") != std::string::npos);
  CHECK(f.items.at("_synopset.dataset") == "tile 'x' \"y\"");
  CHECK(f.items.at("_synopset.frame") == "12");
  CHECK(f.items.at("_synopset.step") == "3000000");
  CHECK(f.items.at("_synopset.model") == "oxdna2");
  CHECK(f.items.at("_synopset.units") == kDisplayFrameUnits);
  CHECK(f.items.at("_synopset.b_iso") == "status: 1.00 correct");
  CHECK(f.loop("_entity.").rows.size() == 2);
  const auto& atoms = f.loop("_atom_site.");
  REQUIRE(atoms.rows.size() == s.atoms.size());
  const auto col = [&](const char* tag) { return atoms.column(std::string("_atom_site.") + tag); };
  for (std::size_t i = 0; i < s.atoms.size(); ++i) {
    const auto& row = atoms.rows[i];
    const Atom& a = s.atoms[i];
    const Residue& r = s.residues[a.residue];
    CHECK(row[col("group_PDB")] == "ATOM");
    CHECK(row[col("id")] == std::to_string(i + 1));
    CHECK(row[col("type_symbol")] == std::string(1, a.element));
    CHECK(row[col("label_atom_id")] == a.name);  // C1' arrives whole, unquoted
    CHECK(row[col("auth_atom_id")] == a.name);
    CHECK(row[col("label_comp_id")] == r.name);
    CHECK(row[col("label_asym_id")] == s.chains[r.chain].id);
    CHECK(row[col("label_seq_id")] == std::to_string(r.seq));
    CHECK(std::stod(row[col("Cartn_x")]) == Approx(a.position_A.x).margin(5e-4));
    CHECK(std::stod(row[col("Cartn_y")]) == Approx(a.position_A.y).margin(5e-4));
    CHECK(std::stod(row[col("Cartn_z")]) == Approx(a.position_A.z).margin(5e-4));
    CHECK(std::stod(row[col("B_iso_or_equiv")]) == Approx(a.bfactor).margin(5e-3));
  }
}

TEST_CASE("formats by name", "[structure]") {
  CHECK(parse_format("pdb") == Format::pdb);
  CHECK(parse_format("cif") == Format::cif);
  CHECK(parse_format("mmcif") == Format::cif);
  CHECK_FALSE(parse_format("PDB"));
  CHECK_FALSE(parse_format(""));
  CHECK(std::string(to_string(Format::cif)) == "cif");
}
