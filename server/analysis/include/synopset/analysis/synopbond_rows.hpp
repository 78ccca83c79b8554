#pragma once
// The rows of the SynopBond table as text: the one writer of `synopset bonds` (CSV, JSON) and of REST
// `synopbond` with stride 1 (SPEC §5), so both print the same rows.
#include <cstddef>
#include <ostream>

#include "synopset/analysis/synopbond_table.hpp"

namespace synopset::analysis {

/// CSV of frames [from, to) (`to` clipped to the table): header `frame,step,s1,...,sS`, then one line
/// `frame,step,bonded...` per computed frame (frames not computed yet are left out).
void write_synopbond_csv(const SynopBondTable& table, std::size_t from, std::size_t to, std::ostream& out);

/// The same rows as a JSON array, one object per line: `[{"frame","step","bonded":[...],"correct":[...],
/// "incorrect":[...]}, ...]` (incorrect = bonded - correct, per strand). Streamed (a run can have 10^6
/// frames); numbers only, so callers add the rest of the document.
void write_synopbond_json_rows(const SynopBondTable& table, std::size_t from, std::size_t to,
                               std::ostream& out);

}  // namespace synopset::analysis
