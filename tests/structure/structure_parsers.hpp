#pragma once
// Independent readers of the files the structure writers make, for the tests: a strict PDB fixed-column
// parser (format 3.3: every column of ATOM and TER checked) and an mmCIF tokenizer with loops. Each
// throws std::runtime_error("line N: ...") at the first thing it does not accept.
#include <cctype>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace synopset::test {

struct PdbAtom {
  long serial = 0;
  std::string name, residue, element;
  char chain = ' ';
  int seq = 0;
  double x = 0, y = 0, z = 0, occupancy = 0, bfactor = 0;
};

struct PdbFile {
  std::vector<std::string> remarks;  ///< REMARK 999 texts, trailing spaces removed
  std::vector<PdbAtom> atoms;
  std::size_t ters = 0;
};

namespace pdb_detail {

inline std::runtime_error bad(std::size_t line, const std::string& why) {
  return std::runtime_error("line " + std::to_string(line) + ": " + why);
}

/// Columns [first, last] (1-based, inclusive) of `l`.
inline std::string cols(const std::string& l, std::size_t first, std::size_t last) {
  return l.substr(first - 1, last - first + 1);
}

inline void blank(const std::string& l, std::size_t first, std::size_t last, std::size_t n) {
  for (char c : cols(l, first, last))
    if (c != ' ')
      throw bad(n, "columns " + std::to_string(first) + "-" + std::to_string(last) + " must be blank");
}

/// A right-justified integer filling columns [first, last].
inline long integer(const std::string& l, std::size_t first, std::size_t last, std::size_t n) {
  const std::string f = cols(l, first, last);
  std::size_t i = f.find_first_not_of(' ');
  if (i == std::string::npos) throw bad(n, "empty integer field");
  char* end = nullptr;
  const long v = std::strtol(f.c_str() + i, &end, 10);
  if (*end != '\0' || end == f.c_str() + i) throw bad(n, "not an integer: '" + f + "'");
  return v;
}

/// A right-justified fixed-point number with exactly `decimals` decimals in [first, last].
inline double fixed(const std::string& l, std::size_t first, std::size_t last, int decimals, std::size_t n) {
  const std::string f = cols(l, first, last);
  const std::size_t i = f.find_first_not_of(' ');
  const std::size_t dot = f.find('.');
  if (i == std::string::npos || dot == std::string::npos || f.size() - dot - 1 != std::size_t(decimals))
    throw bad(n, "not a number with " + std::to_string(decimals) + " decimals: '" + f + "'");
  char* end = nullptr;
  const double v = std::strtod(f.c_str() + i, &end);
  if (*end != '\0') throw bad(n, "not a number: '" + f + "'");
  return v;
}

inline PdbAtom atom(const std::string& l, std::size_t n) {
  PdbAtom a;
  a.serial = integer(l, 7, 11, n);
  blank(l, 12, 12, n);
  a.name = cols(l, 13, 16);
  blank(l, 17, 17, n);  // altLoc
  a.residue = cols(l, 18, 20);
  blank(l, 21, 21, n);
  a.chain = l[21];
  if (!std::isalnum(static_cast<unsigned char>(a.chain))) throw bad(n, "chain id must be alphanumeric");
  a.seq = static_cast<int>(integer(l, 23, 26, n));
  blank(l, 27, 30, n);  // iCode and three spaces
  a.x = fixed(l, 31, 38, 3, n);
  a.y = fixed(l, 39, 46, 3, n);
  a.z = fixed(l, 47, 54, 3, n);
  a.occupancy = fixed(l, 55, 60, 2, n);
  a.bfactor = fixed(l, 61, 66, 2, n);
  blank(l, 67, 76, n);
  a.element = cols(l, 77, 78);
  blank(l, 79, 80, n);
  // Columns 13-16: one-letter elements leave column 13 blank and start the name with the element.
  if (a.element[0] != ' ' || !std::isupper(static_cast<unsigned char>(a.element[1])))
    throw bad(n, "element must be one right-justified capital letter");
  if (a.name[0] == ' ' ? a.name[1] != a.element[1] : a.name[0] != a.element[1])
    throw bad(n, "atom name '" + a.name + "' does not start with its element in the right column");
  while (!a.name.empty() && a.name.back() == ' ') a.name.pop_back();
  a.name.erase(0, a.name.find_first_not_of(' '));
  a.residue.erase(0, a.residue.find_first_not_of(' '));
  return a;
}

}  // namespace pdb_detail

/// Parses `text` strictly: lines of 80 columns; REMARK 999 lines, then ATOM records with serial numbers
/// 1, 2, ... (TER records take the next number, after the last atom of a chain, and repeat its residue),
/// then END as the last line.
inline PdbFile parse_pdb(const std::string& text) {
  using namespace pdb_detail;
  PdbFile f;
  std::size_t n = 0, at = 0;
  long next_serial = 1;
  bool ended = false;
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) throw bad(n + 1, "no newline at the end");
    const std::string l = text.substr(at, nl - at);
    at = nl + 1;
    ++n;
    if (ended) throw bad(n, "a record after END");
    if (l.size() != 80) throw bad(n, "is " + std::to_string(l.size()) + " columns, not 80");
    const std::string record = cols(l, 1, 6);
    if (record == "REMARK") {
      if (!f.atoms.empty()) throw bad(n, "REMARK after the atoms");
      if (cols(l, 7, 11) != " 999 ") throw bad(n, "expected REMARK 999");
      std::string r = cols(l, 12, 80);
      while (!r.empty() && r.back() == ' ') r.pop_back();
      f.remarks.push_back(r);
    } else if (record == "ATOM  ") {
      PdbAtom a = atom(l, n);
      if (a.serial != next_serial++) throw bad(n, "serial numbers must count up from 1");
      f.atoms.push_back(a);
    } else if (record == "TER   ") {
      if (f.atoms.empty()) throw bad(n, "TER before any atom");
      if (integer(l, 7, 11, n) != next_serial++) throw bad(n, "TER must take the next serial number");
      blank(l, 12, 17, n);
      const PdbAtom& last = f.atoms.back();
      if (cols(l, 18, 20) != std::string(3 - last.residue.size(), ' ') + last.residue ||
          l[21] != last.chain || integer(l, 23, 26, n) != last.seq)
        throw bad(n, "TER must repeat the last atom's residue");
      blank(l, 27, 80, n);
      ++f.ters;
    } else if (record == "END   ") {
      blank(l, 7, 80, n);
      ended = true;
    } else {
      throw bad(n, "unexpected record '" + record + "'");
    }
  }
  if (!ended) throw bad(n, "no END record");
  return f;
}

