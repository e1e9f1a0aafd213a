// The editor's plane geometry (web/geometry.js): inside tests, distances, centroids, rectangles,
// and which target a pointer picks.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  centroid, distanceToPolygonEdge, distanceToSegment, obstacleAt, pick, pointInPolygon, rectangle,
  roundTo, translate,
} from '../../web/geometry.js';

const close = (a, b, tol = 1e-12) => assert.ok(Math.abs(a - b) <= tol, `${a} != ${b}`);
const square = [[0, 0], [2, 0], [2, 2], [0, 2]];
// A U shape opening upwards: its notch (1.5, 2.5) is outside.
const notched = [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]];

test('points inside a convex and a non-convex polygon, in either orientation', () => {
  for (const polygon of [square, [...square].reverse()]) {
    assert.equal(pointInPolygon([1, 1], polygon), true);
    assert.equal(pointInPolygon([3, 1], polygon), false);
    assert.equal(pointInPolygon([-0.1, 1], polygon), false);
  }
  assert.equal(pointInPolygon([0.5, 2.5], notched), true);
  assert.equal(pointInPolygon([1.5, 2.5], notched), false, 'the notch is outside');
  assert.equal(pointInPolygon([1.5, 0.5], notched), true);
});

test('distance to a segment is to its nearest point, ends included', () => {
  close(distanceToSegment([1, 1], [0, 0], [2, 0]), 1);
  close(distanceToSegment([3, 0], [0, 0], [2, 0]), 1, 1e-12);
  close(distanceToSegment([-3, 4], [0, 0], [2, 0]), 5);
  close(distanceToSegment([1, 1], [0, 0], [0, 0]), Math.SQRT2, 1e-12);
  close(distanceToPolygonEdge([1, 1.5], square), 0.5);
});

test('the centroid is the area centroid, and the vertices\' mean for a flat polygon', () => {
  const [cx, cy] = centroid([[0, 0], [4, 0], [4, 2], [0, 2]]);
  close(cx, 2);
  close(cy, 1);
  const [tx, ty] = centroid([[0, 0], [3, 0], [0, 3]]);
  close(tx, 1);
  close(ty, 1);
  assert.deepEqual(centroid([[0, 0], [1, 1], [2, 2]]), [1, 1]);
});

test('a rectangle from two corners in any order is the same counter-clockwise box', () => {
  const expected = [[1, 2], [4, 2], [4, 5], [1, 5]];
  assert.deepEqual(rectangle([1, 2], [4, 5]), expected);
  assert.deepEqual(rectangle([4, 5], [1, 2]), expected);
  assert.deepEqual(rectangle([1, 5], [4, 2]), expected);
});

test('translate moves every vertex and roundTo keeps the given decimals', () => {
  assert.deepEqual(translate(square, 1, -1), [[1, -1], [3, -1], [3, 1], [1, 1]]);
  assert.equal(roundTo(1.23456, 3), 1.235);
  assert.equal(roundTo(-0.0004, 3), -0);
});

test('pick takes the nearest target within its radius, the earlier one on a tie', () => {
  const targets = [
    { id: 'a', at: [0, 0], radius: 5 },
    { id: 'b', at: [3, 0], radius: 5 },
    { id: 'c', at: [0, 0], radius: 5 },
  ];
  assert.equal(pick(targets, [2, 0]).id, 'b');
  assert.equal(pick(targets, [0.5, 0]).id, 'a');
  assert.equal(pick(targets, [20, 0]), null);
});

test('obstacleAt finds the topmost polygon under a point, or one whose edge is near', () => {
  const lower = [[0, 0], [4, 0], [4, 4], [0, 4]];
  const upper = [[2, 2], [6, 2], [6, 6], [2, 6]];
  assert.equal(obstacleAt([lower, upper], [3, 3], 0), 1, 'the one drawn last is on top');
  assert.equal(obstacleAt([lower, upper], [1, 1], 0), 0);
  assert.equal(obstacleAt([lower, upper], [7, 7], 0), -1);
  assert.equal(obstacleAt([lower, upper], [6.05, 4], 0.1), 1, 'within the tolerance of an edge');
  assert.equal(obstacleAt([lower, upper], [6.05, 4], 0.01), -1);
});
