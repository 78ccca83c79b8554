// Events as navigation (issue 22 item 3): previous / next event (buttons and the [ ] keys), play between
// events (the server plays at the set speed near an event and 20× faster elsewhere), and a list of the
// events with their frame (1-based for people), strand and kind; a click on one seeks to it.

const $ = (id) => document.getElementById(id);
/** The most events the list shows (the figure still marks every one). */
export const MAX_LISTED = 5000;

/** The first event after `frame` (events sorted by frame), or null. Pure. */
export function eventAfter(events, frame) {
  return events.find((e) => e.frame > frame) ?? null;
}

/** The last event before `frame` (events sorted by frame), or null. Pure. */
export function eventBefore(events, frame) {
  for (let i = events.length - 1; i >= 0; --i) if (events[i].frame < frame) return events[i];
  return null;
}

/** The head line of an event in the list: "frame 1,201 · strand 3 · bond change" (`strandLabel` names a 1-based strand). Pure. */
export function eventLine(e, strandLabel) {
  const where = e.strand ? strandLabel(e.strand) : 'whole structure';
  return `frame ${(e.frame + 1).toLocaleString('en-US')} · ${where} · ${String(e.kind).replaceAll('_', ' ')}`;
}

export class EventsNav {
  /**
   * @param {object} a seek(frame), canSteer(), frame() (the frame on screen), strandLabel(id)
   */
  constructor(a) {
    this.a = a;
    this.events = [];
    this.el = {
      prev: $('btn-event-prev'), next: $('btn-event-next'), skim: $('between-events'),
      open: $('btn-events'), panel: $('events-panel'), list: $('events-list'), note: $('events-note'),
      close: $('btn-events-close'),
    };
    this.el.prev.addEventListener('click', () => this.previous());
    this.el.next.addEventListener('click', () => this.next());
    this.el.open.addEventListener('click', () => this.toggle());
    this.el.close.addEventListener('click', () => this.toggle(false));
    document.addEventListener('keydown', (ev) => this.onKey_(ev));
    this.show_();
  }

  /** Whether play should run between events (the toggle). */
  get betweenEvents() {
    return this.el.skim.checked;
  }

  /** Reflects the server's state: the toggle follows the session's play mode, steering locks the buttons. */
  showState(s, steer) {
    if (typeof s.between_events === 'boolean' && s.playing) this.el.skim.checked = s.between_events;
    for (const b of [this.el.prev, this.el.next, this.el.skim]) b.disabled = !steer;
  }

  setEvents(events) {
    this.events = events.slice().sort((x, y) => x.frame - y.frame);
    this.show_();
  }

  next() {
    const e = eventAfter(this.events, this.a.frame());
    if (e && this.a.canSteer()) this.a.seek(e.frame);
  }

  previous() {
    const e = eventBefore(this.events, this.a.frame());
    if (e && this.a.canSteer()) this.a.seek(e.frame);
  }

  toggle(force) {
    const show = force ?? this.el.panel.hidden;
    this.el.panel.hidden = !show;
    if (show) this.show_();
  }

  onKey_(ev) {
    const t = ev.target;
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (t instanceof HTMLInputElement && t.type === 'text') return;
    if (t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement) return;
    if (ev.key !== '[' && ev.key !== ']') return;
    ev.preventDefault();
    if (ev.key === '[') this.previous();
    else this.next();
  }

  show_() {
    const n = this.events.length;
    this.el.open.textContent = `Events (${n.toLocaleString('en-US')})`;
    this.el.prev.title = 'Previous event ([)';
    this.el.next.title = 'Next event (])';
    if (this.el.panel.hidden) return;
    const items = this.events.slice(0, MAX_LISTED).map((e) => {
      const li = document.createElement('li');
      const b = document.createElement('button');
      b.className = 'event-item';
      b.dataset.frame = String(e.frame);
      const head = document.createElement('span');
      head.textContent = eventLine(e, this.a.strandLabel);
      const text = document.createElement('span');
      text.className = 'event-text';
      text.textContent = e.text;
      b.append(head, text);
      b.addEventListener('click', () => {
        if (this.a.canSteer()) this.a.seek(e.frame);
      });
      li.append(b);
      return li;
    });
    this.el.list.replaceChildren(...items);
    this.el.note.textContent = n === 0 ? 'No events yet (they appear as the analysis reaches them).'
      : n > MAX_LISTED ? `The first ${MAX_LISTED.toLocaleString('en-US')} of ${n.toLocaleString('en-US')} events; the figure marks all.`
        : 'Click an event to go to its frame.';
  }
}
