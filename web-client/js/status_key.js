// The status key over the view: the four status colours with the counts of the frame whose image is
// on screen. The server sends `counts` right before the image of its frame; images are decoded and
// drawn in order (view.js), so counts are kept by frame until an image of that frame is drawn, and the
// key changes together with the picture.

/** The statuses in key order: the field of `counts`, its CSS colour variable and its words. */
export const STATUSES = Object.freeze([
  { key: 'correct', label: 'bonded as designed', title: 'bonded to its design partner' },
  { key: 'single', label: 'single by design', title: 'no design partner, not bonded' },
  { key: 'unbonded', label: 'unbonded', title: 'has a design partner, not bonded' },
  { key: 'incorrect', label: 'misbonded', title: 'bonded, but not to its design partner' },
]);

/** `counts` messages by frame, the newest `keep` frames (pure; tested in node). */
export class CountsByFrame {
  constructor(keep = 8) {
    this.keep = keep;
    this.map = new Map();
  }

  add(counts) {
    this.map.delete(counts.frame);
    this.map.set(counts.frame, counts);
    while (this.map.size > this.keep) this.map.delete(this.map.keys().next().value);
  }

  /** The counts of `frame`, or null when none came. */
  get(frame) {
    return this.map.get(frame) ?? null;
  }
}

export class StatusKey {
  /** @param {HTMLElement} el the key's container (filled here) */
  constructor(el) {
    this.el = el;
    this.counts = new CountsByFrame();
    this.numbers = new Map();
    for (const s of STATUSES) {
      const row = document.createElement('div');
      row.className = 'status-row';
      row.dataset.status = s.key;
      row.title = s.title;
      const swatch = document.createElement('span');
      swatch.className = 'status-swatch';
      swatch.style.background = `var(--status-${s.key})`;
      const label = document.createElement('span');
      label.className = 'status-label';
      label.textContent = s.label;
      const n = document.createElement('span');
      n.className = 'status-count';
      n.textContent = '–';
      row.append(swatch, label, n);
      el.append(row);
      this.numbers.set(s.key, n);
    }
  }

  /** The `status` colours of a `palette` message: the swatches show the colours the view draws. */
  setColours(status) {
    for (const s of STATUSES) if (status[s.key]) this.el.style.setProperty(`--status-${s.key}`, status[s.key]);
  }

  /** A `counts` message arrived (its image follows). */
  remember(counts) {
    this.counts.add(counts);
  }

  /** An image of `frame` was drawn: show that frame's counts ("–" when none came). */
  show(frame) {
    const c = this.counts.get(frame);
    for (const s of STATUSES) {
      const n = this.numbers.get(s.key);
      n.textContent = c ? c[s.key].toLocaleString('en-US') : '–';
      n.dataset.count = c ? String(c[s.key]) : '';
    }
    this.el.dataset.frame = c ? String(frame) : '';
  }
}
