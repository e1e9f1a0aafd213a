// The wasm module reads scenes exactly as the native reader does: the bundled scenes are valid,
// bad documents get the same messages, and a malformed scene is a JS Error with the CLI's text.

import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import {
  bundledScenes, loadModule, needsCli, readRepoFile, runCli, thrownBy, withTempFiles,
} from './support.mjs';

const api = await loadModule();
const scenes = bundledScenes();
const base = JSON.parse(readRepoFile('scenes/figure-1.json'));

/** figure-1 with one change applied to a deep copy. */
function variant(change) {
  const doc = structuredClone(base);
  change(doc);
  return JSON.stringify(doc, null, 2);
}

// Each breaks one rule of the scene format (or of JSON, or of the hostile-input limits).
const badDocuments = [
  ['an empty document', ''],
  ['text that is not JSON', 'not a scene'],
  ['a truncated document', readRepoFile('scenes/figure-1.json').slice(0, 200)],
  ['an array at the top', '[]'],
  ['an empty object', '{}'],
  ['a wrong format tag', variant((d) => { d.format = 'dualarm-scene/2'; })],
  ['a negative link length', variant((d) => { d.arms[1].links[2] = -1; })],
  ['a workspace with min above max', variant((d) => { d.workspace.min = [11, 0]; })],
  ['one arm only', variant((d) => { d.arms.pop(); })],
  ['a number that is not finite', variant((d) => { d.workspace.max = ['1e400', 8]; })
    .replace('"1e400"', '1e400')],
  ['a self-intersecting obstacle', variant((d) => {
    d.obstacles[0].polygon = [[5.8, 3.8], [7.4, 4.6], [7.4, 3.8], [5.8, 4.6]];
  })],
  ['a start with the bar inside the obstacle', variant((d) => { d.start.object = [6.6, 4.2, 0]; })],
  ['a joint outside its limits', variant((d) => { d.goal.arms[0][1] = 3.0; })],
  ['a start with too few joint values', variant((d) => { d.start.arms[1].pop(); })],
  ['nesting deeper than 64', `${'['.repeat(100)}${']'.repeat(100)}`],
  ['a document over 16 MiB', `{"description": "${'x'.repeat(16 * 1024 * 1024)}"}`],
];

// Valid, with something to report or to carry through unchanged.
const validVariants = [
  ['an unknown extra key', variant((d) => { d.colour = 'blue'; })],
  ['a non-ASCII name', variant((d) => { d.name = 'bras à bras ✓'; })],
  ['no optional fields', variant((d) => {
    delete d.description;
    delete d.arms_layer;
    for (const arm of d.arms) {
      delete arm.radius;
      delete arm.joint_limits;
      delete arm.max_velocity;
      delete arm.max_acceleration;
    }
  })],
];

const anyPlan = JSON.stringify({
  format: 'dualarm-plan/1', scene: 'x', planner: 'none', status: 'failed', message: 'none',
  seed: 0, stats: { time_ms: 0, regrasps: 0 }, segments: [],
});

describe('every bundled scene', () => {
  test('there are bundled scenes to check', () => {
    assert.ok(scenes.length >= 1, 'no scenes/*.json found');
  });

  for (const { file, text } of scenes) {
    test(`${file} is valid with its own name and no errors`, () => {
      const report = JSON.parse(api.validateScene(text));
      assert.deepEqual(report.errors, []);
      assert.equal(report.valid, true);
      assert.equal(report.name, JSON.parse(text).name ?? 'scene');
    });

    test(`${file} is described with joint points that start at the bases`, () => {
      const { scene, start, goal } = JSON.parse(api.describeScene(text));
      for (const config of [start, goal]) {
        scene.arms.forEach((arm, i) => {
          assert.equal(config.arms[i].length, arm.links.length + 1);
          assert.deepEqual(config.arms[i][0], arm.base);
        });
        const [[ax, ay], [bx, by]] = config.bar;
        assert.ok(Math.abs(Math.hypot(bx - ax, by - ay) - scene.object.length) < 1e-9);
      }
    });

    test(`${file} gets the same validate answer as the CLI`, { skip: needsCli }, () => {
      const cli = runCli(['validate', '--json', file]);
      assert.equal(cli.status, 0, cli.stderr);
      assert.equal(cli.stdout, `${api.validateScene(text)}\n`);
    });
  }
});

