// Helpers of the browser tests (e2e.test.mjs, compare.test.mjs).
import { createServer } from 'node:net';

/** A free loopback TCP port. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

/**
 * `until(what, fn, ms)`: calls fn every 200 ms until it returns something truthy (returned) or `ms`
 * pass (thrown, with fn's last answer or error and the tail of `log()`, the server's output).
 */
export function untilWith(defaultMs, log) {
  return async function until(what, fn, ms = defaultMs) {
    const end = Date.now() + ms;
    let last;
    for (;;) {
      try {
        last = await fn();
        if (last) return last;
      } catch (e) {
        last = e;
      }
      if (Date.now() > end) {
        throw new Error(`timed out after ${ms / 1000} s waiting for ${what} (last: ${last})\n--- server log:\n${log().slice(-4000)}`);
      }
      await new Promise((r) => setTimeout(r, 200));
    }
  };
}
