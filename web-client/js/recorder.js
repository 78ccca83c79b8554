// "Record": the view as a tour (README "Story videos"), rendered into a video by the server
// (POST /api/datasets/{id}/videos), its progress shown, the file downloaded; "Download tour" saves the JSON.

/** Video bounds as the server ships them (limits.json `video`); the page uses /api/limits' values. */
export const VIDEO_DEFAULTS = Object.freeze({ max_width: 1920, max_height: 1080, max_duration_s: 600 });
/** The largest frame a tour is given by default (it may be edited up to the server's bound). */
const DEFAULT_BOX = Object.freeze({ width: 1280, height: 720 });
const VIDEO_FPS = 30;
const HELD_S = 2; // the last frame, or a paused view at the end, is held this long
const round3 = (x) => Math.round(x * 1000) / 1000;

/** width x height scaled down to fit in box (never up), each side even and at least 16. */
export function videoSize(width, height, box = DEFAULT_BOX) {
  const w = Math.max(1, width);
  const h = Math.max(1, height);
  const k = Math.min(1, box.width / w, box.height / h);
  const even = (x) => Math.max(16, 2 * Math.floor((x * k) / 2));
  return { width: even(w), height: even(h) };
}

/**
 * The tour of what the page shows: from the frame on screen to the end of the trajectory at the
 * playback speed (cut at the video's longest duration), at the level and camera of the session (its
 * `state`), in a frame of the view's aspect. At the last frame it holds that frame instead. Pure.
 * @param {object} state the last `state` message (frame, frames, speed, level, auto_camera, camera)
 * @param {{width: number, height: number}} view the view's size in device pixels
 * @param {object} limits /api/limits' `video` (max_width, max_height, max_duration_s)
 */
export function tourFromView(state, view, limits = VIDEO_DEFAULTS) {
  const box = { width: Math.min(DEFAULT_BOX.width, limits.max_width), height: Math.min(DEFAULT_BOX.height, limits.max_height) };
  const { width, height } = videoSize(view.width, view.height, box);
  const level = round3(state.level);
  const from = Math.max(0, Math.min(state.frame, state.frames - 1));
  const speed = Math.max(0.1, state.speed);
  const to = Math.min(state.frames, from + Math.floor(speed * limits.max_duration_s));
  const segment = to - from > 1 ? { from, to, speed: round3(speed), level } : { from, duration_s: HELD_S, level };
  const c = state.camera;
  if (c && (c.yaw !== 0 || c.pitch !== 0 || c.zoom !== 1))
    segment.camera = [{ t: 0, yaw: round3(c.yaw), pitch: round3(c.pitch), zoom: round3(c.zoom) }];
  return { width, height, fps: VIDEO_FPS, quality: 23, auto_camera: state.auto_camera !== false, segments: [segment] };
}

/** "12 / 300 frames · 4.2 frames/s · 1.1 min left" for a video job's progress. Pure. */
export function videoProgressText(p) {
  const head = `${p.done} / ${p.total} frames`;
  if (p.state === 'done') return `${head} · done`;
  if (p.state === 'failed') return `failed: ${p.error ?? 'see the server log'}`;
  if (p.state === 'cancelled') return `${head} · cancelled`;
  if (p.state === 'queued' || !(p.per_second > 0)) return `${head} · ${p.state}`;
  const eta = p.eta_s < 60 ? `${Math.ceil(p.eta_s)} s` : `${(p.eta_s / 60).toFixed(1)} min`;
  return `${head} · ${p.per_second.toFixed(1)} frames/s · ${eta} left`;
}

/** Saves `blob` (or a URL) as a download named `name`. */
function saveAs(href, name) {
  const a = document.createElement('a');
  a.href = href;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
}

const POLL_MS = 2000; // REST progress while no `progress` message came (e.g. after a reconnect)

