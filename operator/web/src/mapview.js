// A tile-less Leaflet map in the map's local metres: CRS.Simple (1 unit = 1 m, north up), a
// metric grid redrawn for the view, and an optional image the operator supplies with its
// bounds in metres (an aerial photo of the site). Nothing is fetched from the network.
import L from 'leaflet';
import 'leaflet/dist/leaflet.css';
import { gridLines, gridSpacing_m, toLatLng } from './lib/geometry.js';

// zoom 3 is 8 px/m in CRS.Simple (2^zoom): a 100 m track fills a laptop's map.
export function createMapView(el, { center = { east_m: 0, north_m: 0 }, zoom = 3 } = {}) {
  const map = L.map(el, {
    crs: L.CRS.Simple,
    minZoom: -4,
    maxZoom: 6,
    zoomSnap: 0.25,
    attributionControl: false,
    preferCanvas: true, // scans and splines are thousands of vectors: canvas, not SVG nodes
  });
  map.setView(toLatLng(center), zoom);
  const grid = L.layerGroup().addTo(map);
  const label = L.control({ position: 'bottomleft' });
  label.onAdd = () => L.DomUtil.create('div', 'grid-label');
  label.addTo(map);

  function redrawGrid() {
    const b = map.getBounds();
    const view = { minE: b.getWest(), maxE: b.getEast(), minN: b.getSouth(), maxN: b.getNorth() };
    const spacing = gridSpacing_m(Math.max(view.maxE - view.minE, view.maxN - view.minN), 12);
    grid.clearLayers();
    for (const line of gridLines(view, spacing)) {
      L.polyline(line.coords, {
        color: line.major ? '#8a8f98' : '#c9ccd1',
        weight: line.major ? 1 : 0.5,
        interactive: false,
      }).addTo(grid);
    }
    label.getContainer().textContent = `grid ${spacing} m`;
  }
  map.on('moveend zoomend resize', redrawGrid);
  redrawGrid();

  let overlay = null;
  /** @param {string} url an object URL of a local file @param {{minE,maxE,minN,maxN}} b metres */
  function setOverlay(url, b) {
    overlay?.remove();
    overlay = url ? L.imageOverlay(url, [[b.minN, b.minE], [b.maxN, b.maxE]], { opacity: 0.7 }).addTo(map) : null;
    overlay?.bringToBack();
  }

  function fit(box) {
    if (box) map.fitBounds([[box.minN, box.minE], [box.maxN, box.maxE]]);
  }

  /**
   * Leaflet's canvas renderer schedules a redraw whenever a path goes; removed in map.remove()'s
   * arbitrary order, a path after its renderer schedules one onto a dead canvas. Paths first,
   * then the map: the renderer's own removal cancels what they scheduled.
   */
  function dispose() {
    map.eachLayer((l) => {
      if (!(l instanceof L.Renderer)) map.removeLayer(l);
    });
    map.remove();
  }

  return { map, setOverlay, fit, dispose };
}

/** The overlay form: an image file and its bounds in metres, kept for the session only. */
export function overlayControls(view) {
  const box = document.createElement('details');
  box.className = 'overlay-form';
  box.innerHTML = `<summary>Image overlay</summary>
    <input type="file" accept="image/*" data-f="file">
    <label>W <input type="number" step="any" data-f="minE" value="-100"></label>
    <label>E <input type="number" step="any" data-f="maxE" value="100"></label>
    <label>S <input type="number" step="any" data-f="minN" value="-100"></label>
    <label>N <input type="number" step="any" data-f="maxN" value="100"></label>
    <button type="button" data-f="apply">Show</button>
    <button type="button" data-f="clear">Remove</button>
    <span class="error" data-f="err"></span>`;
  const f = (k) => box.querySelector(`[data-f="${k}"]`);
  f('apply').onclick = () => {
    const file = f('file').files[0];
    const b = Object.fromEntries(['minE', 'maxE', 'minN', 'maxN'].map((k) => [k, Number(f(k).value)]));
    if (!file) return void (f('err').textContent = 'choose an image file first');
    if (!(b.maxE > b.minE && b.maxN > b.minN)) {
      return void (f('err').textContent = 'bounds: E must exceed W and N must exceed S');
    }
    f('err').textContent = '';
    view.setOverlay(URL.createObjectURL(file), b);
  };
  f('clear').onclick = () => view.setOverlay(null);
  return box;
}
