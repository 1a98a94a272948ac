// Runs: fsae-control's run directories, post-run plots from the cycle log, a lidar viewer that
// scrubs through the scans with the detected edges and posts, and the run's download.
import L from 'leaflet';
import { api } from '../api.js';
import { h, fmt } from '../dom.js';
import { makeChart } from '../charts.js';
import { createMapView } from '../mapview.js';
import { decimateMinMax, histogram } from '../lib/decimate.js';
import { bounds, toLatLng } from '../lib/geometry.js';

const PLOT_BUCKETS = 1000; // two points a pixel on a wide screen; min/max keeps the peaks
const SERIES_EVERY = 1; // every cycle: decimation here keeps the spikes a server stride would drop

export function mountRuns(el, params = {}) {
  const list = h('table', { id: 'runs-list' });
  const detail = h('section', { id: 'run-detail' });
  const page = h('div', { class: 'page runs' }, h('h2', {}, 'Runs'), list, detail);
  el.append(page);
  let cleanup = [];

  async function fill() {
    const runs = await api.runs();
    list.replaceChildren(
      h('tr', {}, ...['id', 'started', 'seconds', 'cycles', 'killed', ''].map((x) => h('th', {}, x))),
      ...runs.map((r) =>
        h('tr', { 'data-run': r.id },
          h('td', {}, r.id), h('td', {}, r.started), h('td', {}, fmt(r.seconds, 1)), h('td', {}, r.cycles),
          h('td', {}, r.killed ? 'yes' : ''),
          h('td', {}, h('button', { class: 'open-run', onclick: () => open(r.id) }, 'Plots'),
            h('a', { href: api.downloadUrl(r.id), download: `${r.id}.tar` }, ' download')))));
    if (params.run) await open(params.run);
  }

  async function open(id) {
    for (const fn of cleanup) fn();
    cleanup = [];
    detail.replaceChildren(h('h3', {}, `Run ${id}`));
    const [summary, series] = await Promise.all([api.summary(id).catch((e) => ({ error: e.message })), api.series(id, SERIES_EVERY)]);
    detail.append(h('details', {}, h('summary', {}, 'summary.json'), h('pre', {}, JSON.stringify(summary, null, 2))));
    const names = ['speed_mps', 'cross_track_m', 'heading_error_rad', 'steering', 'throttle', 'brake', 'compute_us'];
    const cols = Object.fromEntries(names.map((k) => [k, series[k] ?? new Array(series.t_s.length).fill(null)]));
    const charts = h('div', { class: 'charts', id: 'run-charts' });
    detail.append(charts);
    const plot = (title, keys, key) => {
      const d = decimateMinMax(series.t_s, Object.fromEntries(keys.map((k) => [k, cols[k]])), PLOT_BUCKETS, key);
      const u = makeChart(charts.appendChild(h('div', { class: 'chart' })), title, keys);
      u.setData([d.t, ...keys.map((k) => d.series[k])]);
      cleanup.push(() => u.destroy());
    };
    plot('Speed (m/s)', ['speed_mps']);
    plot('Cross-track (m)', ['cross_track_m']);
    plot('Heading error (rad)', ['heading_error_rad']);
    plot('Commands', ['steering', 'throttle', 'brake'], 'steering');
    plot('Step time (µs)', ['compute_us']);
    const finite = cols.compute_us.filter(Number.isFinite);
    if (finite.length) {
      const lo = finite.reduce((m, v) => Math.min(m, v), Infinity);
      const hi = finite.reduce((m, v) => Math.max(m, v), -Infinity);
      const hist = histogram(finite, 50, lo, hi > lo ? hi : lo + 1);
      const u = makeChart(charts.appendChild(h('div', { class: 'chart' })), 'Step-time histogram', ['cycles'], { xLabel: 'µs', bars: true });
      u.setData([hist.edges, hist.counts]);
      cleanup.push(() => u.destroy());
    }
    cleanup.push(scanViewer(detail, id, series));
  }

  fill().catch(() => {});
  return () => {
    for (const fn of cleanup) fn();
    page.remove();
  };
}

/** The lidar scrubber: a slider over scan indices; each step fetches one scan. */
function scanViewer(detail, id, series) {
  const mapEl = h('div', { class: 'map small', id: 'scan-map' });
  const slider = h('input', { type: 'range', id: 'scan-index', min: 0, max: 0, value: 0 });
  const info = h('span', { id: 'scan-info' });
  detail.append(h('h3', {}, 'Lidar'), h('label', {}, 'Scan ', slider, ' ', info), mapEl);
  const view = createMapView(mapEl);
  const path = (series.east_m ?? []).map((e, i) => ({ east_m: e, north_m: series.north_m[i] }));
  L.polyline(path.map(toLatLng), { color: '#999', weight: 1 }).addTo(view.map);
  view.fit(bounds(path, 5));
  const layer = L.layerGroup().addTo(view.map);
  let seq = 0;

  async function show(k) {
    const mine = ++seq;
    try {
      const scan = await api.scan(id, k);
      if (mine !== seq) return;
      if (typeof scan.count === 'number') slider.max = String(Math.max(0, scan.count - 1));
      layer.clearLayers();
      for (const [e, n] of scan.points ?? []) L.circleMarker([n, e], { radius: 1.5, weight: 0, color: '#c0392b', fillOpacity: 0.9 }).addTo(layer);
      for (const p of scan.posts ?? scan.detected_posts ?? []) L.circleMarker(toLatLng(p), { radius: 5, color: '#16a085' }).addTo(layer);
      info.textContent = `#${k}, ${scan.points?.length ?? 0} points, edges L ${fmt(scan.left_edge_m, 2)} m R ${fmt(scan.right_edge_m, 2)} m`;
    } catch (e) {
      if (mine === seq) info.textContent = e.status === 404 ? `no scan #${k} in this run` : e.message;
    }
  }
  // Until a scan says how many there are, allow scrubbing as far as there are cycles.
  slider.max = String(Math.max(0, (series.t_s?.length ?? 1) - 1));
  slider.oninput = () => show(Number(slider.value));
  show(0);
  return () => view.dispose();
}