/** The Record dialog: the tour's JSON, the format, start / cancel, progress, download. */
export class Recorder {
  /**
   * @param {object} els dialog, text, format, start, cancel, close, saveTour, progress, fill, note
   * @param {object} hooks state() (the last state), viewSize(), dataset, limits(), toast(code, msg, info)
   */
  constructor(els, hooks) {
    this.el = els;
    this.h = hooks;
    this.job = null;
    this.lastMessage = 0;
    this.messages = 0; // `progress` messages of our jobs received (a test hook)
    els.start.addEventListener('click', () => this.start());
    els.cancel.addEventListener('click', () => this.cancel());
    els.close.addEventListener('click', () => this.close());
    els.saveTour.addEventListener('click', () => this.saveTour());
    els.dialog.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.close();
    });
  }

  /** Opens the dialog with the tour of the view now (a running job keeps its progress). */
  open() {
    const s = this.h.state();
    if (!s) return this.h.toast('not_ready', 'nothing to record yet');
    if (!this.job) this.el.text.value = JSON.stringify(tourFromView(s, this.h.viewSize(), this.h.limits()), null, 2);
    this.el.dialog.hidden = false;
    this.showRunning(Boolean(this.job));
    return undefined;
  }

  close() {
    this.el.dialog.hidden = true;
  }

  /** The tour as edited, or null (with the parse error shown). */
  tour() {
    try {
      return JSON.parse(this.el.text.value);
    } catch (e) {
      this.note(`not JSON: ${e.message}`, true);
      return null;
    }
  }

  saveTour() {
    const tour = this.tour();
    if (!tour) return;
    const url = URL.createObjectURL(new Blob([`${JSON.stringify(tour, null, 2)}\n`], { type: 'application/json' }));
    saveAs(url, `synopset-${this.h.dataset}-tour.json`);
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }

  async start() {
    const tour = this.tour();
    if (!tour || this.job) return;
    const q = new URLSearchParams({ format: this.el.format.value });
    const client = this.h.state()?.client;
    if (client) q.set('client', client);
    const res = await fetch(new URL(`api/datasets/${encodeURIComponent(this.h.dataset)}/videos?${q}`, location.href), {
      method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(tour),
    }).catch((e) => ({ ok: false, json: async () => ({ error: { code: 'offline', message: e.message } }) }));
    const body = await res.json().catch(() => null);
    if (!res.ok) {
      this.note(`${body?.error?.code ?? res.status}: ${body?.error?.message ?? 'refused'}`, true);
      return;
    }
    this.job = { id: body.job, ext: this.el.format.value };
    this.lastMessage = Date.now();
    this.showRunning(true);
    this.show({ state: 'queued', done: 0, total: 0 });
    this.poll();
  }

  async cancel() {
    if (!this.job) return;
    const id = this.job.id;
    await fetch(new URL(`api/videos/${id}`, location.href), { method: 'DELETE' }).catch(() => {});
  }

  /** A `progress` message of stage `video` (only this client's jobs are sent to it). */
  onProgress(p) {
    if (!this.job || p.job !== this.job.id) return;
    this.messages += 1;
    this.lastMessage = Date.now();
    this.show(p);
  }

  /** Asks REST now and then while no message arrives (a reconnected page has a new client id). */
  async poll() {
    while (this.job) {
      await new Promise((r) => setTimeout(r, POLL_MS));
      if (!this.job || Date.now() - this.lastMessage < POLL_MS) continue;
      const res = await fetch(new URL(`api/videos/${this.job.id}`, location.href)).catch(() => null);
      if (res?.ok && this.job) this.show(await res.json());
    }
  }

  show(p) {
    const pct = p.total > 0 ? Math.min(100, (100 * p.done) / p.total) : 0;
    this.el.fill.style.width = `${pct}%`;
    this.el.progress.hidden = false;
    this.el.progress.dataset.state = p.state;
    this.note(videoProgressText(p), p.state === 'failed');
    if (p.state === 'queued' || p.state === 'rendering') return;
    const job = this.job;
    this.job = null;
    this.showRunning(false);
    if (p.state !== 'done' || !job) return;
    saveAs(new URL(`api/videos/${job.id}/file`, location.href).href, `synopset-${this.h.dataset}.${job.ext}`);
    this.h.toast('info', `video saved: ${p.total} frames`, true);
  }

  showRunning(running) {
    this.el.start.disabled = running;
    this.el.cancel.hidden = !running;
    this.el.text.readOnly = running;
  }

  note(text, error = false) {
    this.el.note.textContent = text;
    this.el.note.classList.toggle('error', error);
  }
}
