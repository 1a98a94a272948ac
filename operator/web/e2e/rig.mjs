// The car as processes for the browser tests: fsae-sim, fsae-watchdog, fsae-control,
// fsae-basestation (headless, keys from a pipe) and fsae-operator on one generated set of
// settings (ports, shm names, key, directories), as tests/mission/run_settings.cpp does for the
// mission. Arming goes through the supervisor's real sequence: the simulator's arm button and
// the base station's keys; the console itself can never arm (operator/API.md).
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Polls `fn` every `every_ms` until it returns truthy or `limit_s` passes; returns its value. */
export async function waitFor(fn, limit_s, what, every_ms = 100) {
  const end = Date.now() + limit_s * 1000;
  let last;
  for (;;) {
    try {
      last = await fn();
      if (last) return last;
    } catch (e) {
      last = e;
    }
    if (Date.now() > end) throw new Error(`timed out after ${limit_s} s waiting for ${what} (last: ${last instanceof Error ? last.message : JSON.stringify(last)})`);
    await sleep(every_ms);
  }
}

export function freePort(kind = 'tcp') {
  return new Promise((resolve, reject) => {
    if (kind === 'udp') {
      import('node:dgram').then(({ default: dgram }) => {
        const s = dgram.createSocket('udp4');
        s.bind(0, '127.0.0.1', () => {
          const { port } = s.address();
          s.close(() => resolve(port));
        });
      }, reject);
      return;
    }
    const srv = net.createServer();
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => resolve(port));
    });
    srv.on('error', reject);
  });
}

// The arming sequence shortened as tests/safety/fast_arming.hpp does (the 5 s in Ready stays).
const FAST_ARMING = {
  arm_debounce_s: '0.01', arm_hold_s: '0.05', relay_settle_s: '0.01',
  arm_confirm_s: '0.05', arm_settle_s: '0.05', release_settle_s: '0.05',
};
// The whole-car tests' relaxed timeouts (watchdog control timeout, read-back debounce, the
// simulated hardware watchdog), from their one source, which says why (tests/mission and
// tests/operator read it too): each program's { key: value } pairs.
const RELAXED = JSON.parse(fs.readFileSync(new URL('../../../tests/support/relaxed_timeouts.json', import.meta.url), 'utf8'));
const relaxedSets = (program) => {
  if (!RELAXED[program]) throw new Error(`tests/support/relaxed_timeouts.json: no table for program '${program}'`);
  return Object.entries(RELAXED[program]).flatMap(([k, v]) => ['--set', `${k}=${v}`]);
};
const READY_DWELL_MS = 5050; // the rule's 5 s in Ready before GO, as car_rig.cpp waits

export class Rig {
  /**
   * @param {{bin: string, repo: string, runDir: string, webRoot: string, scenario?: string}} o
   */
  constructor(o) {
    this.bin = o.bin;
    this.repo = o.repo;
    this.dir = o.runDir;
    this.webRoot = o.webRoot;
    this.scenario = o.scenario ?? path.join(o.repo, 'config/scenarios/paper-loop.toml');
    this.children = new Map();
    const tag = `${Date.now()}_${process.pid}`;
    this.shm = { safety: `/fsae_e2e_safety_${tag}`, control: `/fsae_e2e_control_${tag}`, gpio: `/fsae_e2e_gpio_${tag}` };
  }

  exe(name) {
    return path.join(this.bin, name);
  }

  log(name) {
    return path.join(this.dir, `${name}.log`);
  }

  run(name, args, { stdin = 'ignore' } = {}) {
    const out = fs.openSync(this.log(name), 'a');
    const child = spawn(this.exe(name), args, { stdio: [stdin, out, out], cwd: this.repo });
    fs.closeSync(out);
    child.on('exit', (code, sig) => fs.appendFileSync(this.log(name), `\n[e2e] ${name} exited (${code ?? sig})\n`));
    this.children.set(name, child);
    return child;
  }

  tail(name, chars = 1500) {
    try {
      const s = fs.readFileSync(this.log(name), 'utf8');
      return s.slice(-chars);
    } catch {
      return '(no log)';
    }
  }

  alive(name) {
    const c = this.children.get(name);
    return c && c.exitCode === null && c.signalCode === null;
  }

