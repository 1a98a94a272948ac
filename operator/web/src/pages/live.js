// Live: the car on the tile-less map with its trail, the route, posts, edges and the latest
// scan; the supervisor, link, devices and commands; strip charts of the loop's figures.
import L from 'leaflet';
import { api } from '../api.js';
import { h, fields, fmt } from '../dom.js';
import { createMapView, overlayControls } from '../mapview.js';
import { drawPreview, drawPosts, drawWaypoints } from '../layers.js';
import { carTriangle, edgeLines, toLatLng, bounds } from '../lib/geometry.js';
import { StripBuffer } from '../lib/decimate.js';
import { stripCharts } from '../charts.js';
import { live, watch } from '../store.js';

const chartSpecs = [
  { title: 'Speed (m/s)', names: ['speed_mps', 'desired_speed_mps'] },
  { title: 'Cross-track (m)', names: ['cross_track_m'] },
  { title: 'Heading error (rad)', names: ['heading_error_rad'] },
  { title: 'Commands', names: ['steering', 'throttle', 'brake'] },
  // wake_latency_us when the operator publishes it; compute_us is the cycle's step time.
  { title: 'Loop (µs)', names: ['wake_latency_us', 'compute_us'] },
];

export const LOADED_MAP_KEY = 'fsae.loaded_map';

// control's latched supervision::EmergencyReason bits, a number on the wire.
function emergencyText(bits) {
  if (typeof bits !== 'number') return '–';
  return bits === 0 ? 'none' : `0x${bits.toString(16)}`;
}

