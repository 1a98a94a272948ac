import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as edit from '../src/lib/mapedit.js';
import { History } from '../src/lib/undo.js';

const base = () => edit.normalizeMap({
  name: 'lap', closed: true,
  waypoints: [{ east_m: 0, north_m: 0, speed_limit_mps: 5 }, { east_m: 10, north_m: 0, speed_limit_mps: 3 }],
});

test('normalize fills what a legacy map lacks and refuses a broken one by field', () => {
  const m = edit.normalizeMap({ name: 'x', closed: 1, waypoints: [{ east_m: 1, north_m: 2 }] });
  assert.deepEqual(m, { name: 'x', closed: true, datum: null, waypoints: [{ east_m: 1, north_m: 2, speed_limit_mps: 0, left_edge_m: 0, right_edge_m: 0 }], fence_posts: [], detected_posts: [] });
  assert.throws(() => edit.normalizeMap({ name: '', waypoints: [] }), /map.name must be a non-empty string/);
  assert.throws(() => edit.normalizeMap({ name: 'x', waypoints: [{ east_m: 'a', north_m: 0 }] }), /waypoints\[0\]\.east_m must be a finite number/);
  assert.throws(() => edit.normalizeMap({ name: 'x' }), /map.waypoints must be an array/);
});

test('edits return new maps and leave the old untouched', () => {
  const m = base();
  const frozen = JSON.stringify(m);
  const a = edit.addWaypoint(m, { east_m: 5, north_m: 1 }, 1);
  const b = edit.moveWaypoint(a, 0, { east_m: -1, north_m: -1 });
  const c = edit.deleteWaypoint(b, 2);
  const d = edit.setSpeedLimit(c, 0, 7.5);
  assert.equal(JSON.stringify(m), frozen);
  assert.deepEqual(a.waypoints[1], { east_m: 5, north_m: 1, speed_limit_mps: 5, left_edge_m: 0, right_edge_m: 0 }, 'takes the limit of the one before');
  assert.deepEqual(b.waypoints[0], { east_m: -1, north_m: -1, speed_limit_mps: 5, left_edge_m: 0, right_edge_m: 0 });
  assert.equal(c.waypoints.length, 2);
  assert.equal(d.waypoints[0].speed_limit_mps, 7.5);
});

test('road edges survive normalising and every edit; a new waypoint takes its neighbour\'s', () => {
  const m = edit.normalizeMap({
    name: 'edged', closed: true, racing_line: [{ east_m: 0, north_m: 1 }],
    waypoints: [{ east_m: 0, north_m: 0, left_edge_m: 3, right_edge_m: 2.5 }, { east_m: 10, north_m: 0, left_edge_m: 4, right_edge_m: 1 }],
  });
  assert.equal(m.racing_line, undefined, 'the line is the server\'s, recomputed from the edges');
  const a = edit.addWaypoint(m, { east_m: 5, north_m: 1 }, 1);
  assert.equal(a.waypoints[1].left_edge_m, 3);
  assert.equal(a.waypoints[1].right_edge_m, 2.5);
  const b = edit.moveWaypoint(a, 2, { east_m: 11, north_m: 0 });
  assert.equal(b.waypoints[2].left_edge_m, 4);
  assert.throws(() => edit.normalizeMap({ name: 'x', waypoints: [{ east_m: 0, north_m: 0, left_edge_m: 'wide' }] }), /waypoints\[0\]\.left_edge_m must be a finite number/);
});

test('fence posts: add, move, delete; open or closed', () => {
  let m = edit.addFencePost(base(), { east_m: 3, north_m: 4 });
  m = edit.addFencePost(m, { east_m: 6, north_m: 8 });
  m = edit.moveFencePost(m, 0, { east_m: 1, north_m: 1 });
  m = edit.deleteFencePost(m, 1);
  assert.deepEqual(m.fence_posts, [{ east_m: 1, north_m: 1 }]);
  assert.equal(edit.setClosed(m, false).closed, false);
});

test('out-of-range indices and bad values are refused by name, nothing changed', () => {
  const m = base();
  assert.throws(() => edit.moveWaypoint(m, 2, { east_m: 0, north_m: 0 }), /waypoint index 2 is out of range \(0..1\)/);
  assert.throws(() => edit.deleteFencePost(m, 0), /fence post index 0 is out of range/);
  assert.throws(() => edit.addWaypoint(m, { east_m: 0, north_m: 0 }, 3), /insertion index 3 is out of range \(0..2\)/);
  assert.throws(() => edit.setSpeedLimit(m, 0, -0.1), /speed_limit_mps must be >= 0, got -0.1/);
  assert.throws(() => edit.setSpeedLimit(m, 0, NaN), /speed_limit_mps must be a finite number/);
  assert.throws(() => edit.addFencePost(m, { east_m: Infinity, north_m: 0 }), /fence post.east_m must be a finite number/);
  assert.doesNotThrow(() => edit.setSpeedLimit(m, 0, 0));
  assert.equal(m.waypoints.length, 2);
});

test('names: safe file names only', () => {
  assert.equal(edit.rename(base(), 'paper-loop_2').name, 'paper-loop_2');
  assert.equal(edit.rename(base(), 'x'.repeat(64)).name.length, 64);
  for (const bad of ['', '../x', '.hidden', 'a.b', 'a b', 'x'.repeat(65)]) {
    assert.throws(() => edit.rename(base(), bad), /map name/);
  }
});

test('an editing session undoes and redoes through the History', () => {
  const h = new History(base());
  h.push(edit.addWaypoint(h.present, { east_m: 5, north_m: 5 }));
  h.push(edit.moveWaypoint(h.present, 2, { east_m: 6, north_m: 6 }));
  h.push(edit.deleteWaypoint(h.present, 0));
  assert.equal(h.present.waypoints.length, 2);
  h.undo();
  assert.deepEqual(h.present.waypoints[2], { east_m: 6, north_m: 6, speed_limit_mps: 3, left_edge_m: 0, right_edge_m: 0 });
  h.undo();
  assert.deepEqual(h.present.waypoints[2], { east_m: 5, north_m: 5, speed_limit_mps: 3, left_edge_m: 0, right_edge_m: 0 });
  h.redo();
  h.redo();
  assert.equal(h.present.waypoints.length, 2);
});
