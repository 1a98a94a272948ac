// Issue 14 item 5 in a real browser, against the real processes: log in; see the car move on
// the map; record a lap as a map; move a waypoint, save, reload and see it; start an
// autonomous run and see the state change; press the console's stop and see the car brake in
// the simulator's truth; open a run's plots; bad logins and forged cross-site requests
// refused. One rig for the whole file, so the steps run in order (node:test runs a file's
// tests one after another).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { Rig, waitFor } from './rig.mjs';
import { launch, Shots, field, parsePosition, crossSiteServer, apiFetch } from './helpers.mjs';

const build = process.env.FSAE_E2E_BUILD;
const runDir = path.join(build, 'e2e-runs', `${new Date().toISOString().replace(/[:.]/g, '-')}-${process.pid}`);
const shots = new Shots(path.join(build, 'e2e-screenshots'));
const password = crypto.randomBytes(12).toString('base64url');
// paper-loop.toml: two 60 m straights joined by two 10 m radius half-turns.
const LAP_M = 2 * 60 + 2 * Math.PI * 10;
const RECORD_SPEED_MPS = 6;
const rig = new Rig({ bin: path.join(build, 'bin'), repo: process.env.FSAE_E2E_REPO, runDir, webRoot: process.env.FSAE_E2E_WEB_ROOT });
let browser;
let context;
let page;
let recorded = null; // the map name the recording was saved as

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const go = (hash) => page.evaluate((h) => (location.hash = h), hash);
const cookieHeader = async () => (await context.cookies()).map((c) => `${c.name}=${c.value}`).join('; ');

before(async () => {
  fs.mkdirSync(runDir, { recursive: true });
  await rig.start(password);
  browser = await launch(process.env.FSAE_E2E_CHROMIUM);
  context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  page = await context.newPage();
  page.on('console', (m) => m.type() === 'error' && fs.appendFileSync(path.join(runDir, 'browser-console.log'), `${m.text()}\n`));
});

after(async () => {
  await browser?.close();
  await rig.stop();
  console.log(`e2e: screenshots in ${shots.dir}, logs in ${runDir}`);
});

afterEach(async (t) => {
  if (page) console.log(`e2e: screenshot ${await shots.take(page, t.name)}`);
});

// Time from navigation to the login form, in a fresh context each time (an empty cache: a first
// visit). A printed figure (issue 14: <= 1 s on loopback), never an assertion: it is timed.
async function firstLoadMs(times) {
  const ms = [];
  for (let i = 0; i < times; ++i) {
    const fresh = await browser.newContext();
    const p = await fresh.newPage();
    const t0 = Date.now();
    await p.goto(rig.origin + '/');
    await p.locator('#password').waitFor();
    ms.push(Date.now() - t0);
    await fresh.close();
  }
  return ms.sort((a, b) => a - b);
}

test('a wrong password is refused with its 401 shown, the right one logs in', async () => {
  const t0 = Date.now();
  await page.goto(rig.origin + '/');
  await page.locator('#password').waitFor();
  const cold_ms = Date.now() - t0;
  const fresh = await firstLoadMs(5);
  console.log(`e2e: first page load to the login form: browser's first ${cold_ms} ms; ` +
    `5 fresh contexts median ${fresh[2]} ms, max ${fresh[4]} ms (target <= 1000 ms on loopback)`);
  await page.fill('#password', password + 'x');
  await page.click('#login-button');
  await page.locator('#login-error', { hasText: '401' }).waitFor({ timeout: 10000 });
  await page.fill('#password', password);
  await page.click('#login-button');
  await page.locator('header#top:not([hidden])').waitFor({ timeout: 10000 });
  await page.locator('#live-map').waitFor();
  const cookie = (await context.cookies()).find((c) => c.name === 'fsae_session');
  assert.ok(cookie, 'the session cookie is set');
  assert.equal(cookie.httpOnly, true);
  assert.equal(cookie.sameSite, 'Strict');
});

