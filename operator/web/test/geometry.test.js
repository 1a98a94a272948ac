import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  toLatLng, fromLatLng, distanceToSegment_m, nearestIndex, insertionIndex, gridSpacing_m,
  gridLines, headingAxes, carTriangle, edgeLines, Trail, bounds, lineLatLngs,
} from '../src/lib/geometry.js';

const P = (east_m, north_m) => ({ east_m, north_m });
const near = (a, b, eps = 1e-9) => assert.ok(Math.abs(a - b) <= eps, `${a} != ${b}`);

test('Leaflet order is [north, east] and back', () => {
  assert.deepEqual(toLatLng(P(3, 7)), [7, 3]);
  assert.deepEqual(fromLatLng({ lat: 7, lng: 3 }), P(3, 7));
});

test('a lap\'s line closes back to its first point, an open one does not', () => {
  const pts = [P(0, 0), P(10, 0), P(10, 10)];
  assert.deepEqual(lineLatLngs(pts, true), [[0, 0], [0, 10], [10, 10], [0, 0]]);
  assert.deepEqual(lineLatLngs(pts, false), [[0, 0], [0, 10], [10, 10]]);
  assert.deepEqual(lineLatLngs(undefined, true), []);
});

test('distance to a segment: inside, beyond either end, degenerate', () => {
  near(distanceToSegment_m(P(5, 2), P(0, 0), P(10, 0)), 2);
  near(distanceToSegment_m(P(13, 4), P(0, 0), P(10, 0)), 5);
  near(distanceToSegment_m(P(-3, -4), P(0, 0), P(10, 0)), 5);
  near(distanceToSegment_m(P(3, 4), P(0, 0), P(0, 0)), 5);
});

test('nearest index honours the radius just inside and just outside', () => {
  const pts = [P(0, 0), P(10, 0)];
  assert.equal(nearestIndex(pts, P(9, 0)), 1);
  assert.equal(nearestIndex(pts, P(12.99, 0), 3), 1);
  assert.equal(nearestIndex(pts, P(13.01, 0), 3), -1);
});

test('a click beside a leg splits that leg; a closed lap has its closing leg', () => {
  const square = [P(0, 0), P(10, 0), P(10, 10), P(0, 10)];
  assert.equal(insertionIndex(square, P(5, -1), true), 1);
  assert.equal(insertionIndex(square, P(11, 5), true), 2);
  assert.equal(insertionIndex(square, P(-1, 5), true), 4, 'closing leg 3 -> 0');
  assert.equal(insertionIndex(square, P(-1, 5), false), 0, 'open: beyond the start extends it');
  assert.equal(insertionIndex([P(0, 0), P(10, 0)], P(15, 0), false), 2, 'beyond the end appends');
  assert.equal(insertionIndex([], P(1, 1), true), 0);
  assert.equal(insertionIndex([P(0, 0)], P(1, 1), true), 1);
});

test('grid spacing is 1-2-5 and grows with the span', () => {
  assert.equal(gridSpacing_m(100, 10), 10);
  assert.equal(gridSpacing_m(150, 10), 20);
  assert.equal(gridSpacing_m(400, 10), 50);
  assert.equal(gridSpacing_m(7, 10), 1);
  assert.equal(gridSpacing_m(0), 1);
});

test('grid lines cover the view on spacing multiples, every fifth major, bounded', () => {
  const lines = gridLines({ minE: -12, maxE: 31, minN: 0, maxN: 10 }, 10);
  const easts = lines.filter((l) => l.coords[0][1] === l.coords[1][1]).map((l) => l.coords[0][1]);
  assert.deepEqual(easts, [-10, 0, 10, 20, 30]);
  assert.equal(lines.find((l) => l.coords[0][1] === 0 && l.coords[0][0] === 0).major, true);
  assert.equal(gridLines({ minE: 0, maxE: 1e6, minN: 0, maxN: 1 }, 1).length, 0, 'too many lines: none');
  assert.throws(() => gridLines({ minE: 0, maxE: 1, minN: 0, maxN: 1 }, 0), /grid spacing must be > 0 m/);
});

test('compass heading: 0 is north, pi/2 east; left is 90 degrees anticlockwise', () => {
  const n = headingAxes(0);
  near(n.forward.north_m, 1);
  near(n.left.east_m, -1);
  const e = headingAxes(Math.PI / 2);
  near(e.forward.east_m, 1);
  near(e.left.north_m, 1);
});

test('the car triangle points along the heading', () => {
  const [tip] = carTriangle({ east_m: 10, north_m: 20, heading_rad: Math.PI / 2 }, 2);
  near(tip[0], 20);
  near(tip[1], 11.2);
});

test('edges: lines at the lateral distances, none when negative', () => {
  const pose = { east_m: 0, north_m: 0, heading_rad: 0 };
  const both = edgeLines(pose, 3, 4, 10);
  assert.equal(both.length, 2);
  near(both[0][0][1], -3); // left of a north-facing car is west
  near(both[1][0][1], 4);
  near(both[0][1][0], 10);
  assert.equal(edgeLines(pose, -1, 4).length, 1);
  assert.equal(edgeLines(pose, -1, -1).length, 0);
});

test('the trail skips steps under min_step_m and keeps capacity points', () => {
  const t = new Trail(3, 0.2);
  assert.equal(t.add(P(0, 0)), true);
  assert.equal(t.add(P(0.19, 0)), false);
  assert.equal(t.add(P(0.21, 0)), true);
  t.add(P(1, 0));
  t.add(P(2, 0));
  assert.equal(t.points.length, 3);
  assert.deepEqual(t.points[0], P(0.21, 0));
  near(t.length_m(), 1.79);
});

test('bounds pad the box, null for no points', () => {
  assert.deepEqual(bounds([P(1, 2), P(-3, 5)], 1), { minE: -4, maxE: 2, minN: 1, maxN: 6 });
  assert.equal(bounds([]), null);
});
