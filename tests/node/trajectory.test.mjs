// Trajectories in wasm: exportTrajectory and trajectorySvg give the native CLI's `export` bytes
// (JSON and CSV, with and without a mapping, and the plot) for a Planner 1 plan of figure 2 and a
// Planner 3 plan of figure 5, trajectoryFiles the same three texts from one timing, and a plan
// the path checker rejects is an Error naming the rule, as the CLI's message is.

import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import {
  loadModule, needsCli, readRepoFile, runCli, thrownBy, withTempFiles,
} from './support.mjs';

const api = await loadModule();

const cases = [
  {
    name: 'figure-2, Planner 1',
    scene: 'scenes/figure-2.json',
    options: { planner: 1 },
    mapping: 'tests/data/mappings/figure-2-scara.json',
    joints: 4,
  },
  {
    name: 'figure-5, Planner 3 seed 1',
    scene: 'scenes/figure-5.json',
    options: { planner: 3, seed: 1 },
    mapping: 'docs/examples/puma-mapping.json',
    joints: 6,
  },
];

/** The CLI's export of `planText` for `c` with the extra arguments, its trajectory on stdout. */
function cliExport(c, planText, args) {
  return withTempFiles([planText], ([planPath]) => runCli(['export', c.scene, planPath, ...args]));
}

const seconds = (t) => t.sec + t.nanosec * 1e-9;

describe('wasm and native trajectories', () => {
  for (const c of cases) {
    const sceneText = readRepoFile(c.scene);
    const planText = api.plan(sceneText, c.options);
    const mapping = JSON.parse(readRepoFile(c.mapping));

    test(`${c.name}: the plan is solved, so that there is a trajectory to compare`, () => {
      assert.equal(JSON.parse(planText).status, 'solved', JSON.parse(planText).message);
    });

    test(`${c.name}: exportTrajectory's JSON is a timed trajectory on one clock`, () => {
      const doc = JSON.parse(api.exportTrajectory(sceneText, planText, {}));
      assert.equal(doc.format, 'dualarm-trajectory/1');
      assert.equal(doc.joint_names.length, c.joints);
      assert.ok(doc.points.length > 1);
      let before = -1;
      for (const p of doc.points) {
        const t = seconds(p.time_from_start);
        assert.ok(t > before, `time ${t} after ${before}`);
        before = t;
        assert.equal(p.positions.length, c.joints);
      }
      assert.ok(doc.events.some((e) => e.type === 'grasp'));
      assert.ok(doc.events.some((e) => e.type === 'release'));
      // the mapping's document as an object, or as part of the options text
      const mapped = JSON.parse(api.exportTrajectory(sceneText, planText,
        JSON.stringify({ mapping })));
      assert.equal(mapped.joint_names.length, mapping.arms.reduce((n, a) => n + a.joints.length, 0));
    });

    const variants = [
      { what: 'JSON', options: {}, args: [] },
      { what: 'CSV', options: { format: 'csv' }, args: ['--format', 'csv'] },
      { what: 'JSON with the mapping', options: { mapping }, args: ['--mapping', c.mapping] },
      { what: 'CSV at 50 Hz with the mapping', options: { format: 'csv', rate_hz: 50, mapping },
        args: ['--format', 'csv', '--rate', '50', '--mapping', c.mapping] },
      { what: 'JSON without blends', options: { blend_deviation: 0 }, args: ['--blend', '0'] },
    ];
    for (const v of variants) {
      test(`${c.name}: ${v.what} is the CLI's, byte for byte`, { skip: needsCli }, () => {
        const wasm = api.exportTrajectory(sceneText, planText, v.options);
        const cli = cliExport(c, planText, [...v.args, '-o', '-']);
        assert.equal(cli.status, 0, cli.stderr);
        assert.ok(cli.stdout === wasm, `${v.what}: the CLI's ${cli.stdout.length} bytes differ from wasm's ${wasm.length}`);
      });
    }

    test(`${c.name}: trajectorySvg is the CLI's --plot, byte for byte`, { skip: needsCli }, () => {
      const wasm = api.trajectorySvg(sceneText, planText, {});
      const cli = withTempFiles([planText, ''], ([planPath, outPath]) =>
        runCli(['export', c.scene, planPath, '-o', outPath, '--plot', '-']));
      assert.equal(cli.status, 0, cli.stderr);
      assert.ok(wasm.startsWith('<?xml'));
      assert.equal((wasm.match(/<g class="joint"/g) ?? []).length, c.joints);
      assert.ok(cli.stdout === wasm, `the CLI's plot differs from wasm's`);
    });

    test(`${c.name}: trajectoryFiles holds the same three texts from one timing`, () => {
      const files = JSON.parse(api.trajectoryFiles(sceneText, planText, { rate_hz: 50 }));
      assert.deepEqual(Object.keys(files), ['json', 'csv', 'svg']);
      assert.ok(files.json === api.exportTrajectory(sceneText, planText, { rate_hz: 50 }));
      assert.ok(files.csv === api.exportTrajectory(sceneText, planText,
        { rate_hz: 50, format: 'csv' }));
      assert.ok(files.svg === api.trajectorySvg(sceneText, planText, { rate_hz: 50 }));
      assert.throws(() => api.trajectoryFiles(sceneText, planText, { format: 'xml' }),
        /options\.format/);
    });
  }

  test('a plan the path checker rejects is an Error naming the rule, the CLI\'s message', () => {
    const scene = readRepoFile('tests/data/scenes/check-basic.json');
    const plan = readRepoFile('tests/data/plans/collision-with-block.json');
    const error = thrownBy(() => api.exportTrajectory(scene, plan, {}));
    assert.ok(error instanceof Error);
    assert.match(error.message, /^plan: rejected by the path checker at segment 4, waypoint 1 \(t=[0-9.]+\): collision: /);
    assert.equal(thrownBy(() => api.trajectorySvg(scene, plan, '')).message, error.message);
    if (!needsCli) {
      const cli = runCli(['export', 'tests/data/scenes/check-basic.json',
        'tests/data/plans/collision-with-block.json', '-o', '-']);
      assert.equal(cli.status, 2);
      assert.equal(cli.stderr, `${error.message}\n`);
      assert.equal(cli.stdout, '');
    }
  });

  test('bad options and a plan that is not solved are Errors with their paths', () => {
    const scene = readRepoFile('tests/data/scenes/check-basic.json');
    const valid = readRepoFile('tests/data/plans/basic-valid.json');
    const failed = readRepoFile('tests/data/plans/status-failed.json');
    assert.match(thrownBy(() => api.exportTrajectory(scene, failed)).message,
      /^plan\.status: must be solved to be timed \(got failed/);
    assert.match(thrownBy(() => api.exportTrajectory(scene, valid, { rate_hz: 0 })).message,
      /^options\.rate_hz: must be from 1 to 10000 \(got 0\)/);
    assert.match(thrownBy(() => api.exportTrajectory(scene, valid, { colour: 'red' })).message,
      /^options\.colour: unknown key/);
    assert.throws(() => api.exportTrajectory(scene, valid, 42), TypeError);
  });
});
