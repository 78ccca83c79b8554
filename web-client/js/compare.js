// The comparison page (?compare=A,B[&clock=fraction]): the runs' SynopBond figures stacked on one clock
// (GET /api/compare), then per run after the first a difference lane per strand (its bonded fraction
// minus the first run's, on diffColor's diverging scale), with each run's 25/50/75 % milestones and its
// events marked, and one cursor across all of them that names each run's frames under it. Above the
// figure, one live view per run in lockstep (lockstep.js); the cursor shows the master's clock (a hover
// previews another bucket), and a click or drag on the figure seeks the comparison there.
import { CURSOR, diffColor, plotBackground, rampColor } from './synopbond.js';
import { Lockstep, compareName, masterBucket, seekFrame } from './lockstep.js';
import { applyLimits } from './protocol.js';

/** Width of the row labels left of the plot, CSS pixels. */
export const COMPARE_GUTTER_CSS = 150;
const HEAD_CSS = 16; // the milestone strip above each run's lanes
const MAX_ROW_CSS = 14;
const RETRY_MS = 1000;

/** The figure's rows top to bottom: each run's milestone strip and strands, then the difference lanes. */
export function compareRows(answer) {
  const strands = answer.runs[0].strand_lengths.length;
  const rows = [];
  answer.runs.forEach((run, r) => {
    rows.push({ kind: 'milestones', run: r, label: `${run.dataset} · ${run.direction}` });
    for (let s = 0; s < strands; ++s) rows.push({ kind: 'bonded', run: r, strand: s, label: `strand ${s + 1}` });
  });
  answer.runs.slice(1).forEach((run, i) => {
    rows.push({ kind: 'head', run: i + 1, label: `${run.dataset} − ${answer.runs[0].dataset}` });
    for (let s = 0; s < strands; ++s) rows.push({ kind: 'diff', run: i + 1, strand: s, label: `Δ strand ${s + 1}` });
  });
  return rows;
}

/** The CSS colour of `row` in bucket k, or null where the run has no frame in it (or the row has no cells). */
export function cellColor(answer, row, k, palette = 'default') {
  const b = answer.buckets[k];
  if (row.kind === 'bonded') return b.bonded[row.run] === null ? null : rampColor(b.bonded[row.run][row.strand], palette);
  if (row.kind === 'diff') return b.diff[row.run - 1] === null ? null : diffColor(b.diff[row.run - 1][row.strand], palette);
  return null;
}

/** Where a run's milestone step lies along the comparison's clock, 0 (clock_from) .. 1 (clock_to). */
export function milestoneX(answer, r, step) {
  const run = answer.runs[r];
  const span = run.last_step - run.first_step;
  const c = answer.clock === 'fraction' ? (span === 0 ? 0 : (step - run.first_step) / span) : step;
  return (c - answer.clock_from) / (answer.clock_to - answer.clock_from || 1);
}

/** The bucket whose frames of run `r` include `frame`, or -1 (a frame outside the clock's span). */
export function eventBucket(answer, r, frame) {
  return answer.buckets.findIndex((b) => b.frames[r] !== null && b.frames[r][0] <= frame && frame < b.frames[r][1]);
}

const EVENT_FILL = '#f5a524'; // as the one-run figure's event marks (synopbond.js)

/** Each run's events as marks on its milestone strip: [{x, y, text}] per run. */
function drawEvents(ctx, answer, events, layout) {
  const marks = [];
  answer.runs.forEach((run, r) => {
    const top = layout.tops[layout.rows.findIndex((row) => row.kind === 'milestones' && row.run === r)];
    marks.push([]);
    for (const e of events[r] ?? []) {
      const k = eventBucket(answer, r, e.frame);
      if (k < 0) continue;
      const x = Math.round((layout.colX(k) + layout.colX(k + 1)) / 2), y = top + HEAD_CSS / 2;
      ctx.fillStyle = EVENT_FILL;
      ctx.beginPath();
      ctx.moveTo(x, y - 4);
      ctx.lineTo(x + 4, y);
      ctx.lineTo(x, y + 4);
      ctx.lineTo(x - 4, y);
      ctx.closePath();
      ctx.fill();
      marks[r].push({ x, y, text: e.text });
    }
  });
  return marks;
}

