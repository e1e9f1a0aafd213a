// The built module loads under Node, names its version, and turns every failure into a JS Error.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import {
  freshModule, loadModule, needsCli, readRepoFile, runCli, thrownBy,
} from './support.mjs';

const api = await loadModule();

test('the module exposes the five api functions', () => {
  for (const name of ['validateScene', 'describeScene', 'checkPlan', 'renderSvg', 'version']) {
    assert.equal(typeof api[name], 'function', name);
  }
});

test('the version names the core and a semantic version', () => {
  assert.match(api.version(), /^dualarm \d+\.\d+\.\d+$/);
});

test('the version is the CLI\'s', { skip: needsCli }, () => {
  const cli = runCli(['--version']);
  assert.equal(cli.status, 0, cli.stderr);
  assert.equal(cli.stdout.trim(), api.version());
});

test('a C++ error reaches JavaScript as an Error with its message', () => {
  const error = thrownBy(() => api.describeScene('{'));
  assert.ok(error instanceof Error);
  assert.notEqual(error.message, '');
  assert.doesNotMatch(error.message, /^\d+$/, 'a raw exception pointer, not a message');
});

test('a JavaScript argument of the wrong type is an Error, not a crash', () => {
  assert.ok(thrownBy(() => api.validateScene(42)) instanceof Error);
  assert.ok(thrownBy(() => api.checkPlan('{}')) instanceof Error);
  assert.ok(thrownBy(() => api.renderSvg(null, '')) instanceof Error);
  // and the module still works afterwards
  assert.equal(JSON.parse(api.validateScene(readRepoFile('scenes/figure-1.json'))).valid, true);
});

test('repeated bad input does not grow the wasm memory', () => {
  // Each call passes 1 MiB of text; an error path that leaked its arguments would need 300 MiB.
  const text = `{"format": "dualarm-scene/1", "description": "${'x'.repeat(1 << 20)}"}`;
  for (let i = 0; i < 20; ++i) thrownBy(() => api.describeScene(text));
  const before = api.HEAP8.length;
  for (let i = 0; i < 300; ++i) {
    thrownBy(() => api.describeScene(text));
    thrownBy(() => api.checkPlan(text, text));
  }
  assert.equal(api.HEAP8.length, before);
});

// Planner 1 on a coarse grid: a solved plan in milliseconds.
const quickScene = readRepoFile('scenes/p1-half-turn.json');
const quickOptions = { grid: [32, 32, 40] };

test('a text too long for the module\'s memory is refused as the CLI refuses a long file, and the module plans as a fresh one afterwards',
  { timeout: 60_000 }, async () => {
    // 'é' takes one byte in V8's string and two in UTF-8: V8's longest string of it is more than
    // 1 GiB of UTF-8, more than the module's whole memory. The module reads no more of it than the
    // CLI reads of a file, 16 MiB and one byte (here UTF-16 code units, 32 MiB of UTF-8).
    let big = 'é'.repeat(2 ** 29 - 24);
    const limit = 'document is 32.1 MiB, over the 16 MiB limit';
    assert.deepEqual(JSON.parse(api.validateScene(big)),
      { errors: [limit], name: '', valid: false, warnings: [] });
    assert.equal(thrownBy(() => api.describeScene(big)).message, limit);
    assert.equal(thrownBy(() => api.checkPlan(quickScene, big)).message, `plan: ${limit}`);
    assert.equal(thrownBy(() => api.plan(big, quickOptions)).message, `scene: ${limit}`);
    assert.equal(thrownBy(() => api.plan(quickScene, big)).message, `options: ${limit}`);
    big = null;
    const fresh = await freshModule();
    const planText = api.plan(quickScene, quickOptions);
    assert.equal(JSON.parse(planText).status, 'solved');
    assert.equal(api.planDigest(planText), fresh.planDigest(fresh.plan(quickScene, quickOptions)));
    assert.equal(JSON.parse(api.validateScene(quickScene)).valid, true);
  });

