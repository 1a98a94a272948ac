// Map editor: waypoints, fence posts and speed limits edited on the map, with the spline,
// curvature and speed profile the car would follow drawn live from the operator's C++ preview,
// infeasible places flagged and the C++ validation's errors listed before anything is saved.
import L from 'leaflet';
import { api } from '../api.js';
import { h, fmt } from '../dom.js';
import { createMapView, overlayControls } from '../mapview.js';
import { drawPreview } from '../layers.js';
import { makeChart } from '../charts.js';
import { History } from '../lib/undo.js';
import { bounds, fromLatLng, insertionIndex, toLatLng } from '../lib/geometry.js';
import * as edit from '../lib/mapedit.js';
import { LOADED_MAP_KEY } from './live.js';

const PREVIEW_DEBOUNCE_MS = 150; // a drag's burst of edits asks once, not per pixel

export function mountEditor(el, params = {}) {
  const mapEl = h('div', { class: 'map', id: 'editor-map' });
  const select = h('select', { id: 'editor-open' });
  const nameInput = h('input', { id: 'editor-name', size: 16 });
  const closedBox = h('input', { type: 'checkbox', id: 'editor-closed' });
  const tool = h('select', { id: 'editor-tool' },
    h('option', { value: 'waypoint' }, 'Add waypoints'),
    h('option', { value: 'fence' }, 'Add fence posts'),
    h('option', { value: 'select' }, 'Select / move only'));
  const undoBtn = h('button', { id: 'undo', onclick: () => apply(history.undo(), false) }, 'Undo');
  const redoBtn = h('button', { id: 'redo', onclick: () => apply(history.redo(), false) }, 'Redo');
  const status = h('p', { id: 'editor-status', role: 'status' });
  const errors = h('ul', { id: 'editor-errors', class: 'error' });
  const infeasible = h('ul', { id: 'editor-infeasible', class: 'warn' });
  const selected = h('div', { id: 'editor-selected' });
  const pickIndex = h('input', { type: 'number', id: 'editor-pick', min: 0, step: 1, size: 5 });
  const pick = h('label', {}, 'Waypoint # ', pickIndex);
  const lap = h('p', { id: 'editor-lap' });
  const profileEl = h('div', { class: 'profile' });
  const side = h('aside', { class: 'side' },
    h('h2', {}, 'Selection'), pick, selected,
    h('h2', {}, 'Validation'), errors, h('h2', {}, 'Infeasible places'), infeasible, lap, status);
  const bar = h('div', { class: 'toolbar' },
    select, h('button', { id: 'editor-open-btn', onclick: () => open(select.value) }, 'Open'),
    h('button', { onclick: () => newMap() }, 'New'),
    h('label', {}, 'Name ', nameInput), h('label', {}, closedBox, ' closed lap'), tool,
    undoBtn, redoBtn,
    h('button', { id: 'editor-save', onclick: () => save() }, 'Save'),
    h('button', { id: 'editor-load', onclick: () => loadIntoControl() }, 'Load into control'),
    h('label', { class: 'file' }, 'Import .wyp ', h('input', { type: 'file', id: 'editor-import', accept: '.wyp,text/plain', onchange: (e) => importWyp(e.target) })),
    h('a', { id: 'editor-geojson', onclick: (e) => (e.currentTarget.href = api.geojsonUrl(current().name)), download: true, href: '#' }, 'GeoJSON'));
  const page = h('div', { class: 'page editor' }, bar, h('div', { class: 'main' }, mapEl, side), profileEl);
  el.append(page);

  const view = createMapView(mapEl);
  side.append(overlayControls(view));
  // Leaflet will not start a marker drag while a text field has the focus (a name or a speed
  // limit just typed): pressing on the map takes the focus off it first (capture phase, before
  // Leaflet's own handlers), as a click elsewhere would in any form.
  mapEl.addEventListener('pointerdown', () => {
    if (document.activeElement instanceof HTMLInputElement) document.activeElement.blur();
  }, true);
  const previewLayer = L.layerGroup().addTo(view.map);
  const handles = L.layerGroup().addTo(view.map);
  const curvature = makeChart(profileEl.appendChild(h('div', { class: 'chart' })), 'Curvature (1/m)', ['curvature_1pm'], { xLabel: 's (m)' });
  const speed = makeChart(profileEl.appendChild(h('div', { class: 'chart' })), 'Speed profile (m/s)', ['speed_mps'], { xLabel: 's (m)' });

  const history = new History(edit.emptyMap());
  let sel = null; // {kind: 'waypoint'|'fence', index}
  let previewSeq = 0;
  let previewTimer = null;

  function current() {
    return history.present;
  }

  /** Every edit comes through here: record it, redraw, ask for the preview. */
  function apply(next, record = true) {
    if (record) history.push(next);
    const m = current();
    nameInput.value = m.name;
    closedBox.checked = m.closed;
    undoBtn.disabled = !history.canUndo();
    redoBtn.disabled = !history.canRedo();
    if (sel && !(sel.kind === 'waypoint' ? m.waypoints : m.fence_posts)[sel.index]) sel = null;
    drawHandles(m);
    drawSelection(m);
    schedulePreview();
  }

  function tryEdit(fn) {
    try {
      apply(fn(current()));
      status.textContent = '';
    } catch (e) {
      status.textContent = e.message;
    }
  }

  function handle(p, kind, index) {
    const icon = L.divIcon({
      className: `handle ${kind}`,
      html: kind === 'waypoint' ? String(index) : '',
      iconSize: kind === 'waypoint' ? [18, 18] : [12, 12],
    });
    const m = L.marker(toLatLng(p), { icon, draggable: true, keyboard: false });
    m.on('click', (e) => {
      L.DomEvent.stopPropagation(e);
      sel = { kind, index };
      apply(current(), false);
    });
    m.on('dragend', () => {
      const to = fromLatLng(m.getLatLng());
      sel = { kind, index };
      tryEdit((map) => (kind === 'waypoint' ? edit.moveWaypoint(map, index, to) : edit.moveFencePost(map, index, to)));
    });
    return m;
  }

  // Handles are updated in place, not rebuilt: an edit can land while a handle is being
  // dragged (a text field's change fires as the press takes its focus), and a rebuilt marker
  // would drop the drag under the hand. Marker k always stands for point k of its kind.
  const markers = { waypoint: [], fence: [] };
  function syncHandles(kind, points) {
    const list = markers[kind];
    while (list.length > points.length) handles.removeLayer(list.pop());
    points.forEach((p, i) => {
      if (!list[i]) list[i] = handle(p, kind, i).addTo(handles);
      const mk = list[i];
      const ll = mk.getLatLng();
      if (ll.lat !== p.north_m || ll.lng !== p.east_m) mk.setLatLng(toLatLng(p));
      const isSel = Boolean(sel && sel.kind === kind && sel.index === i);
      // The selected handle on top: a recorded map's waypoints are closer than a handle is wide.
      mk.setZIndexOffset(isSel ? 1000 : 0);
      mk.getElement()?.classList.toggle('selected', isSel);
    });
  }

  function drawHandles(m) {
    syncHandles('waypoint', m.waypoints);
    syncHandles('fence', m.fence_posts);
  }

  function drawSelection(m) {
    selected.replaceChildren();
    if (!sel) return void selected.append(h('p', {}, 'Click a waypoint or post to select it; drag to move.'));
    const del = h('button', { id: 'editor-delete', onclick: deleteSelected }, 'Delete');
    if (sel.kind === 'fence') return void selected.append(h('p', {}, `Fence post ${sel.index}`), del);
    const w = m.waypoints[sel.index];
    const limit = h('input', { type: 'number', id: 'editor-speed-limit', min: 0, step: 0.1, value: w.speed_limit_mps });
    limit.onchange = () => tryEdit((map) => edit.setSpeedLimit(map, sel.index, Number(limit.value)));
    selected.append(
      h('p', {}, `Waypoint ${sel.index} at ${fmt(w.east_m, 2)}, ${fmt(w.north_m, 2)} m`),
      h('label', {}, 'Speed limit (m/s, 0 = none) ', limit), del);
  }

  function deleteSelected() {
    if (!sel) return;
    const { kind, index } = sel;
    sel = null;
    tryEdit((map) => (kind === 'waypoint' ? edit.deleteWaypoint(map, index) : edit.deleteFencePost(map, index)));
  }

  view.map.on('click', (e) => {
    const p = fromLatLng(e.latlng);
    const m = current();
    if (tool.value === 'waypoint') {
      const at = insertionIndex(m.waypoints, p, m.closed);
      sel = { kind: 'waypoint', index: at };
      tryEdit((map) => edit.addWaypoint(map, p, at));
    } else if (tool.value === 'fence') {
      sel = { kind: 'fence', index: m.fence_posts.length };
      tryEdit((map) => edit.addFencePost(map, p));
    } else {
      sel = null;
      apply(m, false);
    }
  });
  // Selecting by number: where handles overlap a click cannot tell them apart.
  pickIndex.onchange = () => {
    const i = Number(pickIndex.value);
    if (Number.isInteger(i) && i >= 0 && i < current().waypoints.length) {
      sel = { kind: 'waypoint', index: i };
      apply(current(), false);
      status.textContent = '';
    } else {
      status.textContent = `waypoint # ${pickIndex.value}: the map has waypoints 0..${current().waypoints.length - 1}`;
    }
  };
  nameInput.onchange = () => tryEdit((map) => edit.rename(map, nameInput.value.trim()));
  closedBox.onchange = () => tryEdit((map) => edit.setClosed(map, closedBox.checked));

  function onKey(e) {
    if (e.target instanceof HTMLInputElement) return;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && e.key === 'z' && !e.shiftKey) apply(history.undo(), false);
    else if (mod && (e.key === 'y' || (e.key === 'z' && e.shiftKey))) apply(history.redo(), false);
    else if (e.key === 'Delete' || e.key === 'Backspace') deleteSelected();
    else return;
    e.preventDefault();
  }
  document.addEventListener('keydown', onKey);

  function schedulePreview() {
    clearTimeout(previewTimer);
    previewTimer = setTimeout(runPreview, PREVIEW_DEBOUNCE_MS);
  }

  async function runPreview() {
    const seq = ++previewSeq;
    const m = current();
    let reply;
    try {
      reply = await api.preview(m);
    } catch (e) {
      // A 400 here is the validation saying the map is not a map yet: shown, nothing kept.
      reply = { errors: [e.message], spline: [], infeasible: [] };
    }
    if (seq !== previewSeq) return; // a newer edit's preview is on its way
    drawPreview(previewLayer, reply, m.closed);
    errors.replaceChildren(...(reply.errors ?? []).map((x) => h('li', {}, x)));
    infeasible.replaceChildren(...(reply.infeasible ?? []).map((x) => h('li', {}, `s = ${fmt(x.s_m, 1)} m (${fmt(x.east_m, 1)}, ${fmt(x.north_m, 1)}): ${x.why}`)));
    lap.textContent = typeof reply.lap_s === 'number' ? `Lap time at the profile: ${fmt(reply.lap_s, 1)} s` : '';
    if (reply.racing_line?.length) {
      lap.textContent += `; racing line ${reply.racing_line.length} points, bound ${fmt(reply.racing_line_lap_s, 1)} s`;
    }
    const s = reply.spline ?? [];
    curvature.setData([s.map((p) => p.s_m), s.map((p) => p.curvature_1pm)]);
    speed.setData([s.map((p) => p.s_m), s.map((p) => p.speed_mps)]);
    page.dataset.previewed = String(seq);
  }

  async function fillList() {
    const maps = await api.maps();
    select.replaceChildren(...maps.map((m) => h('option', { value: m.name }, `${m.name} (${m.waypoints} wp, ${m.versions} versions)`)));
  }

  async function open(name) {
    if (!name) return;
    const m = edit.normalizeMap(await api.map(name));
    history.reset(m);
    sel = null;
    apply(m, false);
    view.fit(bounds([...m.waypoints, ...m.fence_posts], 10));
    status.textContent = `opened ${name}`;
  }

  function newMap() {
    history.reset(edit.emptyMap(`map-${new Date().toISOString().slice(0, 10)}`));
    sel = null;
    apply(current(), false);
  }

  async function save() {
    try {
      const r = await api.saveMap(current());
      status.textContent = `saved ${r.name} (${r.versions} versions)`;
      await fillList();
      select.value = r.name;
    } catch (e) {
      status.textContent = e.message; // the C++ validation's message; nothing was written
    }
  }

  /** A legacy .wyp through the operator's C++ parser, saved in the store, opened for editing. */
  async function importWyp(input) {
    const file = input.files[0];
    if (!file) return;
    const name = file.name.replace(/\.wyp$/i, '').replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 64);
    try {
      const m = edit.normalizeMap(await api.importWyp(name, await file.text()));
      history.reset(m);
      sel = null;
      apply(m, false);
      view.fit(bounds([...m.waypoints, ...m.fence_posts], 10));
      status.textContent = `imported ${file.name} into the store as ${m.name}`;
      await fillList();
    } catch (e) {
      status.textContent = e.message;
    } finally {
      input.value = '';
    }
  }

  async function loadIntoControl() {
    try {
      const r = await api.loadMap(current().name);
      localStorage.setItem(LOADED_MAP_KEY, current().name);
      status.textContent = `control: ${r.reply}`;
    } catch (e) {
      status.textContent = `control refused: ${e.message}`;
    }
  }

  apply(current(), false);
  fillList()
    .then(() => (params.map ? open(params.map) : null))
    .catch(() => {});

  return () => {
    document.removeEventListener('keydown', onKey);
    clearTimeout(previewTimer);
    curvature.destroy();
    speed.destroy();
    view.dispose();
    page.remove();
  };
}
