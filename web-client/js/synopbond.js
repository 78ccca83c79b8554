// The SynopBond figure: one lane per strand, one column per frame range, colour depth = bonded fraction
// (the paper's reading: deeper green, more bonds), a blue line at the current frame, event marks,
// click/drag to seek. Drawn from `synopbond` and `events` messages; columns not analysed yet are drawn
// hatched so the figure fills in while analysis runs.

/** Width of the lane labels (a strand's colour chip and name) left of the plot, CSS pixels. */
export const GUTTER_CSS = 60;
const EVENT_STRIP_CSS = 8; // marks of events that concern the whole structure
const CHIP_CSS = 6; // a lane's strand colour chip
/**
 * The ramps of bonded fraction, by palette: ColorBrewer's sequential Greens (default) and BuGn (cvd,
 * whose deep end is the hue of that palette's "correct" #009e73), 9 classes each. In both, CIE L* falls
 * monotonically from the plot's background (bonded fraction 0) to a deep green (1).
 */
export const RAMPS = Object.freeze({
  default: [[247, 252, 245], [229, 245, 224], [199, 233, 192], [161, 217, 155], [116, 196, 118],
    [65, 171, 93], [35, 139, 69], [0, 109, 44], [0, 68, 27]],
  cvd: [[247, 252, 253], [229, 245, 249], [204, 236, 230], [153, 216, 201], [102, 194, 164],
    [65, 174, 118], [35, 139, 69], [0, 109, 44], [0, 68, 27]],
});
const rampOf = (palette) => RAMPS[palette] ?? RAMPS.default;
/** The plot's background: the ramp at 0, so an unbonded lane reads as empty. */
export function plotBackground(palette = 'default') {
  return `rgb(${rampOf(palette)[0].join(',')})`;
}
export const CURSOR = '#2446d8'; // the current frame: blue, a colour no status and no ramp step has