/** Draws the comparison into `canvas` (CSS width `width`), sizing its height to the rows. */
function draw(canvas, answer, palette) {
  const rows = compareRows(answer);
  const rowH = Math.max(3, Math.min(MAX_ROW_CSS, Math.floor(480 / rows.length)));
  const tops = [];
  let y = 0;
  for (const row of rows) tops.push(y), (y += row.kind === 'milestones' || row.kind === 'head' ? HEAD_CSS : rowH);
  const width = canvas.parentElement.clientWidth;
  const dpr = window.devicePixelRatio || 1;
  canvas.style.height = `${y}px`;
  canvas.parentElement.style.height = `${y}px`;
  canvas.width = Math.round(width * dpr);
  canvas.height = Math.round(y * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const x0 = COMPARE_GUTTER_CSS, plotW = Math.max(1, width - x0), n = answer.buckets.length;
  const colX = (k) => x0 + Math.round((k * plotW) / n);
  ctx.font = '11px system-ui, sans-serif';
  ctx.textBaseline = 'middle';
  rows.forEach((row, i) => {
    const h = row.kind === 'milestones' || row.kind === 'head' ? HEAD_CSS : rowH;
    ctx.fillStyle = '#c9d1d9';
    ctx.fillText(row.label, 4, tops[i] + h / 2, x0 - 8);
    if (row.kind === 'milestones') drawMilestones(ctx, answer, row.run, x0, plotW, tops[i]);
    if (row.kind !== 'bonded' && row.kind !== 'diff') return;
    ctx.fillStyle = plotBackground(palette);
    ctx.fillRect(x0, tops[i], plotW, h);
    for (let k = 0; k < n; ++k) {
      const c = cellColor(answer, row, k, palette);
      if (c === null) continue;
      ctx.fillStyle = c;
      ctx.fillRect(colX(k), tops[i], colX(k + 1) - colX(k), h);
    }
  });
  return { rows, tops, rowH, x0, plotW, colX };
}

function drawMilestones(ctx, answer, r, x0, plotW, top) {
  const m = answer.milestones[answer.runs[r].dataset];
  ctx.fillStyle = '#c9d1d9';
  for (const pct of ['25', '50', '75']) {
    if (m[pct] === null) continue;
    const x = x0 + milestoneX(answer, r, m[pct]) * plotW;
    ctx.fillRect(Math.round(x), top + 2, 1, HEAD_CSS - 4);
    ctx.fillText(`${pct} %`, Math.round(x) + 3, top + HEAD_CSS / 2);
  }
}

/**
 * Buckets to ask for: one per plot pixel, but no more than the shortest run has frame gaps, so that by
 * fraction every bucket holds a frame of every run (runs not listed as ready yet: the pixels).
 */
export function bucketsFor(plotPx, datasets, ids) {
  let n = Math.max(1, Math.min(2000, Math.floor(plotPx)));
  for (const d of datasets) if (ids.includes(d.id) && d.frames > 1) n = Math.min(n, d.frames - 1);
  return n;
}

async function compareUrl(ids, clock, plotPx) {
  const list = await (await fetch(new URL('api/datasets', location.href))).json().catch(() => null);
  const q = new URLSearchParams({ datasets: ids.join(','), buckets: String(bucketsFor(plotPx, list?.datasets ?? [], ids)) });
  if (clock) q.set('clock', clock);
  return new URL(`api/compare?${q}`, location.href).href;
}

/** The bucket under CSS x of the plot, or -1 left of it. */
export function bucketAt(answer, x, x0, plotW) {
  if (x < x0) return -1;
  return Math.min(answer.buckets.length - 1, Math.max(0, Math.floor(((x - x0) / plotW) * answer.buckets.length)));
}

const fmtClock = (answer, c) => (answer.clock === 'fraction' ? `${(c * 100).toFixed(1)} %` : `step ${Math.round(c)}`);

/** What the cursor at bucket k reads: the clock span and each run's frames there (1-based, as the page shows). */
export function cursorText(answer, k) {
  const b = answer.buckets[k];
  const runs = answer.runs.map((run, r) => {
    const f = b.frames[r];
    if (f === null) return `${run.dataset}: no frame`;
    return `${run.dataset}: frame${f[1] - f[0] > 1 ? `s ${f[0] + 1}–${f[1]}` : ` ${f[0] + 1}`}`;
  });
  return `${fmtClock(answer, b.clock_from)} – ${fmtClock(answer, b.clock_to)} · ${runs.join(' · ')}`;
}

function drawCursor(ctx, layout, k, height) {
  ctx.fillStyle = CURSOR;
  ctx.fillRect(Math.round((layout.colX(k) + layout.colX(k + 1)) / 2) - 1, 0, 2, height);
}

async function fetchCompare(ids, clock, plotPx, shown, say) {
  for (;;) {
    const url = await compareUrl(ids, clock, plotPx);
    shown.url = url;
    const res = await fetch(url);
    const body = await res.json().catch(() => null);
    if (res.ok) return body;
    const message = body?.error?.message || `HTTP ${res.status}`;
    if (res.status !== 503) throw new Error(message);
    say(`waiting: ${message}`);
    await new Promise((r) => setTimeout(r, RETRY_MS));
  }
}

/** Hovering the figure previews a bucket under the cursor; a click or drag seeks the comparison there. */
function seekOnFigure(canvas, shown, seek, paint) {
  const at = (e) => bucketAt(shown.answer, e.offsetX, shown.layout.x0, shown.layout.plotW);
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || at(e) < 0) return;
    canvas.setPointerCapture(e.pointerId);
    seek(seekFrame(shown.answer, at(e)));
  });
  canvas.addEventListener('pointermove', (e) => {
    const k = at(e);
    if (k >= 0 && (e.buttons & 1) && k !== shown.hover) seek(seekFrame(shown.answer, k));
    if (k !== shown.hover) (shown.hover = k), paint();
  });
  canvas.addEventListener('pointerleave', () => {
    if (shown.hover !== -1) (shown.hover = -1), paint();
  });
}

