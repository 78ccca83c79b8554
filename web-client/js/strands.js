// Strand order panel: a drag-to-reorder list of strands (HTML5 drag and drop, plus Alt+↑/↓ on a
// focused row), each with a swatch of its identity colour and a checkbox that selects it; each change
// reports the new order of 1-based strand ids.

/** Moves the item at index `from` to index `to` (returns a new array). */
export function moveItem(list, from, to) {
  const out = list.slice();
  const [x] = out.splice(from, 1);
  out.splice(to, 0, x);
  return out;
}

export class StrandPanel {
  /**
   * @param {HTMLOListElement} listEl @param {(order:number[]) => void} onChange
   * @param {(id:number, on:boolean) => void} [onSelect] a strand's checkbox: select it or not (issue 22)
   */
  constructor(listEl, onChange, onSelect = null) {
    this.list = listEl;
    this.onChange = onChange;
    this.onSelect = onSelect;
    this.selected = new Set(); // strands wholly selected (state.selection.strands)
    this.order = [];
    this.lengths = [];
    this.names = new Map();
    this.colours = new Map();
    this.enabled = true;
    this.dragFrom = -1;
  }

  /**
   * Sets strands (lengths by 1-based id - 1) and the current order, with names and identity colours
   * ("#rrggbb") by strand id when known; re-renders when something changed.
   */
  set(lengths, order, names, colours) {
    const ids = order && order.length === lengths.length ? order : lengths.map((_, i) => i + 1);
    const same = ids.join() === this.order.join() && lengths.join() === this.lengths.join() &&
      (!names || names === this.names) && (!colours || colours === this.colours);
    this.lengths = lengths.slice();
    this.order = ids.slice();
    if (names) this.names = names;
    if (colours) this.colours = colours;
    if (!same || this.list.children.length !== ids.length) this.render_();
  }

  /** Ticks the checkboxes of the strands wholly selected (state.selection.strands). */
  setSelected(ids) {
    this.selected = new Set(ids);
    for (const box of this.list.querySelectorAll('input.strand-select')) {
      box.checked = this.selected.has(Number(box.dataset.strand));
    }
  }

  setEnabled(enabled) {
    this.enabled = enabled;
    this.render_();
  }

  commit_(order) {
    this.order = order;
    this.render_();
    this.onChange(order.slice());
  }

  checkbox_(id) {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.className = 'strand-select';
    box.dataset.strand = String(id);
    box.checked = this.selected.has(id);
    box.disabled = !this.enabled;
    box.title = 'Select this strand';
    box.setAttribute('aria-label', `select strand ${id}`);
    box.addEventListener('change', () => this.onSelect(id, box.checked));
    return box;
  }

  render_() {
    this.list.replaceChildren();
    this.order.forEach((id, index) => {
      const li = document.createElement('li');
      li.draggable = this.enabled;
      li.tabIndex = 0;
      li.dataset.strand = String(id);
      const grip = document.createElement('span');
      grip.className = 'grip';
      grip.textContent = '⋮⋮';
      const swatch = document.createElement('span');
      swatch.className = 'strand-swatch';
      const colour = this.colours.get(id);
      if (colour) {
        swatch.style.background = colour;
        swatch.title = `identity colour ${colour}`;
      }
      swatch.dataset.colour = colour ?? '';
      const name = document.createElement('span');
      name.textContent = this.names.get(id) || `strand ${id}`;
      const len = document.createElement('span');
      len.className = 'len';
      len.textContent = `${this.lengths[id - 1]} nt`;
      li.append(grip, swatch, name, len);
      if (this.onSelect) li.append(this.checkbox_(id));
      li.title = this.enabled ? 'Drag to reorder (or Alt+↑/↓)' : 'Only the controlling client can reorder';
      li.addEventListener('dragstart', (e) => {
        this.dragFrom = index;
        li.classList.add('dragging');
        e.dataTransfer.effectAllowed = 'move';
        e.dataTransfer.setData('text/plain', String(id));
      });
      li.addEventListener('dragend', () => li.classList.remove('dragging'));
      li.addEventListener('dragover', (e) => {
        if (this.dragFrom < 0) return;
        e.preventDefault();
        li.classList.add('drag-over');
      });
      li.addEventListener('dragleave', () => li.classList.remove('drag-over'));
      li.addEventListener('drop', (e) => {
        e.preventDefault();
        li.classList.remove('drag-over');
        const from = this.dragFrom;
        this.dragFrom = -1;
        if (from >= 0 && from !== index) this.commit_(moveItem(this.order, from, index));
      });
      li.addEventListener('keydown', (e) => {
        if (!this.enabled || !e.altKey || (e.key !== 'ArrowUp' && e.key !== 'ArrowDown')) return;
        e.preventDefault();
        e.stopPropagation();
        const to = index + (e.key === 'ArrowUp' ? -1 : 1);
        if (to < 0 || to >= this.order.length) return;
        this.commit_(moveItem(this.order, index, to));
        this.list.children[to]?.focus();
      });
      this.list.append(li);
    });
  }
}
