import { test } from 'node:test';
import assert from 'node:assert/strict';
import { History } from '../src/lib/undo.js';

test('undo walks back and redo forward through every push', () => {
  const h = new History('a');
  h.push('b');
  h.push('c');
  assert.equal(h.undo(), 'b');
  assert.equal(h.undo(), 'a');
  assert.equal(h.canUndo(), false);
  assert.equal(h.undo(), 'a', 'undo past the start stays at the start');
  assert.equal(h.redo(), 'b');
  assert.equal(h.redo(), 'c');
  assert.equal(h.canRedo(), false);
  assert.equal(h.redo(), 'c');
});

test('an edit after an undo drops the redo branch', () => {
  const h = new History(1);
  h.push(2);
  h.push(3);
  h.undo();
  h.push(4);
  assert.equal(h.canRedo(), false);
  assert.equal(h.undo(), 2);
  assert.equal(h.undo(), 1);
});

test('pushing the same object is no step', () => {
  const m = { x: 1 };
  const h = new History(m);
  h.push(m);
  assert.equal(h.canUndo(), false);
});

test('the limit keeps exactly that many steps behind the present', () => {
  const limit = 5;
  const h = new History(0, limit);
  for (let i = 1; i <= 20; ++i) h.push(i);
  let steps = 0;
  while (h.canUndo()) {
    h.undo();
    steps += 1;
  }
  assert.equal(steps, 5);
  assert.equal(h.present, 15);
});

test('reset leaves nothing to undo or redo', () => {
  const h = new History('a');
  h.push('b');
  h.undo();
  h.reset('z');
  assert.equal(h.present, 'z');
  assert.equal(h.canUndo(), false);
  assert.equal(h.canRedo(), false);
});

test('a bad limit is refused by name', () => {
  assert.throws(() => new History(0, 0), /History limit must be an integer >= 1, got 0/);
  assert.throws(() => new History(0, 1.5), /History limit/);
});
