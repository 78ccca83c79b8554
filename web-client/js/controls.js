// Playback and view controls plus the keyboard: every user action becomes one call on `actions`;
// `show(state)` reflects the server's state without echoing it back.
import { LEVEL_NAMES, levelLabel, sliderFromSpeed, speedFromSlider } from './protocol.js';

const $ = (id) => document.getElementById(id);
const LEVEL_TRANSITION_MS = 1200;
const ZOOM_STEP = 1.25;
const LEVEL_SHORT = ['Bar', 'Heatbars', '2D', '3D', 'Snakes', 'NT', 'Atoms'];

/**
 * The internal resolution of the server's interactive preset, relative to the image
 * (renderer/src/quality.cpp quality_settings; client_units checks the two agree).
 */
export const INTERACTIVE_RESOLUTION = 0.5;

/**
 * What the server renders at image scale `scale` (the resolution control: image size / the view's
 * device pixels): while the view changes (playing) its interactive preset at INTERACTIVE_RESOLUTION of
 * the image, upscaled; a still view (paused) with the full preset at the image's size. The text names
 * both ("playback 50 %, still 100 %") after the current state. Pure.
 */
export function renderNote(scale, playing) {
  const pct = (f) => `${Math.round(f * 100)} %`;
  const text = `${playing ? 'playing' : 'paused'} · playback ${pct(scale * INTERACTIVE_RESOLUTION)}, still ${pct(scale)}`;
  const title = `Images are ${pct(scale)} of the view's device pixels. While the view changes (playback, level ` +
    'transitions, camera moves) the server uses its interactive preset: it renders at ' +
    `${pct(INTERACTIVE_RESOLUTION)} of that size with less ambient occlusion and scales up. A still view is drawn ` +
    `again with the full preset at ${pct(scale)}. Screenshots always use the full preset at ${pct(scale)}.`;
  return { text, title };
}

/**
 * The frame readout for people (1-based). While the index is built the total is an estimate ("of ~N")
 * and a seek beyond the indexed frames says what it waits for.
 */
export function frameReadout(frame, step, t) {
  const n = (x) => x.toLocaleString('en-US');
  if (!t || t.frames <= 0) return `frame ${frame + 1} of – · step ${step ?? '–'}`;
  const total = t.indexing ? `~${n(t.frames_estimated)}` : n(t.frames);
  let text = `frame ${n(frame + 1)} of ${total} · step ${step ?? '–'}`;
  if (t.indexing) text += ` · ${n(t.frames)} indexed`;
  if (t.pending_seek !== null && t.pending_seek !== undefined)
    text += ` · waiting for frame ${n(t.pending_seek + 1)}`;
  return text;
}

export function formatSpeed(fps) {
  if (fps >= 100) return `${Math.round(fps).toLocaleString('en-US')} fps`;
  if (fps >= 10) return `${fps.toFixed(0)} fps`;
  return `${fps.toFixed(1)} fps`;
}

export class Controls {
  /** @param {object} actions play(), pause(), step(d), seek(f), speed(fps), level(t, ms, easing), ... */
  constructor(actions) {
    this.a = actions;
    this.steer = true;
    this.playing = false;
    this.frames = 0;
    this.scrubbing = false;
    this.speedDragging = false;
    this.levelDragging = false;
    this.el = {
      play: $('btn-play'), back: $('btn-step-back'), fwd: $('btn-step-fwd'), scrub: $('scrubber'),
      readout: $('frame-readout'), speed: $('speed'), speedOut: $('speed-readout'), level: $('level'),
      names: $('level-names'), autoCam: $('auto-camera'), autoLevel: $('auto-level'), follow: $('follow'),
      quality: $('quality'), resolution: $('resolution'), shot: $('btn-screenshot'), shotFmt: $('shot-format'),
      reset: $('btn-reset-camera'), strands: $('btn-strands'), note: $('controls-note'), help: $('help'),
      viewLevel: $('view-level'), palette: $('palette'), renderNote: $('render-note'),
      indexed: $('indexed-extent'),
    };
    this.timeline = null; // {frames, frames_estimated, indexing, pending_seek} of the last state
    this.buildLevelNames_();
    this.bind_();
  }

