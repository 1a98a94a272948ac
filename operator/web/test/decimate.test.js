import { test } from 'node:test';
import assert from 'node:assert/strict';
import { decimateMinMax, StripBuffer, histogram } from '../src/lib/decimate.js';

const range = (n, f = (i) => i) => Array.from({ length: n }, (_, i) => f(i));

test('a short series passes through unchanged (a copy)', () => {
  const t = [0, 1, 2];
  const s = { y: [5, 6, 7] };
  const d = decimateMinMax(t, s, 10);
  assert.deepEqual(d, { t: [0, 1, 2], series: { y: [5, 6, 7] } });
  assert.notEqual(d.series.y, s.y);
});

test('at most two points a bucket, and one spike survives', () => {
  const n = 10000;
  const t = range(n, (i) => i * 0.01);
  const y = range(n, () => 0);
  y[4321] = 9.5; // a cross-track peak one cycle long
  y[777] = -3;
  const d = decimateMinMax(t, { y }, 100);
  assert.ok(d.t.length <= 200, `got ${d.t.length} points`);
  assert.ok(d.series.y.includes(9.5), 'the peak is kept');
  assert.ok(d.series.y.includes(-3), 'the trough is kept');
  const at = d.series.y.indexOf(9.5);
  assert.equal(d.t[at], t[4321], 'the peak keeps its own time');
});

test('the output stays in time order and series stay aligned', () => {
  const n = 5000;
  const t = range(n, (i) => i);
  const a = range(n, (i) => Math.sin(i / 37));
  const b = range(n, (i) => i * 2);
  const d = decimateMinMax(t, { a, b }, 64, 'a');
  for (let i = 1; i < d.t.length; ++i) assert.ok(d.t[i] > d.t[i - 1]);
  d.t.forEach((ti, i) => assert.equal(d.series.b[i], ti * 2));
});

test('mismatched lengths and bad bucket counts are refused by name', () => {
  assert.throws(() => decimateMinMax([0, 1], { speed: [1] }, 4), /series 'speed' has 1 values, t has 2/);
  assert.throws(() => decimateMinMax([0], { y: [0] }, 0), /buckets must be an integer >= 1, got 0/);
});

test('the strip buffer keeps the newest capacity samples', () => {
  const b = new StripBuffer(['v', 'w'], 3);
  for (let i = 0; i < 5; ++i) b.push(i, { v: i * 10, w: i === 4 ? NaN : i });
  assert.deepEqual(b.columns(), [[2, 3, 4], [20, 30, 40], [2, 3, null]]);
  assert.deepEqual(b.columns(['w']), [[2, 3, 4], [2, 3, null]]);
});

test('a missing value is a gap, not a zero', () => {
  const b = new StripBuffer(['wake_latency_us'], 4);
  b.push(0, {});
  assert.deepEqual(b.columns(), [[0], [null]]);
});

test('histogram counts land in their bins, outliers clamped', () => {
  const h = histogram([0, 0.5, 1, 9.99, 10, 50, -3, NaN], 10, 0, 10);
  assert.equal(h.counts.reduce((a, c) => a + c, 0), 7, 'NaN is left out');
  assert.equal(h.counts[0], 3); // 0, 0.5 and the clamped -3
  assert.equal(h.counts[1], 1);
  assert.equal(h.counts[9], 3); // 9.99, 10 and the clamped 50
  assert.deepEqual(h.edges.slice(0, 3), [0, 1, 2]);
  assert.throws(() => histogram([], 10, 1, 1), /need hi > lo/);
});
