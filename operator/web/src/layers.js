// Map layers shared by Live and the editor: the route as the controller will follow it (the
// preview's spline, coloured by its speed profile), the racing line inside the road edges
// (read-only: computed by the C++ from the edges), the places it cannot drive, the posts.
import L from 'leaflet';
import { lineLatLngs, toLatLng } from './lib/geometry.js';

/** Speed -> colour, slow red through fast blue, over [0, max_mps]. */
export function speedColour(speed_mps, max_mps) {
  const f = max_mps > 0 ? Math.min(1, Math.max(0, speed_mps / max_mps)) : 0;
  return `hsl(${Math.round(f * 220)}, 80%, 42%)`;
}

/**
 * Draws a preview reply (operator/API.md, POST /api/maps/preview) into `group`; `closed`: the
 * map is a lap, so its racing line closes.
 */
export function drawPreview(group, preview, closed = false) {
  group.clearLayers();
  const line = lineLatLngs(preview?.racing_line, closed);
  if (line.length >= 2) {
    // Under the spline (which then runs along it): wide and pale, so both stay visible.
    L.polyline(line, { color: '#b0f', weight: 7, opacity: 0.35, interactive: false, className: 'racing-line' })
      .addTo(group);
  }
  const spline = preview?.spline ?? [];
  const max = spline.reduce((m, p) => Math.max(m, p.speed_mps ?? 0), 0);
  // One polyline per segment so the colour follows the profile; a lap is a few thousand
  // samples at most, which Leaflet's canvas renderer draws in a frame.
  for (let i = 1; i < spline.length; ++i) {
    L.polyline([toLatLng(spline[i - 1]), toLatLng(spline[i])], {
      color: speedColour(spline[i].speed_mps, max),
      weight: 3,
      interactive: false,
    }).addTo(group);
  }
  for (const bad of preview?.infeasible ?? []) {
    L.circleMarker(toLatLng(bad), { radius: 7, color: '#c00', weight: 2, fillOpacity: 0.3, className: 'infeasible' })
      .bindTooltip(`s = ${bad.s_m.toFixed(1)} m: ${bad.why}`)
      .addTo(group);
  }
}

export function drawPosts(group, posts, { colour = '#333', radius = 4, className = 'post' } = {}) {
  group.clearLayers();
  for (const p of posts ?? []) {
    L.circleMarker(toLatLng(p), { radius, color: colour, fillOpacity: 0.9, weight: 1, className }).addTo(group);
  }
}

export function drawWaypoints(group, waypoints, closed) {
  group.clearLayers();
  if (!waypoints?.length) return;
  const ll = waypoints.map(toLatLng);
  L.polyline(closed ? [...ll, ll[0]] : ll, { color: '#666', weight: 1, dashArray: '4 4', interactive: false }).addTo(group);
  waypoints.forEach((w, i) =>
    L.circleMarker(toLatLng(w), { radius: 3, color: '#444', fillOpacity: 1, className: 'waypoint' })
      .bindTooltip(`#${i}${w.speed_limit_mps > 0 ? ` ≤ ${w.speed_limit_mps} m/s` : ''}`)
      .addTo(group),
  );
}
