// Picking (issue 22): a click on the view asks the server what the image shows there (`pick`); its
// answer (`picked`) is shown beside the pointer. Pure helpers, tested in tests/web/client_units.test.mjs.

/**
 * The image pixel under a point of the canvas (canvas pixels), the image being drawn fitted into the
 * canvas, aspect kept and centred (View.paint_); null outside the image.
 */
export function imagePixel(canvasX, canvasY, canvasW, canvasH, imageW, imageH) {
  const s = Math.min(canvasW / imageW, canvasH / imageH);
  const x = (canvasX - (canvasW - imageW * s) / 2) / s;
  const y = (canvasY - (canvasH - imageH * s) / 2) / s;
  if (!(x >= 0 && y >= 0 && x < imageW && y < imageH)) return null;
  return { x, y };
}

const STATUS_TEXT = {
  correct: 'correct',
  incorrect: 'incorrect',
  unbonded: 'unbonded',
  single: 'single (no design partner)',
  single_bonded: 'bonded without a design partner',
};

/**
 * What a `picked` message says, as lines for people: frame numbers are 1-based, nucleotide indices are
 * the 0-based indices of the files and REST (shown as "#i"). Null when nothing is drawn there.
 */
export function pickedLines(m) {
  const frame = `frame ${m.frame + 1}`;
  if (m.nucleotide === null) {
    // The Progress Bar has no nucleotide order: only its part's status.
    return m.status ? [`${STATUS_TEXT[m.status]} part of the bar · ${frame}`] : null;
  }
  const lines = [
    `strand ${m.strand} · ${m.base} · ${m.from_5p + 1}${ordinal(m.from_5p + 1)} from 5′ (nucleotide #${m.nucleotide})`,
    `${STATUS_TEXT[m.status] ?? m.status} · ${frame}`,
  ];
  lines.push(m.partner === null ? 'no hydrogen bond'
    : `paired with #${m.partner}, E_HB ${m.e_hb.toFixed(3)}`);
  lines.push(m.design_partner === null ? 'no design partner' : `design partner #${m.design_partner}`);
  return lines;
}

function ordinal(n) {
  const tens = n % 100;
  if (tens >= 11 && tens <= 13) return 'th';
  return ['th', 'st', 'nd', 'rd'][n % 10] ?? 'th';
}

/** A click: the pointer went down and up within this many CSS pixels and milliseconds. */
export const CLICK_SLOP_PX = 4;
export const CLICK_MAX_MS = 400;
