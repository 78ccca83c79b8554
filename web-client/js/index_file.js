// Index files in the oxDNA analysis tools' `-i` format (issue 22 item 2): the 0-based global indices
// of some nucleotides, separated by blanks (spaces, tabs or line ends), as `oxDNA_analysis_tools`
// reads them (`f.read().split()`). Pure helpers, tested in tests/web/client_units.test.mjs.

/**
 * The indices of an index file's text, sorted, each once. Throws Error naming the line and the token of
 * the first entry that is not an integer in [0, nucleotides).
 */
export function parseIndexFile(text, nucleotides) {
  const out = new Set();
  text.split(/\r?\n/).forEach((line, i) => {
    for (const token of line.split(/\s+/)) {
      if (token === '') continue;
      const v = /^\d+$/.test(token) ? Number(token) : NaN;
      if (!Number.isSafeInteger(v) || v >= nucleotides) {
        throw new Error(`line ${i + 1}: '${token.slice(0, 32)}' is not a nucleotide index (0 to ${nucleotides - 1})`);
      }
      out.add(v);
    }
  });
  return [...out].sort((a, b) => a - b);
}

/** An index file of `indices`: sorted, each once, space-separated, one line. */
export function formatIndexFile(indices) {
  return `${[...new Set(indices)].sort((a, b) => a - b).join(' ')}\n`;
}
