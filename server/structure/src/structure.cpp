#include "synopset/structure/structure.hpp"

#include "synopset/structure/writers.hpp"

#include <algorithm>

namespace synopset::structure {

std::string chain_id(std::size_t index) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  constexpr std::size_t k = sizeof(kAlphabet) - 1;
  // Bijective base 62: A..9, then AA..99, then AAA..., so no id repeats and none is empty.
  std::string id;
  std::size_t n = index + 1;
  while (n > 0) {
    --n;
    id.push_back(kAlphabet[n % k]);
    n /= k;
  }
  std::reverse(id.begin(), id.end());
  return id;
}

std::optional<Format> parse_format(std::string_view text) {
  if (text == "pdb") return Format::pdb;
  if (text == "cif" || text == "mmcif") return Format::cif;
  return std::nullopt;
}

const char* to_string(Format format) {
  return format == Format::pdb ? "pdb" : "cif";
}

std::string write_structure(const Structure& s, Format format) {
  return format == Format::pdb ? write_pdb(s) : write_mmcif(s);
}

}  // namespace synopset::structure