export function mountLive(el) {
  const mapEl = h('div', { class: 'map', id: 'live-map' });
  const side = h('aside', { class: 'side' });
  const chartsEl = h('section', { class: 'charts' });
  const routeSelect = h('select', { id: 'live-route' });
  const page = h('div', { class: 'page live' }, h('div', { class: 'main' }, mapEl, side), chartsEl);
  el.append(page);

  const view = createMapView(mapEl);
  const g = {
    route: L.layerGroup().addTo(view.map),
    waypoints: L.layerGroup().addTo(view.map),
    fence: L.layerGroup().addTo(view.map),
    detected: L.layerGroup().addTo(view.map),
    scan: L.layerGroup().addTo(view.map),
    edges: L.layerGroup().addTo(view.map),
  };
  const trail = L.polyline([], { color: '#e67e22', weight: 2, interactive: false }).addTo(view.map);
  const car = L.polygon([[0, 0], [0, 0], [0, 0]], { color: '#000', fillColor: '#f1c40f', fillOpacity: 1, weight: 1 }).addTo(view.map);
  let follow = true;
  const followBox = h('input', { type: 'checkbox', id: 'follow', checked: true, onchange: (e) => (follow = e.target.checked) });

  const drawnEl = h('p', { id: 'live-drawn' });
  side.append(
    h('h2', {}, 'Car'),
    h('p', { class: 'stale', id: 'live-link' }, 'waiting for state…'),
    drawnEl,
  );
  // Kept where a benchmark can read it (e2e/console.e2e.mjs prints its percentiles).
  const latency = [];
  window.fsaeConsole = { drawLatency_ms: latency };
  const setCar = fields(side, {
    car_mode: 'Mode', control_mode: 'Control', position: 'Position (E, N)', speed: 'Speed',
    commands: 'Steer / throttle / brake', laps: 'Laps', map: 'Map generation', emergency: 'Emergency bits',
  });
  side.append(h('h2', {}, 'Supervisor and link'));
  const setSafety = fields(side, {
    state: 'Supervisor', trip: 'Trip reason', link: 'Base link quality', rtt: 'Base RTT',
  });
  side.append(h('h2', {}, 'Sensors'));
  const setSensors = fields(side, { gps: 'GPS', devices: 'Devices', estimator: 'Estimator', sigma: 'Position σ', age: 'State age' });
  side.append(
    h('h2', {}, 'Route'),
    h('label', {}, 'Map ', routeSelect),
    h('button', { type: 'button', onclick: () => showRoute(routeSelect.value) }, 'Show'),
    h('label', {}, followBox, ' follow the car'),
    overlayControls(view),
  );

  const buffer = new StripBuffer(chartSpecs.flatMap((s) => s.names), 600);
  const charts = stripCharts(chartsEl, buffer, chartSpecs);
  const t0_s = performance.now() / 1000;

  async function fillRoutes() {
    const maps = await api.maps();
    routeSelect.replaceChildren(...maps.map((m) => h('option', { value: m.name }, m.name)));
    const last = localStorage.getItem(LOADED_MAP_KEY);
    if (last && maps.some((m) => m.name === last)) {
      routeSelect.value = last;
      await showRoute(last);
    }
  }

  async function showRoute(name) {
    if (!name) return;
    const m = await api.map(name);
    drawWaypoints(g.waypoints, m.waypoints, m.closed);
    drawPosts(g.fence, m.fence_posts, { colour: '#8e44ad', radius: 5 });
    drawPosts(g.detected, m.detected_posts, { colour: '#16a085', radius: 4 });
    try {
      drawPreview(g.route, await api.preview(m), m.closed);
    } catch (e) {
      g.route.clearLayers();
      side.querySelector('#live-link').textContent = e.message;
    }
    if (!follow) view.fit(bounds(m.waypoints, 10));
  }

  function onState(s, received_s) {
    const v = s.vehicle ?? {};
    // State written by control -> drawn here: its age when the operator sent it plus our time
    // to the frame that shows it (issue 14's target: p99 <= 100 ms at 20 Hz).
    requestAnimationFrame(() => {
      const drawn_ms = (s.age_s ?? NaN) * 1000 + (performance.now() / 1000 - received_s) * 1000;
      latency.push(drawn_ms);
      if (latency.length > 2000) latency.shift();
      drawnEl.textContent = `drawn ${fmt(drawn_ms, 0)} ms after control wrote it`;
    });
    const w = s.watchdog;
    car.setLatLngs(carTriangle(v));
    trail.setLatLngs(live().trail.points.map(toLatLng));
    if (follow) view.map.panTo(toLatLng(v), { animate: false });
    drawEdges(v);
    const link = side.querySelector('#live-link');
    link.textContent = s.control_alive ? `live, ${fmt(s.age_s * 1000, 0)} ms old` : 'fsae-control is not running';
    link.className = s.control_alive && s.age_s < 0.5 ? 'fresh' : 'stale';
    setCar({
      car_mode: v.car_mode ?? '–',
      control_mode: v.control_mode ?? '–',
      position: `${fmt(v.east_m, 1)}, ${fmt(v.north_m, 1)} m`,
      speed: fmt(v.speed_mps, 2, 'm/s'),
      commands: `${fmt(v.steering)} / ${fmt(v.throttle)} / ${fmt(v.brake)}`,
      laps: v.laps ?? '–',
      map: v.map_generation ?? '–',
      emergency: emergencyText(v.emergency_reasons),
    });
    setSafety({
      state: w ? w.state : 'no watchdog status',
      trip: w ? w.trip_reason : '–',
      link: w && typeof w.link_quality === 'number' ? fmt(w.link_quality * 100, 1, '%') : '–',
      rtt: w ? fmt(w.link_rtt_ms, 1, 'ms') : '–',
    });
    const health = v.device_health ?? {};
    setSensors({
      gps: health.gps ?? '–',
      devices: Object.entries(health).map(([k, x]) => `${k} ${x}`).join(', ') || '–',
      estimator: v.estimate_stale ? 'STALE' : 'fresh',
      sigma: fmt(v.pos_sigma_m, 2, 'm'),
      age: fmt(s.age_s * 1000, 0, 'ms'),
    });
    buffer.push(received_s - t0_s, {
      ...v,
      compute_us: typeof v.compute_ns === 'number' ? v.compute_ns / 1000 : null,
      wake_latency_us: typeof v.wake_latency_ns === 'number' ? v.wake_latency_ns / 1000 : v.wake_latency_us,
    });
    charts.update();
  }

  function drawEdges(v) {
    g.edges.clearLayers();
    for (const line of edgeLines(v, v.left_edge_m ?? -1, v.right_edge_m ?? -1)) {
      L.polyline(line, { color: '#2c3e50', weight: 2, interactive: false }).addTo(g.edges);
    }
  }

  function onScan(scan) {
    g.scan.clearLayers();
    for (const [e, n] of scan.points ?? []) {
      L.circleMarker([n, e], { radius: 1.5, color: '#c0392b', weight: 0, fillOpacity: 0.8, interactive: false }).addTo(g.scan);
    }
  }

  const unwatch = watch((kind, st) => {
    if (kind === 'state' && st.state) onState(st.state, st.received_s);
    if (kind === 'scan' && st.scan) onScan(st.scan);
  });
  if (live().state) onState(live().state, live().received_s);
  // No event, no redraw: a stream gone quiet must still say so.
  const quietTimer = setInterval(() => {
    const quiet_s = performance.now() / 1000 - live().received_s;
    if (live().state && quiet_s > 1) {
      const link = side.querySelector('#live-link');
      link.textContent = `no state for ${fmt(quiet_s, 0)} s (stream ${live().link})`;
      link.className = 'stale';
    }
  }, 500);
  fillRoutes().catch(() => {});

  return () => {
    clearInterval(quietTimer);
    unwatch();
    charts.destroy();
    view.dispose();
    page.remove();
  };
}