describe('a bad scene document', () => {
  for (const [what, text] of badDocuments) {
    test(`${what} is invalid with at least one message`, () => {
      const report = JSON.parse(api.validateScene(text));
      assert.equal(report.valid, false);
      assert.ok(report.errors.length >= 1);
      for (const error of report.errors) assert.equal(typeof error, 'string');
    });

    test(`${what} makes describeScene throw an Error listing the same messages`, () => {
      const report = JSON.parse(api.validateScene(text));
      const error = thrownBy(() => api.describeScene(text));
      assert.ok(error instanceof Error, `not an Error: ${error}`);
      assert.equal(error.message, report.errors.join('\n'));
    });

    test(`${what} gets the same messages from the CLI`, { skip: needsCli }, () => {
      withTempFiles([text, anyPlan], ([scenePath, planPath]) => {
        const validated = runCli(['validate', '--json', scenePath]);
        assert.equal(validated.status, 1, validated.stderr);
        assert.equal(validated.stdout, `${api.validateScene(text)}\n`);

        // The two-document doors: the CLI prints the message of the Error the module throws.
        const checked = runCli(['check', '--json', scenePath, planPath]);
        assert.equal(checked.status, 2);
        assert.equal(checked.stdout, '');
        assert.equal(checked.stderr, `${thrownBy(() => api.checkPlan(text, anyPlan)).message}\n`);

        const rendered = runCli(['render', scenePath, '-o', '-']);
        assert.equal(rendered.status, 2);
        assert.equal(rendered.stderr, `${thrownBy(() => api.renderSvg(text, '')).message}\n`);
      });
    });
  }

  test('a scene error names the document in the two-document functions', () => {
    const text = variant((d) => { d.arms[1].links[2] = -1; });
    const message = thrownBy(() => api.checkPlan(text, anyPlan)).message;
    assert.match(message, /^scene\.arms\[1\]\.links\[2\]: /);
    assert.match(thrownBy(() => api.describeScene(text)).message, /^arms\[1\]\.links\[2\]: /);
  });
});

describe('a valid variant of a scene', () => {
  for (const [what, text] of validVariants) {
    test(`${what} is valid`, () => {
      assert.equal(JSON.parse(api.validateScene(text)).valid, true);
    });

    test(`${what} gets the same validate answer as the CLI`, { skip: needsCli }, () => {
      withTempFiles([text], ([scenePath]) => {
        const cli = runCli(['validate', '--json', scenePath]);
        assert.equal(cli.status, 0, cli.stderr);
        assert.equal(cli.stdout, `${api.validateScene(text)}\n`);
      });
    });
  }

  test('an unknown extra key is reported as a warning naming it', () => {
    const report = JSON.parse(api.validateScene(validVariants[0][1]));
    assert.equal(report.warnings.length, 1);
    assert.match(report.warnings[0], /colour/);
  });

  test('a non-ASCII name comes back unchanged', () => {
    const { scene } = JSON.parse(api.describeScene(validVariants[1][1]));
    assert.equal(scene.name, 'bras à bras ✓');
  });

  test('omitted optional fields come back as their defaults', () => {
    const { scene } = JSON.parse(api.describeScene(validVariants[2][1]));
    assert.equal(scene.arms_layer, 'same');
    for (const arm of scene.arms) {
      assert.equal(arm.radius, 0);
      assert.deepEqual(arm.max_velocity, arm.links.map(() => 1));
      assert.deepEqual(arm.max_acceleration, arm.links.map(() => 2));
    }
  });
});
