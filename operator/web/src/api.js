// The one client of operator/API.md. Every state-changing request carries the CSRF token from
// the login reply; every refusal becomes an ApiError with the server's own message, which the
// page shows (nothing is swallowed).

export class ApiError extends Error {
  constructor(status, message, path) {
    super(message);
    this.status = status;
    this.path = path;
  }
}

let csrfToken = null;
const listeners = { error: [], unauthorized: [] };

export function onApiError(fn) {
  listeners.error.push(fn);
}

export function onUnauthorized(fn) {
  listeners.unauthorized.push(fn);
}

function report(err) {
  for (const fn of listeners.error) fn(err);
  if (err.status === 401) for (const fn of listeners.unauthorized) fn(err);
}

async function errorText(res) {
  const text = await res.text();
  try {
    const body = JSON.parse(text);
    if (body && typeof body.error === 'string') return body.error;
  } catch {
    // not JSON: the status line and whatever the body said
  }
  return text.trim() || res.statusText || `HTTP ${res.status}`;
}

/**
 * @param {string} method
 * @param {string} path
 * @param {unknown} [body] sent as JSON
 * @param {{raw?: boolean, quiet?: boolean}} [opts] raw: return the Response; quiet: let the
 *   caller show the error itself
 */
export async function request(method, path, body, opts = {}) {
  const headers = {};
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  if (method !== 'GET' && path !== '/api/login') {
    if (csrfToken) headers['X-CSRF-Token'] = csrfToken;
  }
  let res;
  try {
    res = await fetch(path, {
      method,
      headers,
      body: body === undefined ? undefined : JSON.stringify(body),
      credentials: 'same-origin',
    });
  } catch (e) {
    const err = new ApiError(0, `${method} ${path}: the operator did not answer (${e.message})`, path);
    if (!opts.quiet) report(err);
    throw err;
  }
  if (!res.ok) {
    const err = new ApiError(res.status, `${method} ${path}: ${res.status} ${await errorText(res)}`, path);
    if (!opts.quiet) report(err);
    throw err;
  }
  if (opts.raw) return res;
  if (res.status === 204) return null;
  const type = res.headers.get('Content-Type') ?? '';
  return type.includes('json') ? res.json() : res.text();
}

export const get = (path, opts) => request('GET', path, undefined, opts);
export const post = (path, body, opts) => request('POST', path, body ?? {}, opts);
export const put = (path, body, opts) => request('PUT', path, body, opts);

export async function login(password) {
  const r = await request('POST', '/api/login', { password }, { quiet: true });
  csrfToken = r.csrf_token;
  return r;
}

/** A page reloaded with a live cookie gets its token back; false without a session. */
export async function resumeSession() {
  try {
    const r = await request('GET', '/api/session', undefined, { quiet: true });
    csrfToken = r.csrf_token;
    return true;
  } catch (e) {
    if (e.status === 401) return false;
    throw e;
  }
}

/** After the stream is lost: a 401 means the session is gone (login page); else nothing. */
export async function checkSession() {
  try {
    await request('GET', '/api/session', undefined, { quiet: true });
  } catch (e) {
    if (e.status === 401) for (const fn of listeners.unauthorized) fn(e);
  }
}

export async function logout() {
  await request('POST', '/api/logout');
  csrfToken = null;
}

export function hasSession() {
  return csrfToken !== null;
}

const enc = encodeURIComponent;
export const api = {
  state: () => get('/api/state'),
  maps: () => get('/api/maps'),
  map: (name) => get(`/api/maps/${enc(name)}`),
  saveMap: (map) => put(`/api/maps/${enc(map.name)}`, map),
  preview: (map) => post('/api/maps/preview', map, { quiet: true }),
  importWyp: (name, wyp) => post('/api/maps/import', { name, wyp }),
  mode: (mode, laps) => post('/api/control/mode', laps === undefined ? { mode } : { mode, laps }),
  loadMap: (name) => post('/api/control/load_map', { name }),
  saveRecording: () => post('/api/control/save_recording'),
  drive: (cmd) => post('/api/control/drive', cmd, { quiet: true }),
  stop: () => post('/api/control/stop'),
  joystick: () => get('/api/joystick', { quiet: true }),
  runs: () => get('/api/runs'),
  // A live or killed run has no summary.json yet: the Runs page says so in place, no banner.
  summary: (id) => get(`/api/runs/${enc(id)}/summary`, { quiet: true }),
  series: (id, every) => get(`/api/runs/${enc(id)}/series?every=${every}`),
  scan: (id, index) => get(`/api/runs/${enc(id)}/scans?index=${index}`, { quiet: true }),
  downloadUrl: (id) => `/api/runs/${enc(id)}/download`,
  geojsonUrl: (name) => `/api/maps/${enc(name)}/geojson`,
};

/**
 * Live telemetry (SSE). EventSource reconnects by itself; `onStatus` hears 'open' and 'lost'
 * so the page can grey out what depends on fresh state.
 */
export function subscribe({ onState, onScan, onStatus }) {
  const es = new EventSource('/api/events');
  es.addEventListener('state', (e) => onState?.(JSON.parse(e.data), performance.now() / 1000));
  es.addEventListener('scan', (e) => onScan?.(JSON.parse(e.data)));
  es.onopen = () => onStatus?.('open');
  es.onerror = () => onStatus?.('lost');
  return () => es.close();
}