  buildLevelNames_() {
    this.nameButtons = LEVEL_NAMES.map((name, i) => {
      const b = document.createElement('button');
      b.className = 'level-name';
      const long = document.createElement('span');
      long.className = 'long';
      long.textContent = name;
      const short = document.createElement('span');
      short.className = 'short';
      short.textContent = LEVEL_SHORT[i];
      b.append(long, short);
      b.dataset.level = String(i + 1);
      b.title = `Animated transition to ${name} (${i + 1})`;
      b.addEventListener('click', () => this.a.level(i + 1, LEVEL_TRANSITION_MS, 'smooth'));
      this.el.names.append(b);
      return b;
    });
  }

  bind_() {
    const e = this.el;
    e.play.addEventListener('click', () => (this.playing ? this.a.pause() : this.a.play()));
    e.back.addEventListener('click', () => this.a.step(-1));
    e.fwd.addEventListener('click', () => this.a.step(1));
    e.scrub.addEventListener('input', () => {
      this.scrubbing = true;
      this.a.seek(Number(e.scrub.value));
    });
    e.scrub.addEventListener('change', () => {
      this.scrubbing = false;
    });
    e.speed.addEventListener('input', () => {
      this.speedDragging = true;
      const fps = speedFromSlider(Number(e.speed.value) / 1000);
      e.speedOut.textContent = formatSpeed(fps);
      this.a.speed(fps);
    });
    e.speed.addEventListener('change', () => {
      this.speedDragging = false;
    });
    e.level.addEventListener('input', () => {
      this.levelDragging = true;
      this.a.level(Number(e.level.value), 0, 'linear');
    });
    e.level.addEventListener('change', () => {
      this.levelDragging = false;
    });
    e.autoCam.addEventListener('change', () => this.a.autoCamera(e.autoCam.checked));
    e.autoLevel.addEventListener('change', () => this.a.autoLevel(e.autoLevel.checked));
    e.follow.addEventListener('change', () => this.a.follow(e.follow.checked));
    e.quality.addEventListener('change', () => this.a.quality(Number(e.quality.value)));
    e.resolution.addEventListener('change', () => {
      this.a.resolution(Number(e.resolution.value));
      this.showRender_();
    });
    e.palette.addEventListener('change', () => this.a.palette(e.palette.value));
    e.shot.addEventListener('click', () => this.a.screenshot(e.shotFmt.value));
    e.reset.addEventListener('click', () => this.a.resetCamera());
    e.strands.addEventListener('click', () => this.a.toggleStrands());
    $('btn-help').addEventListener('click', () => this.toggleHelp());
    $('btn-help-close').addEventListener('click', () => this.toggleHelp(false));
    e.help.addEventListener('click', (ev) => {
      if (ev.target === e.help) this.toggleHelp(false);
    });
    document.addEventListener('keydown', (ev) => this.onKey_(ev));
  }

  toggleHelp(force) {
    const show = force ?? this.el.help.hidden;
    this.el.help.hidden = !show;
  }

  onKey_(ev) {
    const t = ev.target;
    if (ev.ctrlKey || ev.metaKey) return;
    if (t instanceof HTMLInputElement && t.type === 'text') return;
    if (t instanceof HTMLTextAreaElement) return;
    if (t instanceof HTMLSelectElement) return;
    const k = ev.key;
    if (k === '?') return this.consume_(ev, () => this.toggleHelp());
    if (k === 'Escape') return this.consume_(ev, () => this.toggleHelp(false));
    if (k === 'f' || k === 'F') return this.consume_(ev, () => this.a.fullscreen());
    if (!this.steer) return;
    if (k === ' ') return this.consume_(ev, () => (this.playing ? this.a.pause() : this.a.play()));
    if (k === 'ArrowLeft' && !(t instanceof HTMLInputElement)) return this.consume_(ev, () => this.a.step(ev.shiftKey ? -10 : -1));
    if (k === 'ArrowRight' && !(t instanceof HTMLInputElement)) return this.consume_(ev, () => this.a.step(ev.shiftKey ? 10 : 1));
    if (/^[1-7]$/.test(k)) return this.consume_(ev, () => this.a.level(Number(k), LEVEL_TRANSITION_MS, 'smooth'));
    if (k === '+' || k === '=') return this.consume_(ev, () => this.a.zoom(ZOOM_STEP));
    if (k === '-' || k === '_') return this.consume_(ev, () => this.a.zoom(1 / ZOOM_STEP));
    if (k === 'c' || k === 'C') return this.consume_(ev, () => this.a.autoCamera(!this.el.autoCam.checked));
    if (k === 'r' || k === 'R') return this.consume_(ev, () => this.a.resetCamera());
    return undefined;
  }

