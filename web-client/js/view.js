// The rendered view: a canvas sized to the viewport in device pixels, JPEG frames decoded in order and
// drawn (then acknowledged), and mouse/touch gestures turned into camera operations.
import { frameMime, MAX_IMAGE_PIXELS } from './protocol.js';
import { CLICK_MAX_MS, CLICK_SLOP_PX, imagePixel } from './pick.js';

const MAX_SIDE = 4096; // the header's u16 allows more; keep renders sane
const RESIZE_DEBOUNCE_MS = 150;
const WHEEL_ZOOM_PER_PIXEL = 0.0015;

export class View {
  /**
   * @param {HTMLElement} el container; @param {HTMLCanvasElement} canvas
   * @param {object} h onResize(w, h), onDrawn(frame), onCamera(op, args), canSteer(),
   *   onPick(x, y, clientX, clientY, shift) (a click: x, y in pixels of the image shown), onPointerDown()
   */
  constructor(el, canvas, h) {
    this.el = el;
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.h = h;
    this.scale = 1;
    this.queue = [];
    this.busy = false;
    this.lastBitmap = null;
    this.drawnCount = 0;
    this.resizeTimer = null;
    this.pending = { orbit: [0, 0], pan: [0, 0], zoom: 1 };
    this.rafPending = false;
    this.pointers = new Map();
    new ResizeObserver(() => this.onResize_()).observe(el);
    window.matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`).addEventListener?.('change', () => this.onResize_());
    this.installGestures_();
    this.applySize_();
  }

  /** Render size in device pixels for the current container, device pixel ratio and resolution scale. */
  targetSize() {
    const r = this.el.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    let f = dpr * this.scale;
    // The server refuses images over MAX_IMAGE_PIXELS: a large hi-DPI window renders a little softer.
    const area = r.width * r.height * f * f;
    const fit = area > MAX_IMAGE_PIXELS ? Math.floor : Math.round;
    if (area > MAX_IMAGE_PIXELS) f *= Math.sqrt(MAX_IMAGE_PIXELS / area);
    const w = Math.max(1, Math.min(MAX_SIDE, fit(r.width * f)));
    const h = Math.max(1, Math.min(MAX_SIDE, fit(r.height * f)));
    return { width: w, height: h };
  }

  setScale(scale) {
    this.scale = scale;
    this.onResize_();
  }

  onResize_() {
    clearTimeout(this.resizeTimer);
    this.resizeTimer = setTimeout(() => {
      const { width, height } = this.applySize_();
      this.h.onResize(width, height);
    }, RESIZE_DEBOUNCE_MS);
  }

  applySize_() {
    const s = this.targetSize();
    if (this.canvas.width !== s.width || this.canvas.height !== s.height) {
      this.canvas.width = s.width;
      this.canvas.height = s.height;
      if (this.lastBitmap) this.paint_(this.lastBitmap);
      else this.clear_();
    }
    return s;
  }

  clear_() {
    this.ctx.fillStyle = '#0b0e13';
    this.ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
  }

  /** Queues a decoded binary stream frame; frames are drawn in arrival order, each acked once drawn. */
  push(frame) {
    this.queue.push(frame);
    if (!this.busy) this.drain_();
  }

  async drain_() {
    this.busy = true;
    while (this.queue.length > 0) {
      const frame = this.queue.shift();
      try {
        const blob = new Blob([frame.payload], { type: frameMime(frame.kind) });
        const bmp = await createImageBitmap(blob);
        if (this.lastBitmap) this.lastBitmap.close();
        this.lastBitmap = bmp;
        this.paint_(bmp);
        this.drawnCount += 1;
        this.h.onDrawn(frame);
      } catch (e) {
        this.h.onDecodeError(frame, e);
      }
    }
    this.busy = false;
  }

  /** Draws the bitmap fitted into the canvas (aspect kept; images normally match the canvas exactly). */
  paint_(bmp) {
    const cw = this.canvas.width;
    const ch = this.canvas.height;
    const s = Math.min(cw / bmp.width, ch / bmp.height);
    const w = bmp.width * s;
    const h = bmp.height * s;
    this.clear_();
    this.ctx.imageSmoothingQuality = 'high';
    this.ctx.drawImage(bmp, (cw - w) / 2, (ch - h) / 2, w, h);
  }

  /** Average luminance spread of the current canvas (used by tests through window.synopset). */
  pixelStats() {
    const { width, height } = this.canvas;
    const data = this.ctx.getImageData(0, 0, width, height).data;
    let min = 255;
    let max = 0;
    let sum = 0;
    const stride = Math.max(4, Math.floor(data.length / 4 / 20000) * 4);
    let n = 0;
    for (let i = 0; i < data.length; i += stride) {
      const y = 0.299 * data[i] + 0.587 * data[i + 1] + 0.114 * data[i + 2];
      min = Math.min(min, y);
      max = Math.max(max, y);
      sum += y;
      n += 1;
    }
    return { min, max, mean: sum / n, width, height };
  }

  // ---- gestures ---------------------------------------------------------------------------

  queueCamera_(op, a, b) {
    if (op === 'zoom') this.pending.zoom *= a;
    else {
      this.pending[op][0] += a;
      this.pending[op][1] += b;
    }
    if (this.rafPending) return;
    this.rafPending = true;
    requestAnimationFrame(() => {
      this.rafPending = false;
      const p = this.pending;
      if (p.orbit[0] || p.orbit[1]) this.h.onCamera('orbit', p.orbit[0], p.orbit[1]);
      if (p.pan[0] || p.pan[1]) this.h.onCamera('pan', p.pan[0], p.pan[1]);
      if (p.zoom !== 1) this.h.onCamera('zoom', p.zoom);
      this.pending = { orbit: [0, 0], pan: [0, 0], zoom: 1 };
    });
  }

  /** Zoom by a factor (> 1 zooms in); used by the keyboard. */
  zoom(factor) {
    this.queueCamera_('zoom', factor);
  }

  /** A click (not a drag) on the image: h.onPick with the image pixel under it. Watchers may pick too. */
  installPick_(shown) {
    let down = null;
    this.el.addEventListener('pointerdown', (e) => {
      down = e.isPrimary && e.button === 0 ? { x: e.clientX, y: e.clientY, t: performance.now() } : null;
      this.h.onPointerDown?.();
    });
    this.el.addEventListener('pointerup', (e) => {
      if (!down || !shown()) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      const quick = performance.now() - down.t <= CLICK_MAX_MS;
      down = null;
      if (moved > CLICK_SLOP_PX || !quick) return;
      const r = this.canvas.getBoundingClientRect();
      const cx = (e.clientX - r.left) * (this.canvas.width / r.width);
      const cy = (e.clientY - r.top) * (this.canvas.height / r.height);
      const { width, height } = shown();
      const px = imagePixel(cx, cy, this.canvas.width, this.canvas.height, width, height);
      if (px) this.h.onPick?.(px.x, px.y, e.clientX, e.clientY, e.shiftKey);
    });
  }

  installGestures_() {
    const el = this.el;
    this.installPick_(() => this.lastBitmap && { width: this.lastBitmap.width, height: this.lastBitmap.height });
    el.addEventListener('contextmenu', (e) => e.preventDefault());
    el.addEventListener('pointerdown', (e) => {
      if (!this.h.canSteer()) return;
      el.setPointerCapture(e.pointerId);
      this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey });
      el.classList.add('dragging');
      el.focus({ preventScroll: true });
    });
    el.addEventListener('pointermove', (e) => {
      const p = this.pointers.get(e.pointerId);
      if (!p) return;
      if (this.pointers.size === 2) {
        this.pinch_(e);
        return;
      }
      const dx = e.clientX - p.x;
      const dy = e.clientY - p.y;
      p.x = e.clientX;
      p.y = e.clientY;
      this.queueCamera_(p.pan || e.shiftKey ? 'pan' : 'orbit', dx, dy);
    });
    const end = (e) => {
      this.pointers.delete(e.pointerId);
      this.pinchDist = null;
      if (this.pointers.size === 0) el.classList.remove('dragging');
    };
    el.addEventListener('pointerup', end);
    el.addEventListener('pointercancel', end);
    el.addEventListener('wheel', (e) => {
      e.preventDefault();
      if (!this.h.canSteer()) return;
      const px = e.deltaMode === 1 ? e.deltaY * 16 : e.deltaMode === 2 ? e.deltaY * 400 : e.deltaY;
      this.queueCamera_('zoom', Math.exp(-px * WHEEL_ZOOM_PER_PIXEL));
    }, { passive: false });
    el.addEventListener('dblclick', () => {
      if (this.h.canSteer()) this.h.onCamera('reset');
    });
  }

  pinch_(e) {
    const p = this.pointers.get(e.pointerId);
    const [a, b] = [...this.pointers.values()];
    const oldMid = [(a.x + b.x) / 2, (a.y + b.y) / 2];
    p.x = e.clientX;
    p.y = e.clientY;
    const dist = Math.hypot(a.x - b.x, a.y - b.y);
    const mid = [(a.x + b.x) / 2, (a.y + b.y) / 2];
    if (this.pinchDist) this.queueCamera_('zoom', dist / this.pinchDist);
    this.queueCamera_('pan', mid[0] - oldMid[0], mid[1] - oldMid[1]);
    this.pinchDist = Math.max(1, dist);
  }
}