test('no session: every /api/ path is 401; forged cross-site requests change nothing', async () => {
  for (const [method, p] of [['GET', '/api/state'], ['GET', '/api/maps'], ['GET', '/api/runs'], ['POST', '/api/control/stop']]) {
    const r = await apiFetch(rig.origin, method, p, { originHeader: rig.origin, body: method === 'POST' ? {} : undefined });
    assert.equal(r.status, 401, `${method} ${p} without a session answered ${r.status}`);
  }
  const cookie = await cookieHeader();
  const { json } = await apiFetch(rig.origin, 'GET', '/api/session', { cookie });
  const token = json.csrf_token;
  const noToken = await apiFetch(rig.origin, 'POST', '/api/control/stop', { cookie, originHeader: rig.origin, body: {} });
  assert.equal(noToken.status, 403, `no CSRF token: ${noToken.status} ${noToken.text}`);
  assert.ok(noToken.json?.error, 'the refusal says what was wrong');
  const badToken = await apiFetch(rig.origin, 'POST', '/api/control/stop', { cookie, token: token + 'x', originHeader: rig.origin, body: {} });
  assert.equal(badToken.status, 403, `a wrong CSRF token: ${badToken.status}`);
  const elsewhere = await apiFetch(rig.origin, 'POST', '/api/control/stop', { cookie, token, originHeader: 'http://evil.example', body: {} });
  assert.equal(elsewhere.status, 403, `a foreign Origin with the right token: ${elsewhere.status}`);

  // A page on another origin of this machine, in the same browser as the logged-in console.
  const before_mode = (await apiFetch(rig.origin, 'GET', '/api/state', { cookie })).json.vehicle.car_mode;
  assert.notEqual(before_mode, 'stopped');
  const site = await crossSiteServer(rig.origin);
  const evil = await context.newPage();
  try {
    await evil.goto(site.url);
    const said = await evil.evaluate(() => window.forge('/api/control/stop', {}));
    console.log(`e2e: the cross-site POST: ${said}`);
    await sleep(1000);
    const mode = (await apiFetch(rig.origin, 'GET', '/api/state', { cookie })).json.vehicle.car_mode;
    assert.equal(mode, before_mode, 'the forged stop changed the car mode');
  } finally {
    await evil.close();
    site.close();
  }
});

test('the car moves on the live map while the simulated driver drives a recording', async () => {
  await rig.toDriving();
  await go('#/drive');
  await page.click('#record-start');
  await page.locator('#drive-reply', { hasText: 'control:' }).waitFor({ timeout: 10000 });
  assert.match(rig.simCtl('driver', 'on', String(RECORD_SPEED_MPS)), /^ok/);
  await go('#/live');
  await page.locator('#live-map').waitFor();
  await waitFor(async () => (await field(page, 'car_mode')) === 'record', 10, 'car mode record on the live page');
  const a = parsePosition(await field(page, 'position'));
  const ta = rig.truth();
  await sleep(2000);
  const b = parsePosition(await field(page, 'position'));
  const tb = rig.truth();
  const moved_m = Math.hypot(b.east_m - a.east_m, b.north_m - a.north_m);
  // 2 s at the driver's 6 m/s is 12 m; a quarter of it allows for the pull-away.
  assert.ok(moved_m >= 3, `the car moved ${moved_m.toFixed(2)} m on the page in 2 s`);
  // Control's frame has its own origin (the truth's is the scenario's datum), so compare
  // displacements: the page's against the simulator's over the same 2 s. The page lags by
  // an SSE period and the truth file by its buffer: 1 m at 6 m/s, plus GPS error.
  const truth_m = Math.hypot(tb.east_m - ta.east_m, tb.north_m - ta.north_m);
  assert.ok(Math.abs(moved_m - truth_m) < 3, `the page moved ${moved_m.toFixed(2)} m, the truth ${truth_m.toFixed(2)} m`);
});

test('a recorded lap is saved as a map in the store', async () => {
  await page.evaluate(() => window.fsaeConsole?.drawLatency_ms.splice(0));
  let driven_m = 0;
  let last = rig.truth();
  await waitFor(() => {
    const t = rig.truth();
    driven_m += Math.hypot(t.east_m - last.east_m, t.north_m - last.north_m);
    last = t;
    return driven_m >= LAP_M;
  }, (3 * LAP_M) / RECORD_SPEED_MPS, `a lap of ${LAP_M.toFixed(0)} m driven (supervisor ${JSON.stringify(rig.supervisor())})`);
  const drawn = (await page.evaluate(() => window.fsaeConsole?.drawLatency_ms.slice() ?? [])).sort((x, y) => x - y);
  const pct = (q) => drawn[Math.min(drawn.length - 1, Math.floor(q * drawn.length))]?.toFixed(1);
  console.log(`e2e: state written -> drawn on the live page over the lap: ${drawn.length} states, p50 ${pct(0.5)} ms, p99 ${pct(0.99)} ms, max ${pct(1)} ms (target p99 <= 100 ms)`);
  await go('#/drive');
  await page.click('#record-save');
  const reply = await page.locator('#drive-reply', { hasText: 'saved recording as' }).textContent({ timeout: 15000 });
  recorded = /saved recording as (\S+)/.exec(reply)[1];
  rig.simCtl('driver', 'off');
  await page.click('#record-stop');
  const maps = await page.evaluate(() => fetch('/api/maps').then((r) => r.json()));
  const entry = maps.find((m) => m.name === recorded);
  assert.ok(entry, `${recorded} is listed in ${JSON.stringify(maps.map((m) => m.name))}`);
  assert.ok(entry.waypoints >= 10, `the recording has ${entry.waypoints} waypoints`);
});

