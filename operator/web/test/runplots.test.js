import { test } from 'node:test';
import assert from 'node:assert/strict';
import { alongTrack_m, jitterHistogram, routeSamples, scanShapes } from '../src/lib/runplots.js';

test('distance along the run adds each step, and skips positions without a fix', () => {
  const d = alongTrack_m([0, 3, NaN, 3, 3], [0, 4, NaN, 4, 10]);
  assert.deepEqual(d, [0, 5, 5, 5, 11]);
  assert.throws(() => alongTrack_m([0, 1], [0]), /2 east values, 1 north/);
});

test('route samples keep only the cycles that followed a route, in order', () => {
  const r = routeSamples([0, 1, 2, 3, 4], [null, 0.25, null, -0.5, NaN]);
  assert.deepEqual(r, { x: [1, 3], y: [0.25, -0.5] });
  assert.deepEqual(routeSamples([0, 1], [null, null]), { x: [], y: [] });
});

test('the jitter histogram spans up to the 99.9th percentile and counts the rest as over', () => {
  const lat = Array.from({ length: 1000 }, (_, i) => (i % 100) + 0.5); // 0.5 .. 99.5 µs
  lat.push(50000); // one 50 ms stall
  const h = jitterHistogram(lat, 10);
  assert.equal(h.counts.length, 10);
  assert.equal(h.over, 1, 'the stall is past the top bin, counted');
  assert.equal(h.counts.reduce((a, b) => a + b, 0) + h.over, lat.length, 'nothing lost');
  assert.ok(h.edges[9] < 100, `the top bin starts below 100 µs, not at the stall: ${h.edges[9]}`);
  assert.equal(h.max, 50000);
  assert.equal(h.p50, 50.5);
  assert.equal(jitterHistogram([null, NaN]), null);
});

test('a scan reply becomes Leaflet [north, east] shapes; a reply without edges draws none', () => {
  const s = scanShapes({
    points: [[1, 2], [3, 4]],
    left_edge: [[0, 0], [0, 6]],
    right_edge: null,
    posts: [{ east_m: 5, north_m: 7, hits: 3 }],
    pose: { east_m: 1, north_m: 1, heading_rad: 0 },
  });
  assert.deepEqual(s.points, [[2, 1], [4, 3]]);
  assert.deepEqual(s.edges, [[[0, 0], [6, 0]]]);
  assert.deepEqual(s.posts, [[7, 5]]);
  assert.deepEqual(s.car, { east_m: 1, north_m: 1, heading_rad: 0 });
  assert.deepEqual(scanShapes({}), { points: [], edges: [], posts: [], car: null });
});