test('a link base longer than the document limit is refused, not cut short', () => {
  const base = 'x'.repeat(16 * 1024 * 1024 + 1);
  assert.equal(thrownBy(() => api.encodeLink(quickScene, '{}', base)).message,
    'link: the base is longer than 16777216 characters (got 16777217)');
  assert.match(api.encodeLink(quickScene, '{}', 'https://example.org/'),
    /^https:\/\/example\.org\/#scene=/);
});

test('running out of memory inside the core is an Error naming it, and the module works after it',
  async () => {
    const full = await freshModule();
    // Emscripten's malloc, exported for embind: blocks of the module's memory up to its cap
    // (reserved, never touched, so they cost Node little), so that the planner's first grid fails.
    const blocks = [];
    for (const size of [64 << 20, 1 << 20, 64 << 10]) {
      for (let p = full._malloc(size); p !== 0; p = full._malloc(size)) blocks.push(p);
    }
    const error = thrownBy(() => full.plan(quickScene, quickOptions));
    assert.ok(error instanceof Error);
    assert.equal(error.message,
      'out of memory: the module ran out of memory (limit 1024 MiB); smaller input or settings may fit');
    assert.notEqual(error.unusable, true);
    for (const p of blocks) full._free(p);
    assert.equal(full.planDigest(full.plan(quickScene, quickOptions)),
      api.planDigest(api.plan(quickScene, quickOptions)));
  });

test('a module call from inside onProgress is refused, and the running plan goes on unharmed', () => {
  const options = { ...quickOptions, progress_interval_s: 0 };
  const refusals = [];
  let calls = 0;
  const planText = api.plan(quickScene, options, () => {
    calls += 1;
    for (const inner of [() => api.plan(quickScene, quickOptions), () => api.validateScene(quickScene),
      () => api.version()]) {
      try {
        inner();
        refusals.push('returned');
      } catch (error) {
        refusals.push(error.message);
      }
    }
    return true;
  });
  assert.ok(calls > 0, 'onProgress was never called');
  assert.deepEqual(new Set(refusals), new Set([
    'dualarm: plan() called while plan() is running (from a progress callback); call it after the first returns',
    'dualarm: validateScene() called while plan() is running (from a progress callback); call it after the first returns',
    'dualarm: version() called while plan() is running (from a progress callback); call it after the first returns',
  ]));
  assert.equal(JSON.parse(planText).status, 'solved');
  assert.equal(api.planDigest(planText), api.planDigest(api.plan(quickScene, quickOptions)));
});

test('a refusal that onProgress does not catch cancels the run and is thrown by plan', () => {
  const error = thrownBy(() => api.plan(quickScene, { ...quickOptions, progress_interval_s: 0 },
    () => api.plan(quickScene, quickOptions)));
  assert.match(error.message, /^dualarm: plan\(\) called while plan\(\) is running/);
  assert.equal(JSON.parse(api.plan(quickScene, quickOptions)).status, 'solved');
});

test('a failure inside the module makes it refuse every later call, and a new module works',
  async () => {
    const broken = await freshModule();
    // A JS exception thrown through the core's frames, as an abort or a trap would be: the core
    // reads the clock (process.hrtime under Node) as it plans.
    const hrtime = process.hrtime;
    process.hrtime = () => {
      process.hrtime = hrtime;
      throw new RangeError('injected failure');
    };
    let error;
    try {
      error = thrownBy(() => broken.plan(quickScene, quickOptions));
    } finally {
      process.hrtime = hrtime;
    }
    const message = 'dualarm: the module cannot be used any more: plan() failed inside it ' +
      '(RangeError: injected failure); create a new one (await createDualarm())';
    assert.equal(error.message, message);
    assert.equal(error.unusable, true);
    for (const later of [() => broken.version(), () => broken.plan(quickScene, quickOptions),
      () => broken.validateScene(quickScene)]) {
      const refusal = thrownBy(later);
      assert.equal(refusal.message, message);
      assert.equal(refusal.unusable, true);
    }
    const fresh = await freshModule();
    assert.equal(JSON.parse(fresh.plan(quickScene, quickOptions)).status, 'solved');
  });

test('NaN and the infinities in an options object are named with their path, not read as null', () => {
  const cases = [
    [{ time_limit_s: NaN }, 'options.time_limit_s: must be a finite number (got NaN)'],
    [{ grid: [32, Infinity, 40] }, 'options.grid[1]: must be a finite number (got Infinity)'],
    [{ seed: -Infinity, arbitration_epsilon: NaN },
      'options.seed: must be a finite number (got -Infinity)\n' +
      'options.arbitration_epsilon: must be a finite number (got NaN)'],
    [{ 'odd key': NaN }, 'options["odd key"]: must be a finite number (got NaN)'],
    // a plan's options have no mapping: the path stays in the options
    [{ mapping: { rate: NaN } }, 'options.mapping.rate: must be a finite number (got NaN)'],
  ];
  for (const [options, message] of cases) {
    const error = thrownBy(() => api.plan(quickScene, options));
    assert.ok(error instanceof Error);
    assert.equal(error.message, message);
  }
  const planText = api.plan(quickScene, quickOptions);
  const mapping = { arms: [{ joints: [{ max_velocity: NaN }] }] };
  assert.equal(thrownBy(() => api.exportTrajectory(quickScene, planText, { mapping })).message,
    'mapping.arms[0].joints[0].max_velocity: must be a finite number (got NaN)');
  assert.equal(thrownBy(() => api.trajectoryFiles(quickScene, planText, { rate_hz: Infinity })).message,
    'options.rate_hz: must be a finite number (got Infinity)');
});
