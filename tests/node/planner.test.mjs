// Planners 1 and 2 in wasm plan as the native CLI does: the same digest and the same segments for the
// same scene, options and seed. Progress and cancellation reach JavaScript, and bad options are
// Errors with the CLI's message.

import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { describe, test } from 'node:test';

import {
  loadModule, needsCli, readRepoFile, repoRoot, runCli, thrownBy, wasmPath, withTempFiles,
} from './support.mjs';

const api = await loadModule();

// Coarse grids keep most runs to milliseconds; the scenes need transits, a regrasp, or fail.
// Figure 2 at the paper's grid holds both builds to its two regrasps.
const cases = [
  { scene: 'scenes/p1-half-turn.json', options: { grid: [32, 32, 40] } },
  { scene: 'scenes/figure-3.json', options: { grid: [32, 32, 40] } },
  { scene: 'scenes/p1-wall.json', options: { grid: [32, 32, 40], seed: 7 } },
  { scene: 'scenes/figure-2.json', options: { grid: [128, 128, 120] } },
  // Planner 2 at the paper's 3 degrees: figure-4's swap of grasps and the glue scene's transfer
  // through arm 2's straight posture; the scene without a way, coarse, fails in both builds.
  { scene: 'scenes/figure-4.json', options: { planner: 2 } },
  { scene: 'tests/data/scenes/p2-glue.json', options: { planner: 2 } },
  {
    scene: 'tests/data/scenes/p2-no-swap.json',
    options: { planner: 2, cgrasp_cells_per_turn: 60, max_jump_points: 4, jump_max_expansions: 5000 },
  },
];
const fastOptions = cases[0].options;
const fastScene = readRepoFile(cases[0].scene);

/** The CLI's plan of `scene` with `options` written to an --options file: {status, text, stderr}. */
function cliPlan(scene, options) {
  return withTempFiles([JSON.stringify(options)], ([optionsPath]) => {
    const cli = runCli(['plan', scene, '--options', optionsPath, '--json']);
    return { status: cli.status, text: cli.stdout.trim(), stderr: cli.stderr };
  });
}

const withoutTimings = (stats) => Object.fromEntries(
  Object.entries(stats).filter(([key]) => !key.endsWith('_ms')));

describe('wasm and native plans', () => {
  const plans = cases.map((c) => ({ ...c, wasm: api.plan(readRepoFile(c.scene), c.options) }));

  test('some case is solved with transfers and transits, so the comparison means something', () => {
    const solved = plans.map((p) => JSON.parse(p.wasm)).filter((p) => p.status === 'solved');
    assert.ok(solved.some((p) => p.segments.filter((s) => s.kind === 'transfer').length >= 1 &&
                                 p.segments.length >= 3),
    plans.map((p) => `${p.scene}: ${JSON.parse(p.wasm).status}`).join(', '));
  });

  for (const p of plans) {
    test(`${p.scene} with ${JSON.stringify(p.options)}: the CLI's plan has the same digest and segments`,
      { skip: needsCli }, () => {
        const cli = cliPlan(p.scene, p.options);
        const native = JSON.parse(cli.text);
        const wasm = JSON.parse(p.wasm);
        assert.equal(cli.status, native.status === 'solved' ? 0 : 1, cli.stderr);
        assert.equal(api.planDigest(cli.text), api.planDigest(p.wasm));
        assert.equal(native.status, wasm.status);
        assert.equal(native.message, wasm.message);
        assert.equal(native.seed, wasm.seed);
        assert.deepEqual(withoutTimings(native.stats), withoutTimings(wasm.stats));
        assert.deepEqual(native.segments, wasm.segments);
      });
  }

  test('the default options are the CLI\'s defaults', { skip: needsCli }, () => {
    const scene = 'tests/data/scenes/p1-free.json';
    const wasm = api.plan(readRepoFile(scene));
    const cli = runCli(['plan', scene]);
    assert.ok(cli.status === 0 || cli.status === 1, cli.stderr);
    assert.equal(api.planDigest(cli.stdout), api.planDigest(wasm));
    assert.equal(JSON.parse(wasm).seed, 1);
  });
});

