// The base-type and element keys over the view: All-NT (level 6) colours the bases near the camera by
// type (A/C/G/T), Atomistic (level 7) colours atoms by element (tinted by their strand). Each key is
// shown while the image on screen draws its level (a fractional level L draws floor(L) and ceil(L)),
// with the colours of the server's `palette` message.

/** The base-type key: the `base` field of a `palette` message and its words. */
export const BASE_KEY = Object.freeze([
  { key: 'A', label: 'A  adenine' },
  { key: 'C', label: 'C  cytosine' },
  { key: 'G', label: 'G  guanine' },
  { key: 'T', label: 'T  thymine' },
  { key: 'other', label: 'other base' },
]);

/** The element key: the `element` field of a `palette` message and its words. */
export const ELEMENT_KEY = Object.freeze([
  { key: 'C', label: 'C  carbon' },
  { key: 'N', label: 'N  nitrogen' },
  { key: 'O', label: 'O  oxygen' },
  { key: 'P', label: 'P  phosphorus' },
  { key: 'H', label: 'H  hydrogen' },
  { key: 'other', label: 'other element' },
]);

const LEVEL_EPS = 1e-6;

/** Which type keys an image at `level` needs: {base: draws level 6, element: draws level 7} (pure). */
export function typeKeysAt(level) {
  const lo = Math.floor(level + LEVEL_EPS);
  const hi = Math.ceil(level - LEVEL_EPS);
  const draws = (n) => lo === n || hi === n;
  return { base: draws(6), element: draws(7) };
}

/** One key: a title and a row per colour; hidden until shown. */
class TypeKey {
  constructor(el, title, entries) {
    this.el = el;
    this.swatches = new Map();
    const head = document.createElement('div');
    head.className = 'key-title';
    head.textContent = title;
    el.append(head);
    for (const e of entries) {
      const row = document.createElement('div');
      row.className = 'key-row';
      row.dataset.key = e.key;
      const swatch = document.createElement('span');
      swatch.className = 'key-swatch';
      const label = document.createElement('span');
      label.className = 'key-label';
      label.textContent = e.label;
      row.append(swatch, label);
      el.append(row);
      this.swatches.set(e.key, swatch);
    }
    el.hidden = true;
  }

  setColours(colours) {
    for (const [key, swatch] of this.swatches) {
      swatch.style.background = colours[key];
      swatch.dataset.colour = colours[key];
    }
  }
}

export class TypeKeys {
  /** @param {HTMLElement} baseEl @param {HTMLElement} elementEl the keys' containers (filled here) */
  constructor(baseEl, elementEl) {
    this.base = new TypeKey(baseEl, 'bases near the camera', BASE_KEY);
    this.element = new TypeKey(elementEl, 'atoms by element, tinted by strand', ELEMENT_KEY);
    this.coloured = false;
    this.level = null;
  }

  /** The `base` and `element` colours of a `palette` message. */
  setColours(palette) {
    this.base.setColours(palette.base);
    this.element.setColours(palette.element);
    this.coloured = true;
    if (this.level !== null) this.show(this.level);
  }

  /** An image at `level` was drawn: show the keys it needs (once the colours are known). */
  show(level) {
    this.level = level;
    const need = typeKeysAt(level);
    this.base.el.hidden = !(this.coloured && need.base);
    this.element.el.hidden = !(this.coloured && need.element);
  }
}
