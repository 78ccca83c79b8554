// The live views of a comparison page (?compare=A,B; issue 25 item 2): one view per run, each on its own
// WebSocket and shared session `NAME-k`, joined to comparison NAME by hello.compare. The server plays
// the first run (the master) and shows every other run at its frame in lockstep with the master's
// clock; one set of controls drives them all through the master view's connection.
import { FrameKind, msg } from './protocol.js';
import { Connection, wsUrl } from './connection.js';
import { Controls } from './controls.js';
import { View } from './view.js';

/** A fresh comparison name ("cmp-1a2b3c4d"). */
export function compareName() {
  const a = new Uint8Array(4);
  crypto.getRandomValues(a);
  return `cmp-${[...a].map((b) => b.toString(16).padStart(2, '0')).join('')}`;
}

/** The shared session of view k of comparison `name`. */
export function viewSession(name, k) {
  return `${name}-${k}`;
}

/** The clock value of `step` in a run spanning [firstStep, lastStep]: the step, or the fraction played. */
export function clockOf(clock, step, firstStep, lastStep) {
  if (clock !== 'fraction') return step;
  return lastStep === firstStep ? 0 : (step - firstStep) / (lastStep - firstStep);
}

/** The bucket of a /api/compare answer that holds the master's clock at `step`, or -1 outside its span. */
export function masterBucket(answer, step) {
  const run = answer.runs[0];
  const c = clockOf(answer.clock, step, run.first_step, run.last_step);
  const n = answer.buckets.length;
  if (n === 0 || c < answer.buckets[0].clock_from || c > answer.buckets[n - 1].clock_to) return -1;
  const k = answer.buckets.findIndex((b) => c >= b.clock_from && c < b.clock_to);
  return k < 0 ? n - 1 : k; // the last bucket is closed
}

/**
 * The master frame a click on bucket k seeks to: the first master frame in that bucket, else the first of
 * the nearest bucket that has master frames (-1 when none has).
 */
export function seekFrame(answer, k) {
  const n = answer.buckets.length;
  for (let d = 0; d < n; ++d) {
    for (const j of [k + d, k - d]) {
      const f = j >= 0 && j < n ? answer.buckets[j].frames[0] : null;
      if (f) return f[0];
    }
  }
  return -1;
}

/** The label of a view: its dataset and the frame and step it shows (1-based frames, as the page reads). */
export function viewLabel(id, k, frame, step) {
  const role = k === 0 ? 'master' : 'in lockstep';
  return frame === null ? `${id} · ${role}` : `${id} · ${role} · frame ${frame + 1} · step ${step}`;
}

export class Lockstep {
  /**
   * @param {HTMLElement} host where the views go; @param {string[]} ids the runs, the master first
   * @param {object} o {name, clock, palette, onMasterFrame(frame, step), toast(code, message)}
   */
  constructor(host, ids, o) {
    this.ids = ids;
    this.o = o;
    this.views = ids.map((id, k) => this.makeView_(host, id, k));
    this.controls = new Controls({
      play: () => this.send(msg.play()),
      pause: () => this.send(msg.pause()),
      step: (d) => this.send(msg.step(d)),
      seek: (f) => this.seek(f),
      speed: (fps) => this.send(msg.speed(fps)),
      level: (t, ms, easing) => this.send(msg.level(t, ms, easing)),
      autoCamera: (on) => this.send(msg.autoCamera(on)),
      autoLevel: (on) => this.send(msg.autoLevel(on)),
      follow: (on) => this.send(msg.follow(on)),
      resetCamera: () => this.send(msg.resetCamera()),
      zoom: (f) => this.views[0].view.zoom(f),
      quality: () => {}, resolution: () => {}, palette: () => {}, screenshot: () => {}, toggleStrands: () => {},
      fullscreen: () => {},
    });
  }

  makeView_(host, id, k) {
    const el = document.createElement('section');
    el.className = 'lsview';
    el.tabIndex = 0;
    el.dataset.index = String(k);
    el.setAttribute('aria-label', `View of ${id}: drag to orbit every view, wheel to zoom`);
    const canvas = document.createElement('canvas');
    const label = document.createElement('div');
    label.className = 'lsview-label';
    label.textContent = viewLabel(id, k, null, null);
    el.append(canvas, label);
    host.append(el);
    const v = { id, k, el, label, state: null, frame: null, step: null, drawn: 0, error: null };
    v.view = new View(el, canvas, {
      onResize: (w, h) => v.conn.send(msg.resize(w, h)),
      onDrawn: (f) => this.onDrawn_(v, f),
      onDecodeError: (f, e) => this.o.toast('image', `${id}: frame ${f.frame + 1} could not be decoded: ${e.message}`),
      // A camera gesture on any view turns every view: the master's camera is shared.
      onCamera: (op, a, b) => this.camera_(op, a, b),
      canSteer: () => true,
    });
    const join = { name: this.o.name, datasets: this.ids, index: k, ...(this.o.clock ? { clock: this.o.clock } : {}) };
    v.conn = new Connection(wsUrl(location.href, id, viewSession(this.o.name, k)), {
      onOpen: () => {
        const { width, height } = v.view.targetSize();
        v.conn.send(msg.hello(width, height, 80, this.o.palette, join));
      },
      onJson: (m) => this.onJson_(v, m),
      onFrame: (f) => { if (f.kind === FrameKind.STREAM_JPEG) v.view.push(f); },
      onStatus: (state) => { el.dataset.conn = state; },
      onProtocolError: (e) => this.o.toast('protocol', e.message),
    });
    v.conn.start();
    return v;
  }

  /** Sends a playback command through the master view's connection (it drives the comparison's clock). */
  send(text) {
    if (!this.views[0].conn.send(text)) this.o.toast('offline', 'not connected: the change was not sent');
  }

  seek(frame) {
    if (frame >= 0) this.send(msg.seek(frame));
  }

  camera_(op, a, b) {
    if (op === 'orbit') this.send(msg.orbit(a, b));
    else if (op === 'pan') this.send(msg.pan(a, b));
    else if (op === 'zoom') this.send(msg.zoom(a));
    else this.send(msg.resetCamera());
  }

  onJson_(v, m) {
    if (m.type === 'state') {
      v.state = m;
      if (v.k === 0) this.controls.show(m, v.drawn > 0);
    } else if (m.type === 'error') {
      v.error = m;
      this.o.toast(m.code, `${v.id}: ${m.message}`);
    }
  }

  onDrawn_(v, f) {
    v.drawn += 1;
    v.frame = f.frame;
    v.step = f.step;
    v.conn.send(msg.ack(f.seq));
    v.label.textContent = viewLabel(v.id, v.k, f.frame, f.step);
    v.el.dataset.frame = String(f.frame); // test hooks: what the image on screen shows
    v.el.dataset.level = String(f.level);
    if (v.k !== 0) return;
    this.controls.showFrame(f.frame, f.step);
    this.controls.showLevel(f.level);
    this.o.onMasterFrame(f.frame, f.step);
  }

  /** Closes every view for good (the comparison cannot be made). */
  stop(text) {
    for (const v of this.views) v.conn.refuse(text);
  }

  /** What each view shows, for tests and debugging. */
  snapshot() {
    return this.views.map((v) => ({ id: v.id, index: v.k, frame: v.frame, step: v.step, drawn: v.drawn,
      level: v.el.dataset.level ? Number(v.el.dataset.level) : null, state: v.state, error: v.error }));
  }
}
