#include "synopset/trajectory/topology.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "synopset/trajectory/parse_error.hpp"
#include "synopset/trajectory/text_lines.hpp"

namespace synopset::trajectory {
namespace {

int base_code(char c) {
  switch (std::toupper(static_cast<unsigned char>(c))) {
    case 'A':
      return kBaseA;
    case 'G':
      return kBaseG;
    case 'C':
      return kBaseC;
    case 'T':
      return kBaseT;
    case 'U':
      return kBaseT;
    default:
      return -1000;
  }
}

bool parse_int(std::string_view s, long long& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

void add_nucleotide(Topology& t, int type, char letter, std::int32_t strand, std::int32_t n3,
                    std::int32_t n5) {
  t.base_type.push_back(type);
  t.base_letter.push_back(letter);
  t.strand_of.push_back(strand);
  t.n3.push_back(n3);
  t.n5.push_back(n5);
}

struct Header {
  long long n = 0, s = 0;
  bool new_format = false;
};

Header parse_header(const LineReader::Line& line, const std::string& file) {
  auto fields = split_fields(line.text);
  Header h;
  if (fields.size() < 2 || fields.size() > 3 || !parse_int(fields[0], h.n) || !parse_int(fields[1], h.s) ||
      (fields.size() == 3 && fields[2] != "5->3"))
    throw ParseError(file, line.number, "expected a topology header 'N S' or 'N S 5->3'");
  if (h.n <= 0 || h.s <= 0 || h.s > h.n)
    throw ParseError(
        file, line.number,
        "header says " + std::to_string(h.n) + " nucleotides in " + std::to_string(h.s) + " strands");
  h.new_format = fields.size() == 3;
  return h;
}

// `color=` value: "#rrggbb" or a decimal integer 0..0xFFFFFF (oxView writes colours as integers).
std::uint32_t parse_colour(std::string_view v, const LineReader::Line& line, const std::string& file) {
  long long out = -1;
  if (v.size() == 7 && v.front() == '#') {
    auto [p, ec] = std::from_chars(v.data() + 1, v.data() + v.size(), out, 16);
    if (ec != std::errc() || p != v.data() + v.size()) out = -1;
  } else if (!parse_int(v, out)) {
    out = -1;
  }
  if (out < 0 || out > 0xffffff)
    throw ParseError(file, line.number,
                     "color must be #rrggbb or an integer 0..16777215, got '" + std::string(v) + "'");
  return static_cast<std::uint32_t>(out);
}

// New format: one strand per line, sequence 5'->3' then key=value tokens.
void parse_new_strand(Topology& t, const LineReader::Line& line, const std::string& file) {
  auto fields = split_fields(line.text);
  const auto strand = static_cast<std::int32_t>(t.strands.size());
  Strand st;
  st.id = strand + 1;
  st.line = line.number;
  for (std::size_t f = 1; f < fields.size(); ++f) {
    auto eq = fields[f].find('=');
    if (eq == std::string_view::npos)
      throw ParseError(file, line.number, "expected key=value, got '" + std::string(fields[f]) + "'");
    std::string key = lower(fields[f].substr(0, eq)), value = lower(fields[f].substr(eq + 1));
    if (key == "circular") {
      if (value != "true" && value != "false")
        throw ParseError(file, line.number, "circular must be true or false");
      st.circular = value == "true";
    } else if (key == "type") {
      if (value != "dna" && value != "rna") throw ParseError(file, line.number, "type must be DNA or RNA");
      st.rna = value == "rna";
    } else if (key == "color") {
      st.colour = parse_colour(value, line, file);
    }  // other keys (oxDNA allows more) are ignored
  }
  const std::string_view seq = fields.empty() ? std::string_view{} : fields[0];
  const auto first = static_cast<std::int32_t>(t.size());
  for (std::size_t i = 0; i < seq.size(); ++i) {
    int type = base_code(seq[i]);
    char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(seq[i])));
    if (seq[i] == '(') {
      auto close = seq.find(')', i);
      long long v = 0;
      if (close == std::string_view::npos || !parse_int(seq.substr(i + 1, close - i - 1), v))
        throw ParseError(file, line.number, "custom base must be an integer in parentheses, e.g. (-10)");
      type = static_cast<int>(v);
      letter = '?';
      i = close;
    } else if (type < -100) {
      throw ParseError(file, line.number, std::string("unknown base '") + seq[i] + "'");
    }
    add_nucleotide(t, type, letter, strand, -1, -1);
  }
  const auto last = static_cast<std::int32_t>(t.size()) - 1;
  if (last < first) throw ParseError(file, line.number, "empty strand sequence");
  for (std::int32_t i = first; i <= last; ++i) {  // rows run 5'->3': the 3' neighbour is the next row
    t.n3[i] = i < last ? i + 1 : (st.circular ? first : -1);
    t.n5[i] = i > first ? i - 1 : (st.circular ? last : -1);
    st.nucleotides.push_back(i);
  }
  t.strands.push_back(std::move(st));
}

// Classic format: `strand base n3 n5`, strand 1-based (at most the header's S), neighbours 0-based or -1.
void parse_classic_row(Topology& t, const LineReader::Line& line, const std::string& file, long long n,
                       long long strands) {
  auto fields = split_fields(line.text);
  long long strand = 0, n3 = 0, n5 = 0;
  if (fields.size() != 4 || !parse_int(fields[0], strand) || !parse_int(fields[2], n3) ||
      !parse_int(fields[3], n5))
    throw ParseError(file, line.number, "expected 'strand base n3 n5', got '" + std::string(line.text) + "'");
  if (strand < 1 || strand > strands)  // checked before the strand list grows to the id
    throw ParseError(file, line.number,
                     "strand id " + std::to_string(strand) + " outside [1, " + std::to_string(strands) +
                         "] (the header announces " + std::to_string(strands) + " strands)");
  if (n3 < -1 || n3 >= n || n5 < -1 || n5 >= n)
    throw ParseError(file, line.number, "neighbour index out of range [-1, " + std::to_string(n - 1) + "]");
  long long custom = 0;
  int type = fields[1].size() == 1 ? base_code(fields[1][0]) : -1000;
  char letter = type < -100 ? '?' : static_cast<char>(std::toupper(static_cast<unsigned char>(fields[1][0])));
  if (type < -100) {
    if (!parse_int(fields[1], custom))
      throw ParseError(file, line.number, "unknown base '" + std::string(fields[1]) + "'");
    type = static_cast<int>(custom);
  }
  while (t.strands.size() < static_cast<std::size_t>(strand)) {
    Strand st;
    st.id = static_cast<int>(t.strands.size()) + 1;
    t.strands.push_back(std::move(st));
  }
  const auto idx = static_cast<std::int32_t>(t.size());
  add_nucleotide(t, type, letter, static_cast<std::int32_t>(strand - 1), static_cast<std::int32_t>(n3),
                 static_cast<std::int32_t>(n5));
  t.strands[strand - 1].nucleotides.push_back(idx);
}

// Walks each strand from its 5' end along n3 links; checks the links form one chain (or ring).
void order_strands(Topology& t, const std::string& file) {
  for (auto& st : t.strands) {
    if (st.nucleotides.empty())
      throw ParseError(file, 0, "strand " + std::to_string(st.id) + " has no nucleotides");
    std::int32_t start = -1;
    for (auto i : st.nucleotides)
      if (t.n5[i] < 0) start = i;
    st.circular = st.circular || start < 0;
    if (start < 0)
      start = st.nucleotides.back();  // a ring: classic rows run 3'->5', so begin at the last row
    std::int32_t cur = start;
    for (std::size_t k = 0; k < st.nucleotides.size(); ++k) {
      if (cur < 0 || t.strand_of[cur] != st.id - 1)
        throw ParseError(file, static_cast<std::size_t>(start) + 2,
                         "strand " + std::to_string(st.id) + ": 3' links do not form a chain");
      st.five_to_three.push_back(cur);
      cur = t.n3[cur];
    }
    if (cur != (st.circular ? start : -1))
      throw ParseError(file, static_cast<std::size_t>(start) + 2,
                       "strand " + std::to_string(st.id) + ": 3' links do not form a single chain");
  }
}

}  // namespace