  /** @param {string|null} password null: no operator (the rig alone, for its own check) */
  async start(password) {
    fs.mkdirSync(path.join(this.dir, 'sim'), { recursive: true });
    this.mapDir = path.join(this.dir, 'maps');
    this.runRoot = path.join(this.dir, 'control-runs');
    fs.mkdirSync(this.mapDir, { recursive: true });
    fs.mkdirSync(this.runRoot, { recursive: true });
    this.keyFile = path.join(this.dir, 'heartbeat.key');
    execFileSync(this.exe('fsae-basestation'), ['keygen', this.keyFile]);
    this.watchdogPort = await freePort('udp');
    this.httpPort = await freePort('tcp');
    this.origin = `http://127.0.0.1:${this.httpPort}`;

    const simDir = path.join(this.dir, 'sim');
    this.simDir = simDir;
    // The simulated hardware watchdog and the control timeout relaxed as in the mission's
    // functional run (RELAXED above): a trip that says nothing about the console under test.
    // The simulated Arduino's command timeout too (its [lowlevel] table, which --set does not
    // reach): a start-up stall of control's writer past 0.5 s latched ER5 at sim time 2.76 s in
    // one CI run, and the firmware keeps that e-brake until it is power-cycled, so no autonomous
    // run could start. The timeout itself is tested in tests/sim and tests/mission.
    const scenario = path.join(this.dir, 'e2e-scenario.toml');
    const base = fs.readFileSync(this.scenario, 'utf8');
    if (/^\[lowlevel\]/m.test(base)) throw new Error(`${this.scenario} has its own [lowlevel] table`);
    fs.writeFileSync(scenario, `${base}\n[lowlevel]\ncommand_timeout_s = 2.0\n`);
    this.run('fsae-sim', ['--scenario', scenario, '--run-dir', simDir, '--lidar-port', '0',
      '--set', `drivers.gpio.shm_name=${this.shm.gpio}`, ...relaxedSets('fsae-sim')]);
    const devices = path.join(simDir, 'devices.json');
    await waitFor(() => fs.existsSync(devices), 15, `fsae-sim's devices.json\n${this.tail('fsae-sim')}`);
    this.truthCsv = JSON.parse(fs.readFileSync(devices, 'utf8')).truth_csv;

    const fast = [...Object.entries(FAST_ARMING).flatMap(([k, v]) => ['--set', `safety.${k}=${v}`]),
      ...relaxedSets('fsae-watchdog')];
    this.run('fsae-watchdog', ['--set', `watchdog.key_file=${this.keyFile}`, '--set', `watchdog.port=${this.watchdogPort}`,
      '--set', 'watchdog.bind_address=127.0.0.1', '--set', 'watchdog.car_id=1',
      '--set', `watchdog.shm_name=${this.shm.safety}`, '--set', `drivers.gpio.shm_name=${this.shm.gpio}`, ...fast]);
    await waitFor(() => fs.existsSync(`/dev/shm${this.shm.safety}`), 10, `fsae-watchdog's segment\n${this.tail('fsae-watchdog')}`);

    this.run('fsae-control', ['--devices', devices, '--safety-shm', this.shm.safety,
      '--set', `car.app.control_shm_name=${this.shm.control}`, '--set', `car.app.run_dir_root=${this.runRoot}`]);
    await waitFor(() => fs.existsSync(`/dev/shm${this.shm.control}`), 15, `fsae-control's segment\n${this.tail('fsae-control')}`);

    this.base = this.run('fsae-basestation', ['--set', `basestation.key_file=${this.keyFile}`,
      '--set', 'basestation.car_address=127.0.0.1', '--set', `basestation.car_port=${this.watchdogPort}`,
      '--set', 'basestation.car_id=1', '--set', 'basestation.bind_address=127.0.0.1'], { stdin: 'pipe' });
    this.keys('Ay'); // arm permission, as the operator gives it at the base station

    if (password === null) return;
    this.passwordFile = path.join(this.dir, 'operator-password');
    execFileSync(this.exe('fsae-operator'), ['passwd', this.passwordFile], { input: `${password}\n` });
    this.run('fsae-operator', [
      '--set', `operator.listen=127.0.0.1:${this.httpPort}`,
      // Longer than the whole suite: test 1's wrong password must not slide out of the window
      // between test 9's API tries reaching 429 and its browser try (it did, on a loaded CI).
      '--set', 'operator.login_window_s=600',
      '--set', `operator.password_file=${this.passwordFile}`, '--set', `operator.map_dir=${this.mapDir}`,
      '--set', `operator.run_dir_root=${this.runRoot}`, '--set', `operator.web_root=${this.webRoot}`,
      '--set', `operator.control_shm_name=${this.shm.control}`, '--set', `operator.safety_shm_name=${this.shm.safety}`]);
    await waitFor(async () => (await fetch(`${this.origin}/`)).ok, 15, `fsae-operator at ${this.origin}\n${this.tail('fsae-operator')}`);
  }