/** Bonded fraction in [0, 1] → CSS colour on the figure's ramp of `palette`. */
export function rampColor(f, palette = 'default') {
  const ramp = rampOf(palette);
  const t = Math.min(1, Math.max(0, f)) * (ramp.length - 1);
  const i = Math.min(ramp.length - 2, Math.floor(t));
  const u = t - i;
  const c = ramp[i].map((v, k) => Math.round(v + (ramp[i + 1][k] - v) * u));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

/**
 * The ends of a comparison's difference lanes (a run's bonded fraction minus the first run's, in
 * [-1, 1]): magenta where the run has fewer bonds, sky blue where it has more. The only hues left far
 * from every status colour of both palettes and from the cursor: from a third of the way out from the
 * plot background to either end, CIEDE2000 stays at 20 or more from each (client_units checks).
 */
export const DIFF_ENDS = Object.freeze({ fewer: [192, 0, 176], more: [0, 128, 252] });

/** A difference in [-1, 1] (clamped) → CSS colour: the plot background at 0, DIFF_ENDS at ±1. */
export function diffColor(d, palette = 'default') {
  const bg = rampOf(palette)[0];
  const end = d < 0 ? DIFF_ENDS.fewer : DIFF_ENDS.more;
  const t = Math.min(1, Math.abs(d));
  const c = bg.map((v, k) => Math.round(v + (end[k] - v) * t));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

const MARK_CSS = 8; // an event diamond's size: lanes thinner than this get aggregated marks
const BIN_CSS = 8; // width of one aggregated mark's bin

/**
 * Events grouped into bins of `binPx` CSS pixels along a plot `plotW` wide showing `total` frames:
 * [{from, to, count, events}] in frame order (from/to: the first and last event frame of the bin).
 */
export function aggregateEvents(events, total, plotW, binPx = BIN_CSS) {
  const bins = new Map();
  for (const e of events) {
    const b = Math.floor((((e.frame + 0.5) / Math.max(1, total)) * plotW) / binPx);
    let bin = bins.get(b);
    if (!bin) bins.set(b, (bin = { from: e.frame, to: e.frame, count: 0, events: [] }));
    bin.from = Math.min(bin.from, e.frame);
    bin.to = Math.max(bin.to, e.frame);
    bin.count += 1;
    bin.events.push(e);
  }
  return [...bins.entries()].sort((a, b) => a[0] - b[0]).map(([, bin]) => bin);
}

/** `text`, shortened with "…" to fit `width` CSS pixels in the context's font. */
function fitText(ctx, text, width) {
  if (ctx.measureText(text).width <= width) return text;
  let n = text.length;
  while (n > 1 && ctx.measureText(`${text.slice(0, n - 1)}…`).width > width) n -= 1;
  return `${text.slice(0, n - 1)}…`;
}

/** The ramp of `palette` as a CSS gradient (the colour bar beside the figure's title). */
export function rampGradientCss(palette = 'default') {
  const ramp = rampOf(palette);
  return `linear-gradient(90deg, ${ramp.map((c, i) => `rgb(${c.join(',')}) ${((100 * i) / (ramp.length - 1)).toFixed(1)}%`).join(', ')})`;
}

/**
 * The hover text of a lane at one frame. `counts` is that frame's {bonded, correct} nucleotides of the
 * strand, or null while they are fetched; `fraction` is the lane's bonded fraction as drawn (its column).
 * Frames are shown 1-based.
 */
export function laneHoverText({ name, frame, total, length, counts, fraction }) {
  const head = `${name} · frame ${frame + 1} of ${total}`;
  if (counts) return `${head} · bonded ${counts.bonded} / correct ${counts.correct} / length ${length} nt`;
  if (fraction === undefined) return `${head} · not analysed yet · length ${length} nt`;
  return `${head} · bonded ≈ ${Math.round(fraction * length)} / correct … / length ${length} nt`;
}

export class SynopBondFigure {
  /**
   * @param {HTMLElement} body @param {HTMLCanvasElement} canvas
   * @param {object} h onSeek(frame), canSteer(), tooltip(text, x, y), frameCounts(frame) → Promise of
   *   that frame's {bonded: [...], correct: [...]} per strand (null when unknown)
   */
  constructor(body, canvas, h) {
    this.body = body;
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.h = h;
    this.total = 0;
    this.columns = 0;
    this.lengths = [];
    this.cols = []; // per column: {from, to, bonded: number[]} or undefined while pending
    this.filled = 0;
    this.events = [];
    this.order = null; // strand ids (1-based) top to bottom
    this.names = new Map();
    this.colours = new Map(); // strand id -> identity colour "#rrggbb" (/strands)
    this.palette = 'default';
    this.frame = 0;
    this.dragging = false;
    this.raf = false;
    new ResizeObserver(() => this.redraw()).observe(body);
    this.installPointer_();
  }

  /** Applies a `synopbond` message (whole run first, then refined column ranges). */
  update(m) {
    const strandsChanged = m.strand_lengths.length !== this.lengths.length;
    if (m.columns !== this.columns || m.frames_total !== this.total || strandsChanged) {
      this.columns = m.columns;
      this.total = m.frames_total;
      this.cols = new Array(m.columns);
      this.filled = 0;
    }
    this.lengths = m.strand_lengths.slice();
    if (strandsChanged) this.fitHeight_();
    for (let i = 0; i < m.bonded.length; ++i) {
      const c = m.col_from + i;
      if (this.cols[c] === undefined) this.filled += 1;
      this.cols[c] = { from: m.frame_ranges[i][0], to: m.frame_ranges[i][1], bonded: m.bonded[i] };
    }
    this.redraw();
  }

  /** Every event mark on its lane even when lanes are thinner than the marks (the page's toggle). */
  setShowAllEvents(on) {
    this.showAllEvents = on;
    this.redraw();
  }

  /** True when event marks are drawn as aggregated bins in the top strip. */
  aggregating_(g) {
    return !this.showAllEvents && g.laneH < MARK_CSS;
  }

  setEvents(events) {
    this.events = events.slice().sort((a, b) => a.frame - b.frame);
    this.redraw();
  }

  setFrame(frame) {
    if (frame === this.frame) return;
    this.frame = frame;
    this.redraw();
  }

  setFramesTotal(n) {
    if (this.total === 0 && n > 0) {
      this.total = n;
      this.redraw();
    }
  }

  /** Lane order as strand ids (1-based); null = topology order. */
  setOrder(order) {
    this.order = order ? order.slice() : null;
    this.redraw();
  }

  /** Strand names and identity colours by strand id (from /strands). */
  setStrands(names, colours) {
    this.names = names;
    this.colours = colours;
    this.redraw();
  }

  /** The palette of the view ('default' | 'cvd'): the lanes' ramp follows it. */
  setPalette(palette) {
    if (palette === this.palette) return;
    this.palette = palette;
    this.redraw();
  }

  strandIds() {
    if (this.order && this.order.length === this.lengths.length) return this.order;
    return this.lengths.map((_, i) => i + 1);
  }

  strandLabel(id) {
    return this.names.get(id) || `strand ${id}`;
  }

  /** The short lane label: the strand's name, else "sN". */
  laneLabel(id) {
    return this.names.get(id) || `s${id}`;
  }

  fitHeight_() {
    const css = Math.max(60, Math.min(220, this.lengths.length * 10 + EVENT_STRIP_CSS + 4));
    this.body.style.height = `${css}px`;
  }

  geometry_() {
    const dpr = window.devicePixelRatio || 1;
    const r = this.body.getBoundingClientRect();
    return {
      dpr, cssW: r.width, cssH: r.height, left: r.left, top: r.top,
      plotX: GUTTER_CSS, plotW: Math.max(1, r.width - GUTTER_CSS),
      laneY: EVENT_STRIP_CSS, laneH: Math.max(0.5, (r.height - EVENT_STRIP_CSS) / Math.max(1, this.lengths.length)),
    };
  }

  frameToX_(g, frame) {
    return g.plotX + ((frame + 0.5) / Math.max(1, this.total)) * g.plotW;
  }

  /** Frame index under a CSS x coordinate relative to the figure (clamped to the run). */
  frameAt(cssX) {
    const g = this.geometry_();
    const f = Math.floor(((cssX - g.plotX) / g.plotW) * this.total);
    return Math.max(0, Math.min(this.total - 1, f));
  }

  redraw() {
    if (this.raf) return;
    this.raf = true;
    requestAnimationFrame(() => {
      this.raf = false;
      this.draw_();
    });
  }

  draw_() {
    const g = this.geometry_();
    const w = Math.max(1, Math.round(g.cssW * g.dpr));
    const h = Math.max(1, Math.round(g.cssH * g.dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    const ctx = this.ctx;
    ctx.setTransform(g.dpr, 0, 0, g.dpr, 0, 0);
    ctx.clearRect(0, 0, g.cssW, g.cssH);
    ctx.fillStyle = plotBackground(this.palette);
    ctx.fillRect(g.plotX, g.laneY, g.plotW, g.cssH - g.laneY);
    if (this.total === 0 || this.lengths.length === 0) {
      ctx.fillStyle = '#5b6472';
      ctx.font = '12px system-ui, sans-serif';
      ctx.fillText('waiting for the analysis…', g.plotX + 8, g.cssH / 2 + 4);
      return;
    }
    this.drawLanes_(ctx, g);
    this.drawEvents_(ctx, g);
    const x = this.frameToX_(g, this.frame);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(Math.round(x) - 2, 0, 4, g.cssH);
    ctx.fillStyle = CURSOR;
    ctx.fillRect(Math.round(x) - 1, 0, 2, g.cssH);
  }

  drawLanes_(ctx, g) {
    const ids = this.strandIds();
    const pending = this.pendingPattern_(ctx);
    const d = g.dpr;
    // Columns and lanes are snapped to device pixels so neighbouring cells leave no seams.
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    const laneTop = (lane) => Math.round((g.laneY + lane * g.laneH) * d);
    const gap = g.laneH > 4 ? 1 : 0;
    for (let c = 0; c < this.columns; ++c) {
      const col = this.cols[c];
      const from = col ? col.from : (c * this.total) / this.columns;
      const to = col ? col.to : ((c + 1) * this.total) / this.columns;
      const x0 = Math.round((g.plotX + (from / this.total) * g.plotW) * d);
      const x1 = Math.max(x0 + 1, Math.round((g.plotX + (to / this.total) * g.plotW) * d));
      if (!col) {
        ctx.fillStyle = pending;
        ctx.fillRect(x0, laneTop(0), x1 - x0, Math.round(g.cssH * d) - laneTop(0));
        continue;
      }
      for (let lane = 0; lane < ids.length; ++lane) {
        const y0 = laneTop(lane);
        ctx.fillStyle = rampColor(col.bonded[ids[lane] - 1] ?? 0, this.palette);
        ctx.fillRect(x0, y0, x1 - x0, Math.max(1, laneTop(lane + 1) - y0 - gap));
      }
    }
    // Lane labels: each strand's identity colour (a chip, a thin strip when lanes are thin), and its
    // name where the lane is tall enough for text.
    for (let lane = 0; lane < ids.length; ++lane) {
      const colour = this.colours.get(ids[lane]);
      if (!colour) continue;
      const y0 = laneTop(lane);
      ctx.fillStyle = colour;
      ctx.fillRect(Math.round(2 * d), y0, Math.round(CHIP_CSS * d), Math.max(1, laneTop(lane + 1) - y0 - gap));
    }
    ctx.restore();
    if (g.laneH >= 8) {
      ctx.fillStyle = '#8a96a8';
      ctx.font = `${Math.min(11, g.laneH - 1)}px ui-monospace, monospace`;
      ctx.textBaseline = 'middle';
      const x = CHIP_CSS + 5;
      const room = g.plotX - x - 2;
      ids.forEach((id, lane) => ctx.fillText(fitText(ctx, this.laneLabel(id), room), x, g.laneY + (lane + 0.5) * g.laneH));
    }
  }

  pendingPattern_(ctx) {
    if (this.pattern) return this.pattern;
    const p = document.createElement('canvas');
    p.width = p.height = 6;
    const pc = p.getContext('2d');
    pc.fillStyle = '#eceff3';
    pc.fillRect(0, 0, 6, 6);
    pc.strokeStyle = '#c3c9d2';
    pc.beginPath();
    pc.moveTo(0, 6);
    pc.lineTo(6, 0);
    pc.stroke();
    this.pattern = ctx.createPattern(p, 'repeat');
    return this.pattern;
  }

  eventY_(g, e) {
    const lane = e.strand ? this.strandIds().indexOf(e.strand) : -1;
    return lane < 0 ? g.laneY / 2 : g.laneY + (lane + 0.5) * g.laneH;
  }

  drawEvents_(ctx, g) {
    ctx.fillStyle = '#f5a524';
    ctx.strokeStyle = '#0f131a';
    const diamond = (x, y, r) => {
      ctx.beginPath();
      ctx.moveTo(x, y - r);
      ctx.lineTo(x + r, y);
      ctx.lineTo(x, y + r);
      ctx.lineTo(x - r, y);
      ctx.closePath();
      ctx.fill();
      ctx.stroke();
    };
    if (!this.aggregating_(g)) {
      for (const e of this.events) diamond(this.frameToX_(g, e.frame), this.eventY_(g, e), 4);
      return;
    }
    // Lanes thinner than a mark: one mark per bin in the top strip, bigger for more events.
    for (const bin of aggregateEvents(this.events, this.total, g.plotW)) {
      const x = this.frameToX_(g, (bin.from + bin.to) / 2);
      diamond(x, g.laneY / 2, bin.count > 1 ? 4 : 3);
    }
  }

  /** Text for the tooltip at CSS point (x, y) relative to the figure, or '' when nothing is there. */
  describeAt(x, y) {
    const g = this.geometry_();
    if (this.total === 0) return '';
    const describe = (e) => `${e.text} — frame ${e.frame + 1}${e.strand ? `, ${this.strandLabel(e.strand)}` : ''}`;
    if (this.aggregating_(g)) {
      if (y < g.laneY) {
        for (const bin of aggregateEvents(this.events, this.total, g.plotW)) {
          if (Math.abs(this.frameToX_(g, (bin.from + bin.to) / 2) - x) > 5) continue;
          if (bin.count === 1) return describe(bin.events[0]);
          return `${bin.count} events, frames ${bin.from + 1}–${bin.to + 1}: ${bin.events.slice(0, 3).map((e) => e.text).join('; ')}${bin.count > 3 ? '; …' : ''}`;
        }
      }
    } else {
      for (const e of this.events) {
        if (Math.abs(this.frameToX_(g, e.frame) - x) <= 5 && Math.abs(this.eventY_(g, e) - y) <= 6) return describe(e);
      }
    }
    if (x < g.plotX && y >= g.laneY && this.lengths.length > 0) {
      const id = this.strandIds()[Math.min(this.lengths.length - 1, Math.floor((y - g.laneY) / g.laneH))];
      return `${this.strandLabel(id)} · length ${this.lengths[id - 1]} nt${this.colours.has(id) ? ` · colour ${this.colours.get(id)}` : ''}`;
    }
    const lane = this.laneAt(g, x, y);
    return lane ? laneHoverText(lane) : '';
  }

  /**
   * The lane under CSS point (x, y): {id, name, frame, total, length, fraction, counts} (`counts`: the
   * frame's exact numbers when already fetched), or null outside the lanes.
   */
  laneAt(g, x, y) {
    if (y < g.laneY || x < g.plotX || this.lengths.length === 0 || this.total === 0) return null;
    const lane = Math.min(this.lengths.length - 1, Math.floor((y - g.laneY) / g.laneH));
    const id = this.strandIds()[lane];
    const frame = this.frameAt(x);
    const col = this.cols.find((c) => c && frame >= c.from && frame < Math.max(c.to, c.from + 1));
    const row = this.rows?.get(frame);
    return {
      id, name: this.strandLabel(id), frame, total: this.total, length: this.lengths[id - 1],
      fraction: col ? col.bonded[id - 1] : undefined,
      counts: row ? { bonded: row.bonded[id - 1], correct: row.correct[id - 1] } : null,
    };
  }

  installPointer_() {
    const el = this.body;
    const seekTo = (e) => {
      const r = el.getBoundingClientRect();
      const f = this.frameAt(e.clientX - r.left);
      if (f !== this.frame) {
        this.setFrame(f);
        this.h.onSeek(f);
      }
    };
    el.addEventListener('pointerdown', (e) => {
      if (!this.h.canSteer() || this.total === 0) return;
      this.dragging = true;
      el.setPointerCapture(e.pointerId);
      seekTo(e);
    });
    el.addEventListener('pointermove', (e) => {
      const r = el.getBoundingClientRect();
      if (this.dragging) seekTo(e);
      const [x, y] = [e.clientX - r.left, e.clientY - r.top];
      this.hover = { x, y, cx: e.clientX, cy: e.clientY };
      this.h.tooltip(this.describeAt(x, y), e.clientX, e.clientY);
      this.fetchHovered_();
    });
    const end = () => {
      this.dragging = false;
    };
    el.addEventListener('pointerup', end);
    el.addEventListener('pointercancel', end);
    el.addEventListener('pointerleave', () => {
      this.hover = null;
      this.h.tooltip('', 0, 0);
    });
  }

  /**
   * Fetches the exact counts of the hovered frame (one request at a time; each frame once), then
   * refreshes the tooltip while the pointer is still over the figure.
   */
  fetchHovered_() {
    const lane = this.hover && this.laneAt(this.geometry_(), this.hover.x, this.hover.y);
    if (!lane || lane.counts || lane.fraction === undefined || !this.h.frameCounts) return;
    if (this.asking !== undefined) return; // the answer fetches again for wherever the pointer is then
    this.rows = this.rows ?? new Map();
    this.asking = lane.frame;
    this.h.frameCounts(lane.frame).then((row) => {
      this.asking = undefined;
      if (row) {
        this.rows.set(lane.frame, row);
        while (this.rows.size > 256) this.rows.delete(this.rows.keys().next().value);
      }
      if (!this.hover) return;
      this.h.tooltip(this.describeAt(this.hover.x, this.hover.y), this.hover.cx, this.hover.cy);
      if (row) this.fetchHovered_();
    });
  }
}
