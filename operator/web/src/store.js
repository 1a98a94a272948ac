// The live telemetry, subscribed once after login and shared by every page, so switching pages
// neither reopens the stream nor loses the trail.
import { subscribe, checkSession } from './api.js';
import { Trail } from './lib/geometry.js';

const store = {
  state: null, // the latest /api/state body
  received_s: 0, // performance.now() in s when it arrived
  scan: null,
  link: 'closed',
  trail: new Trail(3000, 0.2),
};
const subs = new Set();
let close = null;

function notify(kind) {
  for (const fn of subs) fn(kind, store);
}

export function startLive() {
  if (close) return;
  close = subscribe({
    onState: (s, at_s) => {
      store.state = s;
      store.received_s = at_s;
      if (s.vehicle) store.trail.add(s.vehicle);
      notify('state');
    },
    onScan: (scan) => {
      store.scan = scan;
      notify('scan');
    },
    onStatus: (st) => {
      store.link = st;
      notify('link');
      // EventSource retries by itself, but not past a 401 (an operator restarted without our
      // session): asking for the session shows that as the login page, not a frozen picture.
      if (st === 'lost') checkSession();
    },
  });
}

export function stopLive() {
  close?.();
  close = null;
  store.link = 'closed';
}

/** @param {(kind: 'state'|'scan'|'link', store: object) => void} fn @returns unsubscribe */
export function watch(fn) {
  subs.add(fn);
  return () => subs.delete(fn);
}

export function live() {
  return store;
}
