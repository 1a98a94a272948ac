#!/usr/bin/env node
// The browser end-to-end runner (issue 14 item 5): checks what it needs, then runs
// console.e2e.mjs (node's test runner) against the real fsae-sim, fsae-watchdog, fsae-control,
// fsae-basestation and fsae-operator of a build, in Debian's headless Chromium driven by
// playwright-core. Screenshots go to BUILD/e2e-screenshots/, each process's log to
// BUILD/e2e-runs/RUN/.
//   FSAE_BUILD_DIR=build node operator/web/e2e/run.mjs      (default: the repo's build/)
//   FSAE_CHROMIUM=/usr/bin/chromium                         (default)
// Exit 77 (CTest's SKIP_RETURN_CODE) with the reason when fsae-operator or Chromium is missing.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { execFileSync } from 'node:child_process';

export const SKIP = 77;
const here = path.dirname(fileURLToPath(import.meta.url));
const web = path.resolve(here, '..');
const repo = path.resolve(web, '../..');
const build = path.resolve(process.env.FSAE_BUILD_DIR ?? path.join(repo, 'build'));
const chromium = process.env.FSAE_CHROMIUM ?? '/usr/bin/chromium';

function skip(why) {
  console.log(`e2e: SKIPPED: ${why}`);
  process.exit(SKIP);
}

function fail(why) {
  console.error(`e2e: cannot run: ${why}`);
  process.exit(2);
}

if (!fs.existsSync(chromium)) skip(`no Chromium at ${chromium} (scripts/setup installs Debian's chromium)`);
const needed = ['fsae-operator', 'fsae-sim', 'fsae-control', 'fsae-watchdog', 'fsae-basestation'];
for (const name of needed) {
  const exe = path.join(build, 'bin', name);
  if (!fs.existsSync(exe)) {
    if (name === 'fsae-operator') skip(`${exe} is missing: the console's tests need the operator (build the fsae-operator target)`);
    fail(`${exe} is missing (build the ${name} target)`);
  }
}
if (!fs.existsSync(path.join(web, 'node_modules', 'playwright-core'))) {
  fail(`${web}/node_modules has no playwright-core: run scripts/web (npm ci)`);
}
// A missing dist/ is built here (offline: vite needs nothing but node_modules); scripts/web
// rebuilds it after a change to the sources.
if (!fs.existsSync(path.join(web, 'dist', 'index.html'))) {
  console.log('e2e: building the console (vite build)');
  execFileSync('npm', ['run', '--silent', 'build'], { cwd: web, stdio: 'inherit' });
}

process.env.FSAE_E2E_BUILD = build;
process.env.FSAE_E2E_REPO = repo;
process.env.FSAE_E2E_WEB_ROOT = path.join(web, 'dist');
process.env.FSAE_E2E_CHROMIUM = chromium;
await import('./console.e2e.mjs');
