// Manual drive from the browser: the stick or gamepad mapped to a command, and the rate at
// which commands go out. Control rate-limits and goes stale by itself (operator/API.md); the
// console limits too so a 60 Hz gamepad poll does not flood the operator with requests.

/**
 * Lets calls through at one per min_interval_s on average; time is the caller's (seconds).
 * Deadlines advance by the interval rather than from the last call, so a 60 Hz animation
 * frame polling a 20 Hz limiter sends 20 Hz and not 15 (every third frame, not every fourth);
 * after a pause the schedule restarts from now, so no burst makes up for it.
 */
export class RateLimiter {
  constructor(min_interval_s) {
    if (!(min_interval_s > 0)) throw new RangeError(`min_interval_s must be > 0, got ${min_interval_s}`);
    this.min_interval_s = min_interval_s;
    this.next_s = -Infinity;
  }

  allow(now_s) {
    if (now_s < this.next_s) return false;
    this.next_s += this.min_interval_s;
    if (this.next_s <= now_s) this.next_s = now_s + this.min_interval_s;
    return true;
  }
}

const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));

function deadzone(v, dz) {
  if (Math.abs(v) <= dz) return 0;
  return (Math.sign(v) * (Math.abs(v) - dz)) / (1 - dz);
}

/**
 * The on-screen stick: x right, y up, both in [-1, 1]. Up is throttle, down is brake, never
 * both at once; the dead zone keeps a resting thumb from creeping the car.
 */
export function stickToCommand(x, y, dz = 0.08) {
  const sx = deadzone(clamp(Number(x) || 0, -1, 1), dz);
  const sy = deadzone(clamp(Number(y) || 0, -1, 1), dz);
  return { steering: sx, throttle: Math.max(0, sy), brake: Math.max(0, -sy) };
}

/**
 * The browser's standard gamepad mapping: left stick x steers, right trigger (button 7)
 * throttles, left trigger (button 6) brakes. Brake wins over throttle when both are pressed.
 */
export function gamepadToCommand(axes, buttons, dz = 0.08) {
  const steering = deadzone(clamp(axes[0] ?? 0, -1, 1), dz);
  const value = (b) => clamp(typeof b === 'number' ? b : (b?.value ?? 0), 0, 1);
  const brake = value(buttons[6]);
  const throttle = brake > 0.05 ? 0 : value(buttons[7]);
  return { steering, throttle, brake };
}

/** The Drive page's stop button: enabled only with fresh state (age below max_age_s). */
export function stopEnabled(state, now_s, received_s, max_age_s = 0.5) {
  if (!state || !state.control_alive) return false;
  const age_s = (state.age_s ?? Infinity) + (now_s - received_s);
  return age_s <= max_age_s;
}
