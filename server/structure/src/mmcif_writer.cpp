// mmCIF (PDBx) text: one data block, provenance items, the chains' entities and the _atom_site loop.
#include <cctype>
#include <cstdio>
#include <string>

#include "synopset/structure/writers.hpp"

namespace synopset::structure {
namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool needs_quotes(const std::string& v) {
  if (v.empty() || v == "." || v == "?") return true;
  const char c = v.front();
  if (c == '_' || c == '#' || c == '$' || c == '\'' || c == '"' || c == '[' || c == ']' || c == ';')
    return true;
  for (const char* word : {"data_", "save_", "loop_", "stop_", "global_"})
    if (v.size() >= std::char_traits<char>::length(word)) {
      bool same = true;
      for (std::size_t i = 0; word[i]; ++i) same = same && std::tolower(v[i]) == word[i];
      if (same) return true;
    }
  for (char ch : v)
    if (is_blank(ch) || ch == '\'' || ch == '"') return true;
  return false;
}

/// A CIF value: bare when it can be, else quoted with a quote it does not contain, else a text field.
std::string cif_value(const std::string& v) {
  if (!needs_quotes(v)) return v;
  if (v.find('\n') == std::string::npos) {
    if (v.find('\'') == std::string::npos) return "'" + v + "'";
    if (v.find('"') == std::string::npos) return "\"" + v + "\"";
  }
  return "\n;" + v + "\n;\n";
}

/// A data block name: the dataset and frame, with anything but [A-Za-z0-9._-] replaced by '_'.
std::string block_name(const Provenance& p) {
  std::string name = "synopset_" + p.dataset + "_frame" + std::to_string(p.frame);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  return name;
}

/// `text` with line breaks as spaces (it goes into a comment line).
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

void put_provenance(std::string& out, const Provenance& p) {
  out += "# SynopSet: the level-7 atoms of an oxDNA frame\n";
  out += one_line("# dataset " + p.dataset + ", frame " + std::to_string(p.frame) + ", step " +
                  std::to_string(p.step) + ", model " + p.model) +
         "\n";
  out += one_line("# units: " + p.units) + "\n";
  out += one_line("# B-factor: " + p.bfactor) + "\n#\n";
  out += "_synopset.dataset " + cif_value(p.dataset) + "\n";
  out += "_synopset.frame " + std::to_string(p.frame) + "\n";
  out += "_synopset.step " + std::to_string(p.step) + "\n";
  out += "_synopset.model " + cif_value(p.model) + "\n";
  out += "_synopset.units " + cif_value(p.units) + "\n";
  out += "_synopset.b_iso " + cif_value(p.bfactor) + "\n#\n";
}

void put_chains(std::string& out, const Structure& s) {
  out += "loop_\n_entity.id\n_entity.type\n_entity.details\n";
  for (std::size_t c = 0; c < s.chains.size(); ++c)
    out += std::to_string(c + 1) + " polymer 'strand " + std::to_string(s.chains[c].strand) + "'\n";
  out += "#\nloop_\n_struct_asym.id\n_struct_asym.entity_id\n_struct_asym.details\n";
  for (std::size_t c = 0; c < s.chains.size(); ++c)
    out += s.chains[c].id + " " + std::to_string(c + 1) + " 'strand " + std::to_string(s.chains[c].strand) +
           "'\n";
  out += "#\n";
}

constexpr const char* kAtomSiteItems[] = {"group_PDB",      "id",
                                          "type_symbol",    "label_atom_id",
                                          "label_alt_id",   "label_comp_id",
                                          "label_asym_id",  "label_entity_id",
                                          "label_seq_id",   "pdbx_PDB_ins_code",
                                          "Cartn_x",        "Cartn_y",
                                          "Cartn_z",        "occupancy",
                                          "B_iso_or_equiv", "auth_seq_id",
                                          "auth_comp_id",   "auth_asym_id",
                                          "auth_atom_id",   "pdbx_PDB_model_num"};

void put_atoms(std::string& out, const Structure& s) {
  out += "loop_\n";
  for (const char* item : kAtomSiteItems) out += std::string("_atom_site.") + item + "\n";
  char xyz[96];
  for (std::size_t a = 0; a < s.atoms.size(); ++a) {
    const Atom& atom = s.atoms[a];
    const Residue& res = s.residues[atom.residue];
    const std::string& chain = s.chains[res.chain].id;
    const std::string name = cif_value(atom.name), seq = std::to_string(res.seq);
    std::snprintf(xyz, sizeof xyz, "%.3f %.3f %.3f 1.00 %.2f", atom.position_A.x, atom.position_A.y,
                  atom.position_A.z, atom.bfactor);
    out += "ATOM " + std::to_string(a + 1) + " " + atom.element + " " + name + " . " + res.name + " " +
           chain + " " + std::to_string(res.chain + 1) + " " + seq + " ? " + xyz + " " + seq + " " +
           res.name + " " + chain + " " + name + " 1\n";
  }
  out += "#\n";
}

}  // namespace

std::string write_mmcif(const Structure& s) {
  std::string out;
  out.reserve(96 * s.atoms.size() + 4096);
  out += "data_" + block_name(s.provenance) + "\n#\n";
  put_provenance(out, s.provenance);
  put_chains(out, s);
  put_atoms(out, s);
  return out;
}

}  // namespace synopset::structure