/// One loop of an mmCIF data block.
struct CifLoop {
  std::vector<std::string> tags;
  std::vector<std::vector<std::string>> rows;
  /// Index of a tag; throws when absent.
  std::size_t column(const std::string& tag) const {
    for (std::size_t i = 0; i < tags.size(); ++i)
      if (tags[i] == tag) return i;
    throw std::runtime_error("no column " + tag);
  }
};

struct CifFile {
  std::string block;                         ///< the name after data_
  std::map<std::string, std::string> items;  ///< tag -> value outside loops
  std::vector<CifLoop> loops;
  /// The loop whose first tag starts with `category` ("_atom_site."); throws when absent.
  const CifLoop& loop(const std::string& category) const {
    for (const auto& l : loops)
      if (!l.tags.empty() && l.tags[0].rfind(category, 0) == 0) return l;
    throw std::runtime_error("no loop " + category);
  }
};

namespace cif_detail {

struct Token {
  std::string text;
  bool quoted = false;
  std::size_t line = 0;
};

/// CIF 1.1 tokens: whitespace-separated words, '...' and "..." strings (closed by the quote followed
/// by whitespace), ;-text fields at the start of a line, # comments.
inline std::vector<Token> tokens(const std::string& text) {
  std::vector<Token> out;
  std::size_t i = 0, line = 1;
  const auto blank = [&](std::size_t k) { return k >= text.size() || std::isspace((unsigned char)text[k]); };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace((unsigned char)c)) {
      ++i;
    } else if (c == '#') {
      i = text.find('\n', i);
      if (i == std::string::npos) i = text.size();
    } else if (c == ';' && (i == 0 || text[i - 1] == '\n')) {
      const std::size_t end = text.find("\n;", i);
      if (end == std::string::npos)
        throw std::runtime_error("line " + std::to_string(line) + ": open text field");
      out.push_back({text.substr(i + 1, end - i - 1), true, line});
      for (std::size_t k = i; k < end + 2; ++k) line += text[k] == '\n';
      i = end + 2;
    } else if (c == '\'' || c == '"') {
      std::size_t k = i + 1;
      while (k < text.size() && !(text[k] == c && blank(k + 1))) {
        if (text[k] == '\n') throw std::runtime_error("line " + std::to_string(line) + ": open quote");
        ++k;
      }
      if (k >= text.size()) throw std::runtime_error("line " + std::to_string(line) + ": open quote");
      out.push_back({text.substr(i + 1, k - i - 1), true, line});
      i = k + 1;
    } else {
      std::size_t k = i;
      while (!blank(k)) ++k;
      out.push_back({text.substr(i, k - i), false, line});
      i = k;
    }
  }
  return out;
}

inline bool starts(const Token& t, const char* word) {
  return !t.quoted && t.text.rfind(word, 0) == 0;
}

}  // namespace cif_detail

/// Parses one data block: `data_NAME`, then items (`_tag value`) and loops (`loop_`, tags, values: a
/// whole number of rows). Anything else throws.
inline CifFile parse_mmcif(const std::string& text) {
  using namespace cif_detail;
  const auto t = tokens(text);
  CifFile f;
  if (t.empty() || !starts(t[0], "data_")) throw std::runtime_error("line 1: expected data_");
  f.block = t[0].text.substr(5);
  const auto fail = [&](std::size_t k, const std::string& why) {
    return std::runtime_error("line " + std::to_string(t[k].line) + ": " + why);
  };
  std::size_t k = 1;
  while (k < t.size()) {
    if (starts(t[k], "loop_")) {
      CifLoop loop;
      for (++k; k < t.size() && starts(t[k], "_"); ++k) loop.tags.push_back(t[k].text);
      if (loop.tags.empty()) throw fail(k - 1, "loop_ without tags");
      std::vector<std::string> values;
      for (; k < t.size() && !starts(t[k], "_") && !starts(t[k], "loop_") && !starts(t[k], "data_"); ++k)
        values.push_back(t[k].text);
      if (values.size() % loop.tags.size() != 0) throw fail(k - 1, "a loop row is incomplete");
      for (std::size_t v = 0; v < values.size(); v += loop.tags.size())
        loop.rows.emplace_back(values.begin() + std::ptrdiff_t(v),
                               values.begin() + std::ptrdiff_t(v + loop.tags.size()));
      f.loops.push_back(std::move(loop));
    } else if (starts(t[k], "_")) {
      if (k + 1 >= t.size() || starts(t[k + 1], "_") || starts(t[k + 1], "loop_"))
        throw fail(k, "an item without a value");
      if (!f.items.emplace(t[k].text, t[k + 1].text).second) throw fail(k, "item " + t[k].text + " twice");
      k += 2;
    } else {
      throw fail(k, "unexpected '" + t[k].text + "'");
    }
  }
  return f;
}

}  // namespace synopset::test