test('a waypoint moved in the editor is saved and still there after a reload', async () => {
  assert.ok(recorded, 'needs the recorded map');
  const edited = `${recorded}-edited`;
  await go(`#/editor?map=${recorded}`);
  await page.locator('.handle.waypoint').nth(5).waitFor({ timeout: 10000 });
  await page.fill('#editor-name', edited);
  await page.dispatchEvent('#editor-name', 'change');
  const pickFive = async () => {
    await page.fill('#editor-pick', '5');
    await page.dispatchEvent('#editor-pick', 'change');
    return page.locator('#editor-selected p', { hasText: 'Waypoint 5 at' }).textContent({ timeout: 5000 });
  };
  const before_drag = await pickFive();
  // Move-only: a press that a loaded browser does not turn into a drag (seen once in ~20 runs
  // with the load average at 8) then adds nothing, and the drag is tried again.
  await page.selectOption('#editor-tool', 'select');
  let where = before_drag;
  for (let attempt = 1; attempt <= 3 && where === before_drag; ++attempt) {
    if (attempt > 1) await pickFive(); // the stray press may have selected another handle
    // The selected handle is drawn on top, so the press lands on it even among dense waypoints.
    const box = await page.locator('.handle.waypoint.selected').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    // Leaflet moves a dragged marker on animation frames: a drag at a hand's pace lets frames
    // run between the moves (one burst of moves on a loaded machine ended before any frame).
    for (let k = 1; k <= 8; ++k) {
      await page.mouse.move(box.x + box.width / 2 + 5 * k, box.y + box.height / 2 + 1.25 * k);
      await sleep(50);
    }
    await sleep(100);
    await page.mouse.up();
    if (attempt > 1) console.log(`e2e: the waypoint drag took ${attempt} presses`);
    where = await page.locator('#editor-selected p', { hasText: 'Waypoint 5 at' }).textContent({ timeout: 5000 }).catch(() => before_drag);
  }
  assert.notEqual(where, before_drag, 'the drag moved waypoint 5');
  await page.click('#editor-save');
  await page.locator('#editor-status', { hasText: `saved ${edited}` }).waitFor({ timeout: 10000 });
  const original = await page.evaluate((n) => fetch(`/api/maps/${n}`).then((r) => r.json()), recorded);

  // A reload, not only a new hash: a hash change remounts the editor in the same document, and a
  // pick made while the old page's handles were still drawn was lost when the map arrived (CI,
  // 2026-12-21). In the reloaded page the name is the map's only once the map is in.
  await page.goto(`${rig.origin}/#/editor?map=${edited}`);
  await page.reload();
  await page.waitForFunction((n) => document.querySelector('#editor-name')?.value === n, edited, { timeout: 10000 });
  await page.locator('.handle.waypoint').nth(5).waitFor({ timeout: 10000 });
  const after_reload = await pickFive();
  assert.equal(after_reload, where, 'the moved waypoint came back where it was saved');
  const saved = await page.evaluate((n) => fetch(`/api/maps/${n}`).then((r) => r.json()), edited);
  const d_m = Math.hypot(saved.waypoints[5].east_m - original.waypoints[5].east_m, saved.waypoints[5].north_m - original.waypoints[5].north_m);
  assert.ok(d_m > 0.5, `waypoint 5 moved ${d_m.toFixed(2)} m in the store`);
  await page.locator('#editor-map .leaflet-overlay-pane canvas').first().waitFor(); // the preview's spline
});

