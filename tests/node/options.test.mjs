// The options table in wasm (planOptionSchema) and the page's form code that reads it
// (web/settings_form.js), and the three tiers of a plan's outcome: no path is a plan with status
// failed, input out of range an Error before any planning, an internal error an Error of its own.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { fieldKind, parseGrid, parseSeed, stepDegrees } from '../../web/settings_form.js';
import { loadModule, readRepoFile, thrownBy } from './support.mjs';

const api = await loadModule();
const schema = JSON.parse(api.planOptionSchema());

test('planOptionSchema has a row per key of readPlanOptions, in its order', () => {
  assert.deepEqual(schema.map((row) => row.name), Object.keys(JSON.parse(api.readPlanOptions(''))));
  for (const row of schema) {
    assert.ok(row.label && row.doc, row.name);
    assert.deepEqual(Object.keys(row.defaults), row.planners.map(String), row.name);
  }
});

test('each row\'s defaults are what readPlanOptions reports for its planners', () => {
  for (const planner of [1, 2, 3]) {
    const normalized = JSON.parse(api.readPlanOptions(JSON.stringify({ planner })));
    for (const row of schema) {
      if (row.name === 'planner' || !(planner in row.defaults)) continue;
      assert.deepEqual(normalized[row.name], row.defaults[planner], `${row.name}, planner ${planner}`);
    }
  }
});

test('a row\'s range is the reader\'s: its bounds are read, one past them refused', () => {
  const walk = schema.find((row) => row.name === 'walk_probability');
  assert.deepEqual([walk.type, walk.min, walk.max, walk.planners], ['number', 0, 1, [3]]);
  for (const row of schema.filter((r) => r.type === 'integer')) {
    api.readPlanOptions(JSON.stringify({ [row.name]: row.min }));
    api.readPlanOptions(JSON.stringify({ [row.name]: row.max }));
    assert.match(thrownBy(() => api.readPlanOptions(JSON.stringify({ [row.name]: row.max + 1 }))).message,
      new RegExp(`^options\\.${row.name}: must be `));
  }
});

test('the form reads each type of row as the page types it', () => {
  assert.deepEqual(parseGrid(' 64 x 64 × 60 '), [64, 64, 60]);
  assert.throws(() => parseGrid('64x64'), /^Error: grid: must be NXxNYxNTHETA/);
  assert.throws(() => parseSeed('9007199254740993'), /2\^53 - 1/);
  assert.equal(stepDegrees(120), '3° a cell');
  const byName = Object.fromEntries(schema.map((row) => [row.name, fieldKind(row)]));
  assert.equal(byName.planner.list, true);
  assert.equal(byName.successor_order.list, true);
  assert.equal(byName.walk_probability.parse('0.5'), 0.5);
  assert.deepEqual(byName.grid.parse('8x8x8'), [8, 8, 8]);
});

test('three tiers: failed is a plan, input out of range is refused before planning', () => {
  const wall = readRepoFile('scenes/p1-wall.json');
  const failed = JSON.parse(api.plan(wall, { grid: [24, 20, 16] }));
  assert.equal(failed.status, 'failed');
  let calls = 0;
  const refused = thrownBy(() => api.plan(wall, { planner: 3, walk_probability: 1.5 }, () => {
    calls += 1;
    return true;
  }));
  assert.equal(refused.message, 'options.walk_probability: must be from 0 to 1 (got 1.5)');
  assert.equal(refused.unusable, undefined);
  assert.equal(calls, 0);
  // the module stays usable after both
  assert.equal(JSON.parse(api.plan(wall, { grid: [24, 20, 16] })).status, 'failed');
});
