import { test } from 'node:test';
import assert from 'node:assert/strict';
import { RateLimiter, stickToCommand, gamepadToCommand, stopEnabled } from '../src/lib/drive.js';

test('the rate limiter lets one call through per interval, with time as an argument', () => {
  const interval_s = 0.05; // 20 Hz, written again here
  const r = new RateLimiter(interval_s);
  assert.equal(r.allow(10), true);
  assert.equal(r.allow(10.0499), false, 'just under the interval');
  assert.equal(r.allow(10.0501), true, 'just over');
  assert.equal(r.allow(20), true, 'after a pause');
  assert.equal(r.allow(20.01), false, 'no burst to make up for the pause');
  let sent = 0;
  for (let i = 0; i < 600; ++i) if (r.allow(30 + i / 60)) sent += 1; // a 60 Hz poll for 10 s
  assert.ok(sent >= 195 && sent <= 201, `sent ${sent}`);
  assert.throws(() => new RateLimiter(0), /min_interval_s must be > 0, got 0/);
});

test('stick: centre rests, up throttles, down brakes, never both', () => {
  assert.deepEqual(stickToCommand(0.05, -0.05), { steering: 0, throttle: 0, brake: 0 });
  const up = stickToCommand(0, 1);
  assert.equal(up.throttle, 1);
  assert.equal(up.brake, 0);
  const down = stickToCommand(-1, -1);
  assert.deepEqual(down, { steering: -1, throttle: 0, brake: 1 });
  const beyond = stickToCommand(3, 'x');
  assert.equal(beyond.steering, 1, 'clamped');
  assert.equal(beyond.throttle, 0, 'non-numbers rest');
});

test('gamepad: triggers throttle and brake, brake wins', () => {
  const btn = (v) => ({ value: v });
  const buttons = Array.from({ length: 8 }, () => btn(0));
  buttons[7] = btn(0.6);
  assert.deepEqual(gamepadToCommand([0.5], buttons), { steering: (0.5 - 0.08) / 0.92, throttle: 0.6, brake: 0 });
  buttons[6] = btn(0.3);
  assert.deepEqual(gamepadToCommand([0], buttons), { steering: 0, throttle: 0, brake: 0.3 });
  assert.deepEqual(gamepadToCommand([], []), { steering: 0, throttle: 0, brake: 0 });
});

test('the stop button needs live control and state younger than the limit', () => {
  const max_age_s = 0.5;
  const state = { control_alive: true, age_s: 0.1 };
  assert.equal(stopEnabled(null, 0, 0, max_age_s), false, 'no state yet');
  assert.equal(stopEnabled(state, 100.39, 100, max_age_s), true, 'just under');
  assert.equal(stopEnabled(state, 100.41, 100, max_age_s), false, 'just over');
  assert.equal(stopEnabled({ ...state, control_alive: false }, 100, 100, max_age_s), false);
  assert.equal(stopEnabled({ control_alive: true }, 100, 100, max_age_s), false, 'no age: not fresh');
});
