// Plane geometry in the map's local metres (ENU at the datum). Leaflet's CRS.Simple takes
// [y, x] = [north_m, east_m], so the one conversion lives here.

/** @param {{east_m: number, north_m: number}} p */
export function toLatLng(p) {
  return [p.north_m, p.east_m];
}

/**
 * A polyline's Leaflet positions; a closed one (a lap) ends back at its first point. The racing
 * line (POST /api/maps/preview's racing_line) lists a lap's points once.
 */
export function lineLatLngs(points, closed) {
  const ll = (points ?? []).map(toLatLng);
  return closed && ll.length > 2 ? [...ll, ll[0]] : ll;
}

/** @param {{lat: number, lng: number}} ll */
export function fromLatLng(ll) {
  return { east_m: ll.lng, north_m: ll.lat };
}

export function distance_m(a, b) {
  return Math.hypot(a.east_m - b.east_m, a.north_m - b.north_m);
}

/** Distance from p to the segment ab. */
export function distanceToSegment_m(p, a, b) {
  const de = b.east_m - a.east_m;
  const dn = b.north_m - a.north_m;
  const len2 = de * de + dn * dn;
  if (len2 === 0) return distance_m(p, a);
  let u = ((p.east_m - a.east_m) * de + (p.north_m - a.north_m) * dn) / len2;
  u = Math.max(0, Math.min(1, u));
  return Math.hypot(p.east_m - (a.east_m + u * de), p.north_m - (a.north_m + u * dn));
}

/** Index of the point nearest p within max_m, or -1. */
export function nearestIndex(points, p, max_m = Infinity) {
  let best = -1;
  let bestD = max_m;
  points.forEach((q, i) => {
    const d = distance_m(p, q);
    if (d <= bestD) {
      best = i;
      bestD = d;
    }
  });
  return best;
}

/**
 * Where a new waypoint at p belongs: after the point that starts the nearest leg (the closing
 * leg too on a closed lap), so a click beside the route splits that leg instead of appending a
 * stray point at the far end. An open route extends at whichever end is nearer when p lies
 * beyond it.
 */
export function insertionIndex(points, p, closed) {
  const n = points.length;
  if (n < 2) return n;
  let bestLeg = -1;
  let bestD = Infinity;
  const legs = closed ? n : n - 1;
  for (let i = 0; i < legs; ++i) {
    const d = distanceToSegment_m(p, points[i], points[(i + 1) % n]);
    if (d < bestD) {
      bestD = d;
      bestLeg = i;
    }
  }
  if (!closed) {
    if (distance_m(p, points[0]) <= bestD && bestLeg === 0) return 0;
    if (distance_m(p, points[n - 1]) <= bestD && bestLeg === n - 2) return n;
  }
  return bestLeg + 1;
}

/** A 1-2-5 grid spacing that gives about `lines` lines over span_m. */
export function gridSpacing_m(span_m, lines = 10) {
  if (!(span_m > 0)) return 1;
  const raw = span_m / lines;
  const decade = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) {
    if (m * decade >= raw) return m * decade;
  }
  return 10 * decade;
}

/**
 * The metric grid's lines inside a view: each is [[n0, e0], [n1, e1]] in Leaflet's order, with
 * `major` set every fifth line. At most max_lines per axis so a zoomed-out view cannot build
 * millions of polylines.
 */
export function gridLines(view, spacing_m, max_lines = 200) {
  const { minE, maxE, minN, maxN } = view;
  if (!(spacing_m > 0)) throw new RangeError(`grid spacing must be > 0 m, got ${spacing_m}`);
  const out = [];
  const e0 = Math.ceil(minE / spacing_m);
  const e1 = Math.floor(maxE / spacing_m);
  const n0 = Math.ceil(minN / spacing_m);
  const n1 = Math.floor(maxN / spacing_m);
  if (e1 - e0 > max_lines || n1 - n0 > max_lines) return out;
  for (let k = e0; k <= e1; ++k) {
    const e = k * spacing_m;
    out.push({ major: k % 5 === 0, coords: [[minN, e], [maxN, e]] });
  }
  for (let k = n0; k <= n1; ++k) {
    const n = k * spacing_m;
    out.push({ major: k % 5 === 0, coords: [[n, minE], [n, maxE]] });
  }
  return out;
}

/** Unit vectors of a compass heading (0 = north, clockwise): forward and left, in ENU. */
export function headingAxes(heading_rad) {
  const fe = Math.sin(heading_rad);
  const fn = Math.cos(heading_rad);
  return { forward: { east_m: fe, north_m: fn }, left: { east_m: -fn, north_m: fe } };
}

/** The car as a triangle of length_m pointing along its heading, in Leaflet's order. */
export function carTriangle(pose, length_m = 2.5) {
  const { forward, left } = headingAxes(pose.heading_rad);
  const at = (f, l) => [
    pose.north_m + f * forward.north_m + l * left.north_m,
    pose.east_m + f * forward.east_m + l * left.east_m,
  ];
  return [at(length_m * 0.6, 0), at(-length_m * 0.4, length_m * 0.35), at(-length_m * 0.4, -length_m * 0.35)];
}

/**
 * The lidar's road edges as two lines beside the car, ahead from its position: the state's
 * left_edge_m / right_edge_m are lateral distances, negative when no edge was seen.
 */
export function edgeLines(pose, left_edge_m, right_edge_m, ahead_m = 15) {
  const { forward, left } = headingAxes(pose.heading_rad);
  const line = (lateral_m) => [0, ahead_m].map((f) => [
    pose.north_m + f * forward.north_m + lateral_m * left.north_m,
    pose.east_m + f * forward.east_m + lateral_m * left.east_m,
  ]);
  const out = [];
  if (left_edge_m >= 0) out.push(line(left_edge_m));
  if (right_edge_m >= 0) out.push(line(-right_edge_m));
  return out;
}

/**
 * The car's trail: a new point only once the car moved min_step_m (a car at rest adds none),
 * and at most `capacity` points.
 */
export class Trail {
  constructor(capacity = 2000, min_step_m = 0.2) {
    this.capacity = capacity;
    this.min_step_m = min_step_m;
    this.points = [];
  }

  /** @returns {boolean} whether the point was added */
  add(p) {
    const last = this.points[this.points.length - 1];
    if (last && distance_m(last, p) < this.min_step_m) return false;
    this.points.push({ east_m: p.east_m, north_m: p.north_m });
    if (this.points.length > this.capacity) this.points.shift();
    return true;
  }

  /** Total length of the trail in metres. */
  length_m() {
    let s = 0;
    for (let i = 1; i < this.points.length; ++i) s += distance_m(this.points[i - 1], this.points[i]);
    return s;
  }
}

/** The bounding box of points, padded by pad_m, or null for none. */
export function bounds(points, pad_m = 0) {
  if (points.length === 0) return null;
  let minE = Infinity, maxE = -Infinity, minN = Infinity, maxN = -Infinity;
  for (const p of points) {
    minE = Math.min(minE, p.east_m);
    maxE = Math.max(maxE, p.east_m);
    minN = Math.min(minN, p.north_m);
    maxN = Math.max(maxN, p.north_m);
  }
  return { minE: minE - pad_m, maxE: maxE + pad_m, minN: minN - pad_m, maxN: maxN + pad_m };
}