  keys(s) {
    this.base.stdin.write(s);
  }

  simCtl(...words) {
    return execFileSync(this.exe('fsae-sim'), ['ctl', '--run-dir', this.simDir, ...words], { encoding: 'utf8' }).trim();
  }

  /** The simulator's truth, last row, columns by header name (numbers). */
  truth() {
    const text = fs.readFileSync(this.truthCsv, 'utf8');
    // The simulator writes through a buffer: the text after the last newline may be half a row.
    const lines = text.split('\n').slice(0, -1);
    const head = lines[0].split(',');
    const last = lines.findLast((l) => l.split(',').length === head.length);
    const row = (lines.length > 1 ? last : '').split(',').map(Number);
    const t = Object.fromEntries(head.map((k, i) => [k, row[i]]));
    t.speed_mps = Math.hypot(t.vx_mps, t.vy_mps);
    return t;
  }

  /** The supervisor as the base station shows it: its status line's "car: STATE trip: X". */
  supervisor() {
    const lines = this.tail('fsae-basestation', 4000).split('\n').filter((l) => l.startsWith('car: '));
    const m = /^car: (\S+)\s+trip: (\S+)\s+causes: (\S+)/.exec(lines[lines.length - 1] ?? '');
    return m ? { state: m[1], trip: m[2], causes: m[3] } : { state: 'unknown', trip: '?', causes: '?' };
  }

  /** Off (or Emergency cleared) -> Ready -> Driving through the real sequence. */
  async toDriving() {
    this.simCtl('arm', 'up');
    this.keys('Ny'); // GO off first: the reset below needs a fresh edge outside Driving
    await sleep(300);
    let s = this.supervisor();
    if (s.causes.includes('base_stop')) {
      this.keys('Cy');
      await sleep(60);
      this.keys('Ay');
    }
    if (s.state !== 'off') {
      await waitFor(() => this.supervisor().causes === '-', 5, `no causes before reset (${JSON.stringify(this.supervisor())})`);
      this.keys('Ry');
      await waitFor(() => this.supervisor().state === 'off', 3, 'Off after reset');
      await sleep(550); // the 0.5 s reset pulse ends
    }
    for (let press = 0; press < 3; ++press) {
      this.simCtl('arm', 'down');
      await sleep(300); // the shortened hold is 0.05 s; 0.3 s covers a loaded machine's polls
      this.simCtl('arm', 'up');
      try {
        await waitFor(() => this.supervisor().state === 'ready', 2, 'Ready');
        break;
      } catch (e) {
        if (press === 2) throw new Error(`arming failed after 3 presses: ${e.message}\n${this.tail('fsae-watchdog')}`);
      }
    }
    await sleep(READY_DWELL_MS);
    this.keys('Gy');
    await waitFor(() => this.supervisor().state === 'driving', 3, `Driving after GO (${JSON.stringify(this.supervisor())})`);
    s = this.supervisor();
    return s;
  }

  async stop() {
    for (const name of ['fsae-operator', 'fsae-basestation', 'fsae-control', 'fsae-watchdog', 'fsae-sim']) {
      const c = this.children.get(name);
      if (!c || !this.alive(name)) continue;
      c.kill('SIGTERM');
      const gone = await waitFor(() => !this.alive(name), 5, `${name} to exit`).catch(() => false);
      if (!gone) c.kill('SIGKILL');
    }
    for (const name of [...Object.values(this.shm), `${this.shm.gpio}.owner`]) fs.rmSync(`/dev/shm${name}`, { force: true });
  }
}
