// The figures under the page's outcome (web/stats.js): Planner 2's manipulation graph and Planner
// 3's search, one row per stat the plan carries, none for a stat it lacks or another planner.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { graphFigures, planFigures, searchCounts, searchFigures, searchTimes } from '../../web/stats.js';
import { readRepoFile } from './support.mjs';

// Every stat of Planner 3 as planner3.h lists them, with values that tell the rows apart.
const planner3Stats = {
  time_ms: 1234.5, regrasps: 2, minima: 12345, escapes_tried: 40, escapes_won: 9,
  random_walks: 31, transits_one_arm: 1, transits_two_arm: 2, transit_attempts: 11,
  transit_failures: 8, transit_no_goal: 3, transit_no_obstacle: 4, transit_fallbacks: 7, backtracks: 5, down_steps: 6789,
  smoothing_gain: 0.4567, potential_ms: 12.4, search_ms: 980.6, smoothing_ms: 40, check_ms: 7.5,
};

test('planner 3\'s search figures name every stat of planner3.h, in words, with its value', () => {
  const rows = Object.fromEntries(searchFigures(planner3Stats));
  assert.deepEqual(rows, {
    'local minima': '12,345',
    'escapes won': '9 of 40',
    'down steps': '6,789',
    'random walks': '31',
    backtracks: '5',
    'one-arm transits kept': '1',
    'two-arm transits kept': '2',
    'transit attempts': '11',
    'transits failed': '8',
    'transits without a goal region': '3',
    'one-arm transits without an obstacle': '4',
    'transits of the other kind tried': '7',
    'joint travel removed by smoothing': '45.7 %',
    'time: potential': '12 ms',
    'time: search': '981 ms',
    'time: smoothing': '40 ms',
    'time: check': '8 ms',
  });
  // minima first, then the escapes, as the search meets them
  assert.deepEqual(searchFigures(planner3Stats).slice(0, 2).map(([label]) => label),
    ['local minima', 'escapes won']);
});

test('every stat planner3.h lists has a row, and the table knows no other', () => {
  const header = readRepoFile('core/include/dualarm/planner3.h');
  const listed = /Stats besides time_ms and regrasps:([\s\S]*?)Plan plan_planner3/.exec(header);
  assert.ok(listed, 'planner3.h lists its stats');
  // "minima, escapes_tried, ... (found and kept on the path), ..., and the phase times a, b."
  const names = listed[1].replace(/\/\/\//g, ' ').replace(/\([^)]*\)/g, ' ')
    .replace(/\band the phase times\b/, ',').split(/[,.]/).map((t) => t.trim()).filter(Boolean);
  for (const name of names) assert.match(name, /^[a-z_]+$/, 'planner3.h\'s list of stats');
  const words = new Set(names);
  const shown = new Set([...searchCounts.map(([k]) => k), ...searchTimes.map(([k]) => k),
    'escapes_tried', 'escapes_won', 'smoothing_gain']);
  assert.deepEqual([...words].filter((w) => !shown.has(w)), [], 'stats without a row');
  assert.deepEqual([...shown].filter((w) => !words.has(w)), [], 'rows without a stat');
});

test('a stat the plan lacks has no row; escapes tried alone are counted as such', () => {
  assert.deepEqual(searchFigures({}), []);
  assert.deepEqual(searchFigures(undefined), []);
  assert.deepEqual(searchFigures({ minima: 3, escapes_tried: 2, check_ms: 'n/a' }),
    [['local minima', '3'], ['escapes tried', '2']]);
});

test('the plan\'s planner chooses the figures and the caption', () => {
  const p3 = planFigures({ planner: 'planner3', stats: planner3Stats });
  assert.equal(p3.caption, 'randomized potential field search');
  assert.deepEqual(p3.rows, searchFigures(planner3Stats));
  const p2stats = { components_p01: 5212, components_p10: 5100, nodes_reached: 7, links: 3,
    jump_points_tried: 4, jump_points: 30, graph_ms: 12 };
  const p2 = planFigures({ planner: 'planner2', stats: p2stats });
  assert.equal(p2.caption, 'manipulation graph');
  assert.deepEqual(p2.rows, graphFigures(p2stats));
  assert.deepEqual(Object.fromEntries(p2.rows)['jump points tried'], '4 of 30');
  // Planner 1, a plan without stats, no plan: no figures
  assert.deepEqual(planFigures({ planner: 'planner1', stats: planner3Stats }).rows, []);
  assert.deepEqual(planFigures({ planner: 'planner3' }).rows, []);
  assert.deepEqual(planFigures(null).rows, []);
});