std::string Topology::sequence_5to3(std::size_t s) const {
  std::string out;
  for (auto i : strands.at(s).five_to_three) out += base_letter[i];
  return out;
}

Topology parse_topology(std::string_view text, const std::string& file) {
  LineReader lines(text);
  LineReader::Line line;
  if (!lines.next_nonblank(line)) throw ParseError(file, 1, "empty topology file");
  const Header h = parse_header(line, file);
  Topology t;
  t.new_format = h.new_format;
  const std::size_t rows = h.new_format ? static_cast<std::size_t>(h.s) : static_cast<std::size_t>(h.n);
  std::size_t got = 0;
  for (; got < rows && lines.next_nonblank(line); ++got) {
    if (h.new_format)
      parse_new_strand(t, line, file);
    else
      parse_classic_row(t, line, file, h.n, h.s);
  }
  if (lines.next_nonblank(line)) throw ParseError(file, line.number, "more lines than the header announces");
  if (got < rows)
    throw ParseError(file, lines.line_number(),
                     "header announces " + std::to_string(rows) +
                         (h.new_format ? " strands" : " nucleotides") + ", file has " + std::to_string(got));
  if (t.size() != static_cast<std::size_t>(h.n) || t.strands.size() != static_cast<std::size_t>(h.s))
    throw ParseError(file, 1,
                     "header announces " + std::to_string(h.n) + " nucleotides in " + std::to_string(h.s) +
                         " strands, file has " + std::to_string(t.size()) + " in " +
                         std::to_string(t.strands.size()));
  order_strands(t, file);
  t.index_in_strand.assign(t.size(), 0);
  for (auto& st : t.strands)
    for (std::size_t k = 0; k < st.nucleotides.size(); ++k)
      t.index_in_strand[st.nucleotides[k]] = static_cast<std::int32_t>(k);
  return t;
}

Topology read_topology(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path.string(), 0, "cannot open topology file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_topology(ss.str(), path.string());
}

}  // namespace synopset::trajectory