describe('plan options', () => {
  test('an object and its JSON text give the same plan', () => {
    const fromObject = api.plan(fastScene, fastOptions);
    const fromText = api.plan(fastScene, JSON.stringify(fastOptions));
    assert.equal(api.planDigest(fromObject), api.planDigest(fromText));
  });

  test('the seed is written into the plan', () => {
    const plan = JSON.parse(api.plan(fastScene, { ...fastOptions, seed: 12345 }));
    assert.equal(plan.seed, 12345);
  });

  const badOptions = [
    ['a grid of two values', { grid: [32, 32] }, /^options\.grid: must have exactly 3 entries/],
    ['a fractional grid', { grid: [32, 32.5, 40] }, /^options\.grid\[1\]: must be an integer/],
    ['a negative seed', { seed: -1 }, /^options\.seed: /],
    ['an unknown planner', { planner: 9 }, /^options\.planner: unknown planner 9 \(available: 1, 2, 3\)$/],
    ['planner 3 with no escape attempt', { planner: 3, escape_attempts: 0 },
      /^options\.escape_attempts: must be from 1 to 1000 \(got 0\)$/],
    ['a walk probability above 1', { planner: 3, walk_probability: 1.5 },
      /^options\.walk_probability: must be from 0 to 1 \(got 1\.5\)$/],
    ['a misspelt key', { time_limit: 5 }, /^options\.time_limit: unknown key/],
    ['an array', [1], /^options: must be an object, got array$/],
  ];
  for (const [what, options, pattern] of badOptions) {
    test(`${what} is an Error naming the option`, () => {
      const error = thrownBy(() => api.plan(fastScene, options));
      assert.ok(error instanceof Error);
      assert.match(error.message, pattern);
    });

    test(`${what} gets the CLI's message`, { skip: needsCli }, () => {
      const cli = cliPlan(cases[0].scene, options);
      assert.equal(cli.status, 2);
      assert.equal(cli.text, '');
      assert.equal(cli.stderr, `${thrownBy(() => api.plan(fastScene, options)).message}\n`);
    });
  }

  test('options that are not JSON text are refused before planning', () => {
    assert.match(thrownBy(() => api.plan(fastScene, '{')).message, /^options: /);
    assert.throws(() => api.plan(fastScene, 5), TypeError);
  });

  test('a bad scene and bad options are reported together', () => {
    const message = thrownBy(() => api.plan('{}', { grid: [1, 32, 40] })).message;
    assert.match(message, /^scene\.format: /m);
    assert.match(message, /^options\.grid\[0\]: /m);
  });
});

describe('progress and cancellation', () => {
  const options = { ...fastOptions, progress_interval_s: 0 };

  test('progress comes with fractions that never decrease and a phase', () => {
    const calls = [];
    const plan = JSON.parse(api.plan(fastScene, options, (fraction, phase) => {
      calls.push([fraction, phase]);
      return true;
    }));
    assert.equal(plan.status, 'solved', plan.message);
    assert.ok(calls.length >= 2, `${calls.length} calls`);
    for (let k = 0; k < calls.length; ++k) {
      const [fraction, phase] = calls[k];
      assert.ok(fraction >= 0 && fraction <= 1, `fraction ${fraction}`);
      assert.equal(typeof phase, 'string');
      assert.notEqual(phase, '');
      if (k > 0) assert.ok(fraction >= calls[k - 1][0], `call ${k}: ${fraction} after ${calls[k - 1][0]}`);
    }
    assert.ok(calls.at(-1)[0] > calls[0][0], 'the fraction moved');
  });

  test('progress does not change the plan', () => {
    const quiet = api.plan(fastScene, options);
    const watched = api.plan(fastScene, options, () => true);
    assert.equal(api.planDigest(watched), api.planDigest(quiet));
  });

  test('returning false cancels: status cancelled, no segments', () => {
    let calls = 0;
    const plan = JSON.parse(api.plan(fastScene, options, () => {
      calls += 1;
      return false;
    }));
    assert.equal(plan.status, 'cancelled');
    assert.deepEqual(plan.segments, []);
    assert.equal(calls, 1);
  });

  test('cancelling half-way through the run still cancels', () => {
    let total = 0;
    api.plan(fastScene, options, () => {
      total += 1;
      return true;
    });
    const stopAt = Math.max(2, Math.floor(total / 2));
    let calls = 0;
    const plan = JSON.parse(api.plan(fastScene, options, () => {
      calls += 1;
      return calls < stopAt;
    }));
    assert.equal(plan.status, 'cancelled');
    assert.equal(calls, stopAt);
  });

  test('what the callback throws cancels the run and is thrown by plan', () => {
    const thrown = new RangeError('stop here');
    const error = thrownBy(() => api.plan(fastScene, options, () => { throw thrown; }));
    assert.equal(error, thrown);
    // the module is still usable afterwards
    assert.equal(JSON.parse(api.plan(fastScene, options)).status, 'solved');
  });

  test('a callback that is not a function is a TypeError', () => {
    assert.throws(() => api.plan(fastScene, options, 'progress'), TypeError);
  });
});

test('wasm/bench.mjs prints the machine and one table row per scene', () => {
  const result = spawnSync(process.execPath, [
    '--no-experimental-fetch', 'wasm/bench.mjs', '--runs', '1', '--module', wasmPath,
    '--scene', 'tests/data/scenes/p1-free.json'], { cwd: repoRoot, encoding: 'utf8' });
  assert.equal(result.status, 0, result.stderr);
  assert.match(result.stdout, /^machine: .+, \d+ cores?; build: .+, emscripten [\d.]+, wasm under Node /m);
  assert.match(result.stdout, /^scene +status +regrasps +stat +median +min +max$/m);
  assert.match(result.stdout, /^p1-free +\w+ +\d+ +time_ms +\d+\.\d{3} +\d+\.\d{3} +\d+\.\d{3}$/m);
});
