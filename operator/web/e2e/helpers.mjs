// What the browser tests share: the browser, screenshots, the page's fields, and a page on
// another origin for the cross-site tests.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { chromium } from 'playwright-core';

export async function launch(executablePath) {
  // --no-sandbox: CI runs as root, where Chromium's sandbox refuses to start.
  return chromium.launch({ executablePath, headless: true, args: ['--no-sandbox', '--disable-gpu'] });
}

export class Shots {
  constructor(dir) {
    this.dir = dir;
    this.n = 0;
    fs.mkdirSync(dir, { recursive: true });
  }

  async take(page, name) {
    this.n += 1;
    const file = path.join(this.dir, `${String(this.n).padStart(2, '0')}-${name.replace(/[^a-z0-9]+/gi, '-').toLowerCase()}.png`);
    await page.screenshot({ path: file, fullPage: true }).catch(() => {});
    return file;
  }
}

/** The text of a fields() cell on the current page. */
export async function field(page, key) {
  return (await page.locator(`[data-field="${key}"]`).first().textContent())?.trim() ?? '';
}

/** "12.3, -4.5 m" -> {east_m, north_m} */
export function parsePosition(text) {
  const m = /(-?\d+(?:\.\d+)?),\s*(-?\d+(?:\.\d+)?)/.exec(text);
  if (!m) throw new Error(`no position in '${text}'`);
  return { east_m: Number(m[1]), north_m: Number(m[2]) };
}

/**
 * A page on another origin of this machine (another port of 127.0.0.1: same site, other
 * origin, so a SameSite=Strict cookie still goes along and only the operator's Origin and
 * CSRF checks stand between it and the car).
 */
export function crossSiteServer(target) {
  const html = `<!doctype html><title>elsewhere</title><script>
    window.forge = async (path, body) => {
      try {
        const r = await fetch(${JSON.stringify(target)} + path, { method: 'POST', credentials: 'include',
          headers: { 'Content-Type': 'text/plain' }, body: JSON.stringify(body) });
        return 'answered ' + r.status;
      } catch (e) { return 'blocked: ' + e.message; }
    };
  </script>`;
  const server = http.createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html' });
    res.end(html);
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => resolve({ url: `http://127.0.0.1:${server.address().port}/`, close: () => server.close() }));
  });
}

/** The operator's API from node, with a browser context's session cookie when given. */
export async function apiFetch(origin, method, p, { cookie, token, originHeader, body } = {}) {
  const headers = { 'Content-Type': 'application/json' };
  if (cookie) headers.Cookie = cookie;
  if (token) headers['X-CSRF-Token'] = token;
  if (originHeader) headers.Origin = originHeader;
  const r = await fetch(origin + p, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const text = await r.text();
  let json = null;
  try {
    json = JSON.parse(text);
  } catch {
    // not JSON
  }
  return { status: r.status, json, text, headers: r.headers };
}
