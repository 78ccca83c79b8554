// WebSocket connection to /ws?dataset=ID&session=NAME with automatic reconnection (exponential back-off).
// Emits decoded messages; never throws into the page: protocol errors are reported through onProtocolError.
import { decodeFrame, decodeServerText, ProtocolError } from './protocol.js';

const BACKOFF_MIN_MS = 500;
const BACKOFF_MAX_MS = 8000;

/** Builds the WebSocket URL relative to the page (works behind a path prefix and with https → wss). */
export function wsUrl(pageHref, dataset, session) {
  const url = new URL('ws', pageHref);
  url.protocol = url.protocol === 'https:' ? 'wss:' : 'ws:';
  url.search = '';
  url.searchParams.set('dataset', dataset);
  if (session) url.searchParams.set('session', session);
  url.hash = '';
  return url.toString();
}

export class Connection {
  /**
   * @param {string} url WebSocket URL
   * @param {object} handlers onOpen(isReconnect), onJson(msg), onFrame(frame), onStatus(state, text),
   *   onProtocolError(err)
   */
  constructor(url, handlers) {
    this.url = url;
    this.h = handlers;
    this.ws = null;
    this.attempt = 0;
    this.opens = 0;
    this.timer = null;
    this.closedByUs = false;
  }

  start() {
    this.closedByUs = false;
    this.open_();
  }

  /** Closes for good (no reconnect). */
  stop() {
    this.closedByUs = true;
    clearTimeout(this.timer);
    if (this.ws) this.ws.close(1000, 'client closed');
  }

  /** Closes for good after the server refused this connection (unknown dataset, ...): no reconnect. */
  refuse(text) {
    this.closedByUs = true;
    this.refused = true;
    clearTimeout(this.timer);
    this.h.onStatus('failed', text);
    if (this.ws) this.ws.close(1000, 'refused');
  }

  /** Drops the socket as if the network failed; the client reconnects (used by tests and "retry now"). */
  drop() {
    if (this.ws) this.ws.close(4000, 'client dropped');
  }

  get isOpen() {
    return this.ws !== null && this.ws.readyState === WebSocket.OPEN;
  }

  /** Sends a JSON text; returns false when not connected (the message is dropped, state resyncs on open). */
  send(text) {
    if (!this.isOpen) return false;
    this.ws.send(text);
    return true;
  }

  open_() {
    clearTimeout(this.timer);
    if (this.refused) return;
    this.h.onStatus(this.opens === 0 ? 'connecting' : 'reconnecting', this.opens === 0 ? 'connecting…' : 'reconnecting…');
    let ws;
    try {
      ws = new WebSocket(this.url);
    } catch (e) {
      this.h.onStatus('failed', `cannot connect: ${e.message}`);
      return;
    }
    ws.binaryType = 'arraybuffer';
    this.ws = ws;
    ws.onopen = () => {
      if (this.refused) {
        ws.close(1000, 'refused');
        return;
      }
      const reconnect = this.opens > 0;
      this.opens += 1;
      this.attempt = 0;
      this.h.onStatus('open', 'connected');
      this.h.onOpen(reconnect);
    };
    ws.onmessage = (ev) => this.dispatch_(ev.data);
    ws.onclose = (ev) => {
      if (this.ws !== ws) return;
      this.ws = null;
      if (this.closedByUs) {
        if (!this.refused) this.h.onStatus('closed', 'disconnected');
        return;
      }
      this.attempt += 1;
      const delay = Math.min(BACKOFF_MAX_MS, BACKOFF_MIN_MS * 2 ** (this.attempt - 1));
      const why = ev.reason ? `: ${ev.reason}` : ev.code && ev.code !== 1006 ? ` (code ${ev.code})` : '';
      this.h.onStatus('reconnecting', `connection lost${why}; retrying in ${(delay / 1000).toFixed(1)} s`);
      this.timer = setTimeout(() => this.open_(), delay);
    };
    ws.onerror = () => {}; // onclose follows and reports
  }

  dispatch_(data) {
    try {
      if (typeof data === 'string') this.h.onJson(decodeServerText(data));
      else this.h.onFrame(decodeFrame(data));
    } catch (e) {
      if (e instanceof ProtocolError) this.h.onProtocolError(e);
      else throw e;
    }
  }
}