  consume_(ev, fn) {
    ev.preventDefault();
    fn();
  }

  /** Enables or locks the steering controls; `note` says why they are locked. */
  setSteer(steer, note) {
    this.steer = steer;
    const e = this.el;
    for (const x of [e.play, e.back, e.fwd, e.scrub, e.speed, e.level, e.autoCam, e.autoLevel, e.follow, e.reset,
      e.quality, e.resolution, e.palette, ...this.nameButtons]) {
      x.disabled = !steer;
      x.title = steer ? x.title.replace(/ — .*$/, '') : `${x.title.replace(/ — .*$/, '')} — ${note}`;
    }
    e.note.hidden = steer;
    e.note.textContent = steer ? '' : note;
    document.getElementById('controls').classList.toggle('locked', !steer);
  }

  /** Shows the frame readout: `frame` is the API's 0-based index; people read 1-based ("frame 10 of 10"). */
  showFrame(frame, step) {
    const e = this.el;
    e.readout.textContent = frameReadout(frame, step, this.timeline);
    e.readout.dataset.frame = String(frame);
    e.readout.dataset.step = String(step ?? '');
    e.scrub.title = e.readout.textContent.replace(/ · step [^·]*/, '');
    e.scrub.setAttribute('aria-valuetext', e.scrub.title);
    if (!this.scrubbing) e.scrub.value = String(frame);
  }

  /** The palette the view is drawn with (the server's `palette` message). */
  showPalette(name) {
    this.el.palette.value = name;
  }

  showRender_() {
    const n = renderNote(Number(this.el.resolution.value), this.playing);
    this.el.renderNote.textContent = n.text;
    this.el.renderNote.title = n.title;
    this.el.renderNote.dataset.preset = this.playing ? 'interactive' : 'full';
  }

  showLevel(level) {
    const e = this.el;
    if (!this.levelDragging) e.level.value = String(level);
    e.viewLevel.textContent = levelLabel(level);
    e.viewLevel.dataset.level = String(level);
    const nearest = Math.round(level);
    this.nameButtons.forEach((b, i) => b.classList.toggle('active', Math.abs(level - (i + 1)) < 1e-3 || i + 1 === nearest && Math.abs(level - nearest) < 0.05));
  }

  /**
   * Reflects a `state` message. The frame readout, the level label and the level slider follow the
   * image on screen (showFrame / showLevel from its header) once there is one: during a transition or
   * playback the state runs ahead of the picture. `imageShown` says whether one is.
   */
  show(s, imageShown = false) {
    const e = this.el;
    this.playing = s.playing;
    this.frames = s.frames;
    e.play.setAttribute('aria-label', s.playing ? 'Pause' : 'Play');
    e.play.dataset.playing = String(s.playing);
    // While indexing, the timeline spans the estimate; the bar under it shows the indexed extent, and
    // a seek beyond it waits there (the readout says so).
    this.timeline = { frames: s.frames, frames_estimated: s.frames_estimated, indexing: s.indexing,
      pending_seek: s.pending_seek };
    e.scrub.max = String(Math.max(0, (s.indexing ? s.frames_estimated : s.frames) - 1));
    e.indexed.hidden = !s.indexing;
    e.indexed.firstElementChild.style.width = `${(100 * s.frames) / Math.max(1, s.frames_estimated)}%`;
    e.indexed.title = `${s.frames.toLocaleString('en-US')} of about ${s.frames_estimated.toLocaleString('en-US')} frames indexed`;
    if (!imageShown) this.showFrame(s.frame, s.step);
    if (!this.speedDragging) {
      e.speed.value = String(Math.round(sliderFromSpeed(Math.max(0.1, s.speed)) * 1000));
      e.speedOut.textContent = formatSpeed(s.speed);
    }
    if (!imageShown) this.showLevel(s.level);
    e.autoCam.checked = s.auto_camera;
    e.autoLevel.checked = s.auto_level;
    e.follow.checked = s.follow;
    this.showRender_();
  }
}