test('an autonomous run starts from the console and the state changes', async () => {
  assert.ok(recorded, 'needs the recorded map');
  await waitFor(() => rig.truth().speed_mps < 0.2, 30, 'standstill after the recording');
  await rig.toDriving();
  await go('#/drive');
  await page.locator('#no-arm', { hasText: 'cannot arm' }).waitFor();
  await page.locator(`#drive-map option[value="${recorded}"]`).waitFor({ state: 'attached', timeout: 10000 });
  await page.selectOption('#drive-map', recorded);
  await page.click('#load-map');
  await page.locator('#drive-reply', { hasText: 'control:' }).waitFor({ timeout: 10000 });
  await page.fill('#drive-laps', '1');
  await page.click('#auto-start');
  await page.locator('#drive-reply', { hasText: 'control:' }).waitFor({ timeout: 10000 });
  await waitFor(async () => (await field(page, 'car_mode')) === 'autonomous', 10, 'car mode autonomous on the page');
  await waitFor(() => rig.truth().speed_mps > 2, 20, `the car driving itself (truth ${JSON.stringify(rig.truth())})`);
});

test("the console's stop brakes the car in the simulator's truth", async () => {
  await page.locator('#stop:not([disabled])').waitFor({ timeout: 5000 });
  // A stop of a car already at rest proves nothing: the car must still be driving itself.
  await waitFor(() => rig.truth().speed_mps > 1, 10, `the car moving before the stop (truth ${JSON.stringify(rig.truth())})`);
  const v0 = rig.truth().speed_mps;
  const t0 = Date.now();
  await page.click('#stop');
  await waitFor(() => rig.truth().brake_frac > 0.1, 3, 'the brake in the truth');
  const brake_ms = Date.now() - t0;
  await waitFor(() => rig.truth().speed_mps < 0.2, 30, `standstill from ${v0.toFixed(1)} m/s`);
  console.log(`e2e: console STOP at ${v0.toFixed(1)} m/s: brake in the truth after ${brake_ms} ms, standstill after ${Date.now() - t0} ms (polled every 100 ms)`);
  await waitFor(async () => (await field(page, 'car_mode')) === 'stopped', 5, 'car mode stopped on the page');
});

test("a run's plots and lidar scrubber open on the Runs page", async () => {
  await go('#/runs');
  await page.locator('#runs-list tr[data-run]').first().waitFor({ timeout: 10000 });
  await page.locator('#runs-list tr[data-run] .open-run').last().click();
  await waitFor(async () => (await page.locator('#run-charts .uplot').count()) >= 5, 20, 'five plots');
  await page.locator('#scan-index').waitFor();
  // The scrubber: the first scan drawn, then the slider dragged to the last and that scan shown.
  const scanInfo = () => page.locator('#scan-info').textContent();
  await waitFor(async () => /^#0 of \d+/.test(await scanInfo()), 20, 'scan 0 drawn in the lidar viewer');
  const count = Number((await scanInfo()).match(/^#0 of (\d+)/)[1]);
  assert.ok(count > 1, `the run has ${count} scans`);
  await page.locator('#scan-index').evaluate((el, k) => {
    el.value = String(k);
    el.dispatchEvent(new Event('input'));
  }, count - 1);
  await waitFor(async () => (await scanInfo()).startsWith(`#${count - 1} of `), 20, `scan ${count - 1} drawn after scrubbing`);
  const href = await page.locator('#runs-list tr[data-run] a[download]').last().getAttribute('href');
  const tar = await page.evaluate((u) => fetch(u).then((r) => r.status), href);
  assert.equal(tar, 200, `the run's download answered ${tar}`);
});

test('login is rate-limited: repeated wrong passwords get 429 with Retry-After, shown on the page', async () => {
  let r;
  for (let i = 0; i < 20; ++i) {
    r = await apiFetch(rig.origin, 'POST', '/api/login', { originHeader: rig.origin, body: { password: 'wrong' } });
    if (r.status === 429) break;
    assert.equal(r.status, 401, `a wrong password answered ${r.status}`);
  }
  assert.equal(r.status, 429, 'no 429 after 20 wrong passwords');
  assert.ok(Number(r.headers.get('retry-after')) > 0, 'Retry-After is given');
  const fresh = await browser.newContext();
  const p = await fresh.newPage();
  await p.goto(rig.origin + '/');
  await p.fill('#password', 'wrong');
  await p.click('#login-button');
  await waitFor(async () => (await p.locator('#login-error').textContent()).trim(), 10, 'the login error shown');
  assert.match(await p.locator('#login-error').textContent(), /429/);
  console.log(`e2e: screenshot ${await shots.take(p, 'rate-limited login')}`);
  await fresh.close();
});
