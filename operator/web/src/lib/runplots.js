// Pure helpers for the Runs page: the distance along the run (cross-track is plotted against
// where on the lap it happened, not when), the loop's wake-up jitter histogram, and a scan reply
// (operator/API.md, GET /api/runs/ID/scans) as Leaflet coordinates.

/**
 * Cumulative distance driven, in metres, at each sample of the series' east_m / north_m.
 * Non-finite positions add nothing (the estimate before its first fix).
 */
export function alongTrack_m(east_m, north_m) {
  if (east_m.length !== north_m.length) {
    throw new RangeError(`alongTrack_m: ${east_m.length} east values, ${north_m.length} north`);
  }
  const out = new Array(east_m.length);
  let s = 0;
  let last = null;
  for (let i = 0; i < east_m.length; ++i) {
    const e = east_m[i];
    const n = north_m[i];
    if (Number.isFinite(e) && Number.isFinite(n)) {
      if (last) s += Math.hypot(e - last[0], n - last[1]);
      last = [e, n];
    }
    out[i] = s;
  }
  return out;
}

/**
 * The samples where the route terms exist (the car followed a route): x and y with the null
 * (no route) samples left out, so a plot against distance shows only the laps driven.
 */
export function routeSamples(x, y) {
  const xs = [];
  const ys = [];
  for (let i = 0; i < y.length; ++i) {
    if (Number.isFinite(y[i]) && Number.isFinite(x[i])) {
      xs.push(x[i]);
      ys.push(y[i]);
    }
  }
  return { x: xs, y: ys };
}

/**
 * Wake-up latency histogram, µs: bins over [0, the q-quantile] so one long stall does not
 * squeeze the body into a single bar; the samples past it are counted in `over`.
 */
export function jitterHistogram(latency_us, bins = 40, q = 0.999) {
  const finite = latency_us.filter(Number.isFinite).sort((a, b) => a - b);
  if (finite.length === 0) return null;
  const top = finite[Math.min(finite.length - 1, Math.floor(q * finite.length))];
  const hi = Math.max(top, finite[0] + 1, 1);
  const counts = new Array(bins).fill(0);
  const width = hi / bins;
  let over = 0;
  for (const v of finite) {
    if (v > hi) {
      ++over;
      continue;
    }
    counts[Math.min(bins - 1, Math.max(0, Math.floor(v / width)))] += 1;
  }
  return {
    edges: counts.map((_, i) => i * width),
    counts,
    over,
    p50: finite[Math.floor(0.5 * (finite.length - 1))],
    max: finite[finite.length - 1],
  };
}

/**
 * A scan reply in Leaflet's [north, east] order: its points, the edges' line pieces and the
 * posts; anything the reply lacks comes out empty.
 */
export function scanShapes(scan) {
  const ll = ([e, n]) => [n, e];
  const edges = [scan?.left_edge, scan?.right_edge].filter((x) => Array.isArray(x) && x.length >= 2);
  return {
    points: (scan?.points ?? []).map(ll),
    edges: edges.map((line) => line.map(ll)),
    posts: (scan?.posts ?? []).map((p) => [p.north_m, p.east_m]),
    car: scan?.pose ?? null,
  };
}
