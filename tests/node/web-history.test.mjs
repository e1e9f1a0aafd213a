// The page's undo and redo (web/history.js): states come back in order, a new edit drops the
// redoable ones, edits that change nothing are not recorded, and the oldest go past the limit.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { History } from '../../web/history.js';

/** Applies edits a -> b -> c ... to a fresh history; returns it and the current state. */
function edited(states, limit, maxChars) {
  const h = new History(limit, maxChars);
  for (let i = 1; i < states.length; ++i) h.record(states[i - 1], states[i]);
  return h;
}

test('undo walks back through every recorded state and redo walks forward again', () => {
  const h = edited(['a', 'b', 'c', 'd']);
  let current = 'd';
  const back = [];
  while (h.canUndo) {
    current = h.undo(current);
    back.push(current);
  }
  assert.deepEqual(back, ['c', 'b', 'a']);
  assert.equal(h.undo(current), null, 'nothing before the first state');
  const forward = [];
  while (h.canRedo) {
    current = h.redo(current);
    forward.push(current);
  }
  assert.deepEqual(forward, ['b', 'c', 'd']);
  assert.equal(h.redo(current), null);
});

test('a new edit after an undo drops the states that could have been redone', () => {
  const h = edited(['a', 'b', 'c']);
  const current = h.undo('c');
  assert.equal(current, 'b');
  assert.ok(h.canRedo);
  h.record(current, 'x');
  assert.equal(h.canRedo, false);
  assert.equal(h.undo('x'), 'b');
  assert.equal(h.undo('b'), 'a');
});

test('an edit that leaves the state as it was is not recorded', () => {
  const h = new History();
  assert.equal(h.record('a', 'a'), false);
  assert.equal(h.canUndo, false);
  assert.equal(h.record('a', 'b'), true);
  assert.equal(h.canUndo, true);
});

test('past its limit the history forgets the oldest states first', () => {
  const h = edited(['s0', 's1', 's2', 's3', 's4'], 2);
  assert.equal(h.undo('s4'), 's3');
  assert.equal(h.undo('s3'), 's2');
  assert.equal(h.canUndo, false);
});

test('past its size in characters the history forgets the oldest states, keeping the last', () => {
  const h = edited(['a'.repeat(4), 'b'.repeat(4), 'c'.repeat(4), 'd'.repeat(4)], 100, 10);
  assert.equal(h.undo('dddd'), 'cccc');
  assert.equal(h.undo('cccc'), 'bbbb');
  assert.equal(h.canUndo, false, '8 characters fit in 10, 12 do not');
  assert.equal(h.redo('bbbb'), 'cccc');
  const big = edited(['x'.repeat(50), 'y'], 100, 10);
  assert.equal(big.undo('y'), 'x'.repeat(50), 'one step is kept whatever its size');
});

test('clear forgets both directions', () => {
  const h = edited(['a', 'b', 'c']);
  h.undo('c');
  h.clear();
  assert.equal(h.canUndo, false);
  assert.equal(h.canRedo, false);
});

test('a limit that is not a positive integer is refused', () => {
  for (const limit of [0, -1, 1.5, Number.NaN]) {
    assert.throws(() => new History(limit), /history limit must be a positive integer/);
  }
  assert.throws(() => new History(10, 0), /history size must be positive/);
});
