// Runs: fsae-control's run directories, post-run plots from the cycle log, a lidar viewer that
// scrubs through the scans with the detected edges and posts, and the run's download.
import L from 'leaflet';
import { api } from '../api.js';
import { h, fmt } from '../dom.js';
import { makeChart } from '../charts.js';
import { createMapView } from '../mapview.js';
import { drawPosts } from '../layers.js';
import { decimateMinMax, histogram } from '../lib/decimate.js';
import { bounds, carTriangle, toLatLng } from '../lib/geometry.js';
import { alongTrack_m, jitterHistogram, routeSamples, scanShapes } from '../lib/runplots.js';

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
    const names = ['speed_mps', 'cross_track_m', 'heading_error_rad', 'steering', 'throttle', 'brake', 'compute_us', 'wake_latency_us'];
    const cols = Object.fromEntries(names.map((k) => [k, series[k] ?? new Array(series.t_s.length).fill(null)]));
    const charts = h('div', { class: 'charts', id: 'run-charts' });
    detail.append(charts);
    const chart = (title, keys, opts) => {
      const u = makeChart(charts.appendChild(h('div', { class: 'chart' })), title, keys, opts);
      cleanup.push(() => u.destroy());
      return u;
    };
    const plot = (title, keys, key) => {
      const d = decimateMinMax(series.t_s, Object.fromEntries(keys.map((k) => [k, cols[k]])), PLOT_BUCKETS, key);
      chart(title, keys).setData([d.t, ...keys.map((k) => d.series[k])]);
    };
    plot('Speed (m/s)', ['speed_mps']);
    // Along the lap: against the distance driven, only where a route was followed (null = none).
    const along = routeSamples(alongTrack_m(series.east_m ?? [], series.north_m ?? []), cols.cross_track_m);
    const xt = decimateMinMax(along.x, { cross_track_m: along.y }, PLOT_BUCKETS);
    chart('Cross-track along the lap (m)', ['cross_track_m'], { xLabel: 'distance (m)' }).setData([xt.t, xt.series.cross_track_m]);
    plot('Heading error (rad)', ['heading_error_rad']);
    plot('Commands', ['steering', 'throttle', 'brake'], 'steering');
    plot('Step time (µs)', ['compute_us']);
    const finite = cols.compute_us.filter(Number.isFinite);
    if (finite.length) {
      const lo = finite.reduce((m, v) => Math.min(m, v), Infinity);
      const hi = finite.reduce((m, v) => Math.max(m, v), -Infinity);
      const hist = histogram(finite, 50, lo, hi > lo ? hi : lo + 1);
      chart('Step-time histogram', ['cycles'], { xLabel: 'µs', bars: true }).setData([hist.edges, hist.counts]);
    }
    const jitter = jitterHistogram(cols.wake_latency_us);
    if (jitter) {
      const title = `Wake-up latency (p50 ${fmt(jitter.p50, 0)} µs, max ${fmt(jitter.max, 0)} µs, ${jitter.over} past p99.9)`;
      chart(title, ['cycles'], { xLabel: 'µs', bars: true }).setData([jitter.edges, jitter.counts]);
    }
    cleanup.push(scanViewer(detail, id, series));
  }

  fill().catch(() => {});
  return () => {
    for (const fn of cleanup) fn();
    page.remove();
  };
}

/**
 * The lidar scrubber: a slider over the run's scans; one request in flight at a time, the
 * newest position asked for next, so dragging never queues a backlog of scans.
 */
function scanViewer(detail, id, series) {
  const mapEl = h('div', { class: 'map small', id: 'scan-map' });
  const slider = h('input', { type: 'range', id: 'scan-index', min: 0, max: 0, value: 0 });
  const info = h('span', { id: 'scan-info' });
  detail.append(h('h3', {}, 'Lidar'), h('label', {}, 'Scan ', slider, ' ', info), mapEl);
  const view = createMapView(mapEl);
  const path = (series.east_m ?? []).map((e, i) => ({ east_m: e, north_m: series.north_m[i] })).filter((p) => Number.isFinite(p.east_m) && Number.isFinite(p.north_m));
  L.polyline(path.map(toLatLng), { color: '#999', weight: 1 }).addTo(view.map);
  view.fit(bounds(path, 5));
  const pointsLayer = L.layerGroup().addTo(view.map);
  const postsLayer = L.layerGroup().addTo(view.map);
  let wanted = 0;
  let busy = false;
  let fitted = false;

  function draw(scan) {
    const shapes = scanShapes(scan);
    pointsLayer.clearLayers();
    for (const ll of shapes.points) L.circleMarker(ll, { radius: 1.5, weight: 0, color: '#c0392b', fillOpacity: 0.9, interactive: false }).addTo(pointsLayer);
    for (const line of shapes.edges) L.polyline(line, { color: '#8e44ad', weight: 3, className: 'scan-edge', interactive: false }).addTo(pointsLayer);
    if (shapes.car) L.polygon(carTriangle(shapes.car), { color: '#2c3e50', weight: 1, fillOpacity: 0.6, interactive: false }).addTo(pointsLayer);
    drawPosts(postsLayer, scan.posts, { colour: '#16a085', radius: 5, className: 'scan-post' });
    if (!fitted && path.length === 0 && shapes.points.length) {
      fitted = true;
      view.fit(bounds(scan.points.map(([e, n]) => ({ east_m: e, north_m: n })), 5));
    }
  }

  async function show() {
    if (busy) return;
    busy = true;
    const k = wanted;
    try {
      const scan = await api.scan(id, k);
      slider.max = String(Math.max(0, scan.count - 1));
      draw(scan);
      info.textContent = `#${k} of ${scan.count}, t ${fmt(scan.t_s, 2)} s, ${scan.points.length} points, ` +
        `edges L ${fmt(scan.left_edge_m, 2)} m R ${fmt(scan.right_edge_m, 2)} m, ${scan.posts.length} posts`;
    } catch (e) {
      info.textContent = e.message;
    } finally {
      busy = false;
    }
    if (wanted !== k) show();
  }
  // Until the first scan says how many there are, allow scrubbing as far as there are cycles.
  slider.max = String(Math.max(0, (series.t_s?.length ?? 1) - 1));
  slider.oninput = () => {
    wanted = Number(slider.value);
    show();
  };
  show();
  return () => view.dispose();
}
