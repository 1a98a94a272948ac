// Drive: recording, loading a map, autonomous runs, manual drive and the software stop. The
// console can never arm or GO (operator/API.md has no such endpoint); the page says so.
import { api } from '../api.js';
import { h, fields, fmt } from '../dom.js';
import { RateLimiter, gamepadToCommand, stickToCommand, stopEnabled } from '../lib/drive.js';
import { live, watch } from '../store.js';
import { LOADED_MAP_KEY } from './live.js';

// 20 Hz: control's manual command goes stale after a few cycles without one (car.cycle's
// manual staleness), so 20 Hz keeps it fresh with margin while a held stick sends no more.
const DRIVE_INTERVAL_S = 0.05;
const STATE_MAX_AGE_S = 0.5; // the stop button needs state younger than this

export function mountDrive(el) {
  const out = h('p', { id: 'drive-reply', role: 'status' });
  const mapSelect = h('select', { id: 'drive-map' });
  const laps = h('input', { type: 'number', id: 'drive-laps', min: 1, max: 100, value: 1 });
  const stopBtn = h('button', { id: 'stop', class: 'stop', disabled: true, onclick: () => send(() => api.stop()) }, 'STOP (software)');
  const stick = h('div', { class: 'stick', id: 'stick' }, h('div', { class: 'knob' }));
  const padInfo = h('p', { id: 'gamepad' }, 'No gamepad: use the stick.');
  const manualBox = h('input', { type: 'checkbox', id: 'manual-enable' });
  const joyInfo = h('p', { id: 'base-joystick' }, 'Base-station joystick: …');

  const page = h('div', { class: 'page drive' },
    h('p', { class: 'notice', id: 'no-arm' },
      'This console cannot arm the car or give GO: arming and GO stay with the base station and the ',
      'safety supervisor. Its STOP is a software stop to fsae-control, not the e-stop.'),
    h('section', {},
      h('h2', {}, 'Record'),
      h('button', { id: 'record-start', onclick: () => send(() => api.mode('record')) }, 'Start recording'),
      h('button', { id: 'record-stop', onclick: () => send(() => api.mode('idle')) }, 'Stop recording'),
      h('button', { id: 'record-save', onclick: () => send(() => api.saveRecording(), (r) => { fillMaps(r.name); return `saved recording as ${r.name}`; }) }, 'Save recording as a map')),
    h('section', {},
      h('h2', {}, 'Autonomous'),
      h('label', {}, 'Map ', mapSelect),
      h('button', { id: 'load-map', onclick: () => send(() => api.loadMap(mapSelect.value), (r) => { localStorage.setItem(LOADED_MAP_KEY, mapSelect.value); return `control: ${r.reply}`; }) }, 'Load map'),
      h('label', {}, 'Laps ', laps),
      h('button', { id: 'auto-start', onclick: () => send(() => api.mode('autonomous', Number(laps.value))) }, 'Start autonomous'),
      h('button', { id: 'auto-stop', onclick: () => send(() => api.mode('idle')) }, 'Stop (idle)')),
    h('section', {},
      h('h2', {}, 'Manual drive'),
      h('button', { id: 'manual-start', onclick: () => send(() => api.mode('manual')) }, 'Manual mode'),
      h('button', { id: 'manual-stop', onclick: () => send(() => api.mode('idle')) }, 'Leave manual (idle)'),
      h('label', {}, manualBox, ' send stick / gamepad commands (20 Hz)'),
      stick, padInfo, joyInfo),
    h('section', {}, h('h2', {}, 'Stop'), stopBtn),
    out);
  el.append(page);
  const setState = fields(page, { car_mode: 'Car mode', speed: 'Speed', cmd: 'Steer / throttle / brake', age: 'State age' });

  async function send(call, describe = (r) => `control: ${r.reply}`) {
    out.className = '';
    try {
      out.textContent = describe(await call());
    } catch (e) {
      out.className = 'error';
      out.textContent = e.message; // 409: control's reason; 503: control not running
    }
  }

  // The stick: pointer position in the pad, centre is rest; release returns to rest and brakes.
  let stickCmd = { steering: 0, throttle: 0, brake: 0 };
  let held = false;
  const limiter = new RateLimiter(DRIVE_INTERVAL_S);
  function fromPointer(e) {
    const r = stick.getBoundingClientRect();
    const x = ((e.clientX - r.left) / r.width) * 2 - 1;
    const y = 1 - ((e.clientY - r.top) / r.height) * 2;
    stickCmd = stickToCommand(x, y);
    stick.firstChild.style.transform = `translate(${x * 40}px, ${-y * 40}px)`;
  }
  stick.addEventListener('pointerdown', (e) => {
    held = true;
    stick.setPointerCapture(e.pointerId);
    fromPointer(e);
  });
  stick.addEventListener('pointermove', (e) => held && fromPointer(e));
  stick.addEventListener('pointerup', () => {
    held = false;
    stickCmd = { steering: 0, throttle: 0, brake: 1 };
    stick.firstChild.style.transform = '';
  });

  let raf = 0;
  let lastDriveError = '';
  function tick() {
    raf = requestAnimationFrame(tick);
    const pad = navigator.getGamepads?.().find((g) => g && g.connected);
    let cmd = stickCmd;
    if (pad && !held) {
      cmd = gamepadToCommand(pad.axes, pad.buttons);
      padInfo.textContent = `Gamepad: ${pad.id}`;
    }
    if (!manualBox.checked || !limiter.allow(performance.now() / 1000)) return;
    api.drive(cmd).then(
      () => (lastDriveError = ''),
      (e) => {
        if (e.message !== lastDriveError) out.textContent = e.message;
        out.className = 'error';
        lastDriveError = e.message;
      },
    );
  }
  raf = requestAnimationFrame(tick);

  function refreshStop() {
    const st = live();
    stopBtn.disabled = !stopEnabled(st.state, performance.now() / 1000, st.received_s, STATE_MAX_AGE_S);
    const v = st.state?.vehicle ?? {};
    setState({
      car_mode: v.car_mode ?? '–',
      speed: fmt(v.speed_mps, 2, 'm/s'),
      cmd: `${fmt(v.steering)} / ${fmt(v.throttle)} / ${fmt(v.brake)}`,
      age: st.state ? fmt(st.state.age_s * 1000, 0, 'ms') : '–',
    });
  }
  const unwatch = watch((kind) => kind !== 'scan' && refreshStop());
  // State that stops arriving must disable the button even with no event to say so.
  const ageTimer = setInterval(refreshStop, 100);
  refreshStop();

  function fillMaps(choose = localStorage.getItem(LOADED_MAP_KEY)) {
    api.maps().then((maps) => {
      mapSelect.replaceChildren(...maps.map((m) => h('option', { value: m.name }, m.name)));
      if (choose && maps.some((m) => m.name === choose)) mapSelect.value = choose;
    }, () => {});
  }
  fillMaps();

  // The base station's joystick (operator/API.md "Joystick"): once a second is enough to see
  // whether it is driving; the commands themselves never pass through this page.
  async function refreshJoystick() {
    try {
      const j = await api.joystick();
      joyInfo.textContent = !j.enabled ? 'Base-station joystick: off (operator.joystick_listen is empty)'
        : j.last_age_s === null ? `Base-station joystick: listening on ${j.listen}, nothing received`
          : `Base-station joystick: ${j.forwarded} commands forwarded, last ${fmt(j.last_age_s, 1, 's')} ago` +
            `${j.last && !j.last.deadman_held ? ' (dead-man released: brake)' : ''}`;
    } catch (e) {
      joyInfo.textContent = `Base-station joystick: ${e.message}`;
    }
  }
  const joyTimer = setInterval(refreshJoystick, 1000);
  refreshJoystick();

  return () => {
    cancelAnimationFrame(raf);
    clearInterval(ageTimer);
    clearInterval(joyTimer);
    unwatch();
    page.remove();
  };
}