/** Shows the comparison of `ids`: a live view per run in lockstep above the stacked figures. */
export async function startCompare(ids, clock, palette, $) {
  document.body.classList.add('comparing');
  $('dataset-name').textContent = ids.join(' vs ');
  $('figure-sub').textContent = `bonded fraction by ${clock === 'fraction' ? 'fraction of each run' : 'step'} · Δ: magenta fewer, blue more bonds than ${ids[0]}`;
  const say = (text, state = 'loading') => { // the figure's note and the page's status badge
    $('figure-progress').textContent = text;
    $('conn').dataset.state = state;
    $('conn-text').textContent = state === 'loading' ? 'loading the comparison…' : state === 'idle' ? 'comparison' : 'cannot compare';
  };
  const canvas = $('figure-canvas');
  // cursor: the bucket drawn (the hovered one, else the master clock's); clock: the master clock's bucket.
  const shown = { url: null, answer: null, layout: null, marks: null, cursor: -1, hover: -1, clock: -1,
    master: null, toasts: [], error: null };
  let paint = () => {};
  window.synopset = { compare: shown };
  try { // the server's bounds (image size, comparisons) before the views' first messages
    applyLimits(await (await fetch(new URL('api/limits', location.href))).json());
  } catch (e) {
    shown.error = e.message;
    return say(`cannot read the server's limits: ${e.message}`, 'failed');
  }
  const lockstep = new Lockstep($('lockstep'), ids, {
    name: compareName(), clock, palette,
    toast: (code, message) => shown.toasts.push({ code, message }),
    onMasterFrame: (frame, step) => {
      shown.master = { frame, step };
      const k = shown.answer ? masterBucket(shown.answer, step) : -1;
      if (k !== shown.clock) (shown.clock = k), paint();
    },
  });
  shown.lockstep = () => lockstep.snapshot();
  try {
    shown.answer = await fetchCompare(ids, clock, canvas.parentElement.clientWidth - COMPARE_GUTTER_CSS, shown, say);
    // The events of every run (best effort: a run whose events cannot be read shows none).
    const events = await Promise.all(ids.map((id) => fetch(new URL(`api/datasets/${encodeURIComponent(id)}/events`, location.href))
      .then((r) => r.json()).then((b) => b.events ?? []).catch(() => [])));
    paint = () => {
      shown.cursor = shown.hover >= 0 ? shown.hover : shown.clock;
      shown.layout = draw(canvas, shown.answer, palette);
      shown.marks = drawEvents(canvas.getContext('2d'), shown.answer, events, shown.layout);
      if (shown.cursor >= 0) drawCursor(canvas.getContext('2d'), shown.layout, shown.cursor, canvas.clientHeight);
      say(shown.cursor >= 0 ? cursorText(shown.answer, shown.cursor) : '', 'idle');
    };
    if (shown.master) shown.clock = masterBucket(shown.answer, shown.master.step);
    seekOnFigure(canvas, shown, (f) => lockstep.seek(f), () => paint());
    paint();
  } catch (e) {
    shown.error = e.message;
    lockstep.stop(`cannot compare: ${e.message}`);
    say(`cannot compare: ${e.message}`, 'failed');
  }
}
