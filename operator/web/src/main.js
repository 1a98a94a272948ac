// The console's shell: login, a hash router over the four pages, and the error banner that
// shows every refusal the operator sends (operator/API.md: every 4xx names what was wrong).
import './style.css';
import { logout, onApiError, onUnauthorized, resumeSession, hasSession } from './api.js';
import { startLive, stopLive } from './store.js';
import { mountLogin } from './pages/login.js';

// The pages (and Leaflet and uPlot with them) load after login, each its own chunk: the login
// form needs none of them, so the first page load is only this shell.
const pages = {
  live: () => import('./pages/live.js').then((m) => m.mountLive),
  editor: () => import('./pages/editor.js').then((m) => m.mountEditor),
  drive: () => import('./pages/drive.js').then((m) => m.mountDrive),
  runs: () => import('./pages/runs.js').then((m) => m.mountRuns),
};
const app = document.getElementById('app');
const top = document.getElementById('top');
const errorsEl = document.getElementById('errors');
let unmount = null;

const ERROR_SHOWN_MS = 8000;
onApiError((err) => {
  const item = document.createElement('div');
  item.className = 'error-item';
  item.textContent = err.message;
  errorsEl.append(item);
  setTimeout(() => item.remove(), ERROR_SHOWN_MS);
});
onUnauthorized(() => {
  if (location.hash !== '#/login') showLogin();
});

/** '#/editor?map=lap1' -> {page: 'editor', params: {map: 'lap1'}} */
function parseHash() {
  const [path, query] = location.hash.replace(/^#\/?/, '').split('?');
  return { page: path || 'live', params: Object.fromEntries(new URLSearchParams(query ?? '')) };
}

function mount(fn, ...args) {
  unmount?.();
  app.replaceChildren();
  unmount = fn(app, ...args);
}

// The newest route() or showLogin(): a route() whose chunk arrives after another gives way.
let routing = 0;

function showLogin() {
  ++routing;
  stopLive();
  top.hidden = true;
  mount(mountLogin, {
    onLoggedIn: () => {
      // A changed hash routes through hashchange; routing here too would mount the page twice.
      if (location.hash === '#/login' || location.hash === '') location.hash = '#/live';
      else route();
    },
  });
}

async function route() {
  const { page, params } = parseHash();
  if (!hasSession() || page === 'login') return showLogin();
  const load = pages[page];
  if (!load) {
    location.hash = '#/live';
    return;
  }
  const mine = ++routing;
  top.hidden = false;
  for (const a of top.querySelectorAll('a')) a.classList.toggle('active', a.dataset.page === page);
  startLive();
  let fn;
  try {
    fn = await load();
  } catch (err) {
    errorsEl.append(Object.assign(document.createElement('div'), {
      className: 'error-item', textContent: `the ${page} page did not load: ${err.message}`,
    }));
    return;
  }
  if (mine !== routing || !hasSession()) return;
  document.body.dataset.page = page;
  mount(fn, params);
}

document.getElementById('logout').onclick = async () => {
  await logout().catch(() => {});
  showLogin();
};
window.addEventListener('hashchange', route);

resumeSession().then(
  (ok) => (ok ? route() : showLogin()),
  () => showLogin(),
);
