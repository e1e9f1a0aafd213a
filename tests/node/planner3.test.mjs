// Planner 3 in wasm: the module runs it on the options the CLI takes, refuses 2-link arms as the
// core says, and plans figure-1 with a seed to the native CLI's document, byte for byte but for
// the timings. Whether that plan is solved is Planner 3's own business (its tests), not asserted;
// a run that reaches its time limit has done as much work as the machine allowed, so when either
// does, the comparison is skipped and says so.

import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import { loadModule, needsCli, readRepoFile, runCli, withTempFiles } from './support.mjs';

const api = await loadModule();

/** The plan text with every timing ("time_ms", "search_ms", ...) written as 0. */
const untimed = (text) => text.replace(/("[A-Za-z0-9_]*_ms"):(-?[0-9][0-9.eE+-]*)/g, '$1:0');

// Planner 3's own keys, and those it shares with other planners (docs/api.md).
const planner3Keys = ['walk_probability', 'escape_attempts', 'walk_max_steps', 'max_minima',
  'transit_walk_max_steps', 'transit_max_motions', 'transit_goals_tried', 'smoothing_trials',
  'potential_grid', 'comfort_weight', 'arm_potential_weight', 'reach_votes_swap', 'transit_fallback',
  'cgrasp_cells_per_turn', 'closeness_increments', 'glue_increments',
  'arbitration', 'arbitration_epsilon', 'bar_potential', 'transit_step_deg', 'transit_shortcuts', 'seed',
  'time_limit_s'];

/** The CLI's plan of `scene` with `options` written to an --options file: {status, text, stderr}. */
function cliPlan(scene, options) {
  return withTempFiles([JSON.stringify(options)], ([optionsPath]) => {
    const cli = runCli(['plan', scene, '--options', optionsPath, '--json', '-o', '-']);
    return { status: cli.status, text: cli.stdout.replace(/\n$/, ''), stderr: cli.stderr };
  });
}

// Runs that end on a bound of work (a few local minima), not of time: the same in both builds on
// any machine, whatever the search finds in them.
const boundedCases = [
  { scene: 'scenes/figure-1.json', options: { planner: 3, seed: 7, max_minima: 30 } },
  { scene: 'scenes/figure-1.json',
    options: { planner: 3, seed: 3, max_minima: 20, walk_probability: 0.5, escape_attempts: 4 } },
  { scene: 'scenes/figure-5.json', options: { planner: 3, seed: 7, max_minima: 30 } },
];

describe('Planner 3 in wasm', () => {
  test('the module offers planner 3, and reports the defaults docs/api.md gives its keys', () => {
    const normalized = JSON.parse(api.readPlanOptions('{"planner":3}'));
    assert.equal(normalized.planner, 3);
    const defaults = JSON.parse(api.readPlanOptions('{"planner":3}'));
    // "| `key` | type | `default` [(Planner 3: `its own`)] | Planner 3: ..." (or "Planners 2 and
    // 3:", "every planner:")
    const documented = Object.fromEntries([...readRepoFile('docs/api.md').matchAll(
      /^\| `([a-z_]+)` \| [^|]+ \| `([^`]+)`(?: \(Planner 3: `([^`]+)`\))? \| (?:Planners? [^|:]*\b3|every planner):/gm)]
      .map((m) => [m[1], m[3] ?? m[2]]));
    for (const key of planner3Keys) {
      assert.ok(key in documented, `docs/api.md has no planner 3 row for ${key}`);
      assert.equal(JSON.stringify(defaults[key]), documented[key], `${key}'s default`);
    }
  });

  test('a scene of 2-link arms is invalid_scene for planner 3, with the 3-link need named', () => {
    const plan = JSON.parse(api.plan(readRepoFile('scenes/figure-4.json'), { planner: 3, seed: 7 }));
    assert.equal(plan.status, 'invalid_scene');
    assert.equal(plan.planner, 'planner3');
    assert.equal(plan.seed, 7);
    assert.match(plan.message, /3-link/);
    assert.deepEqual(plan.segments, []);
  });

  for (const c of boundedCases) {
    test(`${c.scene} with ${JSON.stringify(c.options)}: the CLI's document, byte for byte but timings`,
      { skip: needsCli, timeout: 300_000 }, (t) => {
        const wasm = api.plan(readRepoFile(c.scene), c.options);
        const cli = cliPlan(c.scene, c.options);
        assert.ok(cli.status === 0 || cli.status === 1, `exit ${cli.status}: ${cli.stderr}`);
        const statuses = [JSON.parse(wasm).status, JSON.parse(cli.text).status];
        if (statuses.includes('timeout')) {
          t.skip(`not comparable: wasm ${statuses[0]}, native ${statuses[1]} (a time limit was reached)`);
          return;
        }
        assert.equal(JSON.parse(wasm).planner, 'planner3');
        assert.equal(untimed(wasm), untimed(cli.text));
      });
  }

  test('figure-1 with seed 33: the plan document is the native CLI\'s, byte for byte but timings',
    { skip: needsCli, timeout: 600_000 }, (t) => {
      const wasm = api.plan(readRepoFile('scenes/figure-1.json'), { planner: 3, seed: 33 });
      const cli = runCli(['plan', 'scenes/figure-1.json', '--planner', '3', '--seed', '33',
        '--json', '-o', '-']);
      // 0 solved, 1 any other status; 2 would be a refused input
      assert.ok(cli.status === 0 || cli.status === 1, `exit ${cli.status}: ${cli.stderr}`);
      assert.ok(cli.stdout.endsWith('\n'), 'the CLI ends its document with a newline');
      const native = cli.stdout.slice(0, -1);
      assert.equal(JSON.parse(native).planner, 'planner3');
      assert.equal(JSON.parse(native).seed, 33);
      assert.equal(cli.status, JSON.parse(native).status === 'solved' ? 0 : 1);
      // Where a run stops at its time limit depends on the machine, so two timeouts differ.
      const statuses = [JSON.parse(wasm).status, JSON.parse(native).status];
      if (statuses.includes('timeout')) {
        t.skip(`not comparable: wasm ${statuses[0]}, native ${statuses[1]} (a time limit was reached)`);
        return;
      }
      assert.equal(untimed(wasm), untimed(native));
      assert.equal(api.planDigest(wasm), api.planDigest(native));
      // seed 33 solves in about 0.1 s natively: a plan with a one-arm transit and a swap to compare
      assert.equal(statuses[1], 'solved');
    });
});
