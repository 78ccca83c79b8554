// Selection and status filter (issue 22 item 2): a click on the view selects the strand drawn there
// (shift-click adds it, or removes it when it is wholly selected; a click on the background clears), the
// strand list's checkboxes add and remove strands, an index file in the analysis tools' `-i` format is
// loaded (index_file.js) and the selection exported in the same format; checkboxes per status set the
// status filter. The server keeps both (state.selection, state.filter) and draws everything else faded;
// only the controlling client changes them. Pure helpers are exported for tests/web/client_units.test.mjs.
import { formatIndexFile, parseIndexFile } from './index_file.js';
import { MAX_SELECT_ITEMS, msg } from './protocol.js';

const $ = (id) => document.getElementById(id);

/** The statuses of the filter's checkboxes, in the status key's order (incorrect includes single_bonded). */
export const FILTER_STATUSES = Object.freeze(['correct', 'single', 'unbonded', 'incorrect']);
/** The most indices the page puts in one `select` (under 1 MiB of JSON; fewer when the server's limits.json selection.max_items is lower). */
export const SELECT_CHUNK = 65536;

/** The nucleotide indices of state.selection (runs [from, to)), ascending. */
export function selectionIndices(selection) {
  const out = [];
  for (const [from, to] of selection?.nucleotides ?? []) for (let i = from; i < to; ++i) out.push(i);
  return out;
}

/**
 * What is selected, for people: "nothing selected", "17 nt selected", "20 nt selected · strand 2",
 * "52 nt selected · strands 1, 2, 3" (the strands named are those wholly selected).
 */
export function selectionSummary(selection) {
  const count = selection?.count ?? 0;
  if (count === 0) return 'nothing selected';
  const nt = `${count.toLocaleString('en-US')} nt selected`;
  const strands = selection.strands ?? [];
  if (strands.length === 0) return nt;
  const list = strands.length <= 4 ? strands.join(', ') : `${strands.slice(0, 3).join(', ')} and ${strands.length - 3} more`;
  return `${nt} · strand${strands.length > 1 ? 's' : ''} ${list}`;
}

/**
 * The `select` fields a click on the view asks for, from the `picked` answer: the strand drawn there
 * (set); with shift it is added, or removed when it is wholly selected; the background clears the
 * selection (unless shift is held or nothing is selected). Null: no change (the Progress Bar, which
 * has no strand at a pixel).
 */
export function clickSelection(picked, shift, selection) {
  if (picked.strand === null || picked.strand === undefined) {
    const background = picked.nucleotide === null && picked.status === null;
    return background && !shift && (selection?.count ?? 0) > 0 ? { strands: [], nucleotides: [], mode: 'set' } : null;
  }
  if (!shift) return { strands: [picked.strand], nucleotides: [], mode: 'set' };
  const whole = (selection?.strands ?? []).includes(picked.strand);
  return { strands: [picked.strand], nucleotides: [], mode: whole ? 'remove' : 'add' };
}

/** The `select` fields that make `indices` the selection: `set` with the first chunk, `add` with the rest. */
export function indexSelections(indices, chunk = SELECT_CHUNK) {
  if (indices.length === 0) return [{ strands: [], nucleotides: [], mode: 'set' }];
  const out = [];
  for (let i = 0; i < indices.length; i += chunk) {
    out.push({ strands: [], nucleotides: indices.slice(i, i + chunk), mode: i === 0 ? 'set' : 'add' });
  }
  return out;
}

/** The `filter` statuses of the checked boxes (empty: no filter). */
export function filterStatuses(checked) {
  return FILTER_STATUSES.filter((s) => checked.includes(s));
}

export class SelectionControls {
  /**
   * @param {object} a send(text), canSteer(), nucleotides() (count; 0 unknown), dataset, toast(code, message)
   */
  constructor(a) {
    this.a = a;
    this.selection = null; // the last state.selection
    this.el = {
      count: $('selection-count'), clear: $('btn-select-clear'), load: $('btn-select-load'), file: $('select-file'),
      save: $('btn-select-export'), filter: [...document.querySelectorAll('#status-filter input[data-status]')],
    };
    this.el.clear.addEventListener('click', () => this.select({ strands: [], nucleotides: [], mode: 'set' }));
    this.el.load.addEventListener('click', () => this.el.file.click());
    this.el.file.addEventListener('change', () => this.load_());
    this.el.save.addEventListener('click', () => this.export_());
    for (const box of this.el.filter) box.addEventListener('change', () => this.sendFilter_());
  }

  select(fields) {
    if (this.a.canSteer()) this.a.send(msg.select(fields));
  }

  /** A `picked` answer to a click (shift held or not): selects what the click means. */
  onPicked(picked, shift) {
    const fields = clickSelection(picked, shift, this.selection);
    if (fields) this.select(fields);
  }

  /** The strand list's checkbox of strand `id`. */
  toggleStrand(id, on) {
    this.select({ strands: [id], nucleotides: [], mode: on ? 'add' : 'remove' });
  }

  /** Reflects state.selection and state.filter; watchers see them but cannot change them. */
  showState(s, steer) {
    this.selection = s.selection ?? null;
    this.el.count.textContent = selectionSummary(this.selection);
    this.el.count.dataset.count = String(this.selection?.count ?? 0);
    const shown = s.filter ?? [];
    for (const box of this.el.filter) {
      box.checked = shown.includes(box.dataset.status);
      box.disabled = !steer;
    }
    for (const b of [this.el.clear, this.el.load]) b.disabled = !steer;
    this.el.save.disabled = (this.selection?.count ?? 0) === 0;
  }

  sendFilter_() {
    if (!this.a.canSteer()) return;
    this.a.send(msg.filter(filterStatuses(this.el.filter.filter((b) => b.checked).map((b) => b.dataset.status))));
  }

  async load_() {
    const file = this.el.file.files[0];
    this.el.file.value = '';
    if (!file) return;
    try {
      const indices = parseIndexFile(await file.text(), this.a.nucleotides() || Number.MAX_SAFE_INTEGER);
      for (const fields of indexSelections(indices, Math.min(SELECT_CHUNK, MAX_SELECT_ITEMS || SELECT_CHUNK))) {
        this.select(fields);
      }
    } catch (e) {
      this.a.toast('index_file', `${file.name}: ${e.message}`);
    }
  }

  export_() {
    const text = formatIndexFile(selectionIndices(this.selection));
    const url = URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
    const link = document.createElement('a');
    link.href = url;
    link.download = `${this.a.dataset}-selection.txt`;
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }
}
