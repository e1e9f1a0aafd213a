// The path checker and the SVG renderer in wasm give the native CLI's answers, byte for byte.

import assert from 'node:assert/strict';
import { describe, test } from 'node:test';

import {
  bundledScenes, loadModule, needsCli, readRepoFile, runCli, thrownBy, withTempFiles,
} from './support.mjs';

const api = await loadModule();
const { cases } = JSON.parse(readRepoFile('tests/data/plans/manifest.json'));

// The manifest's null means "not tied to one", which the checker writes as -1.
const index = (value) => (value === null || value === undefined ? -1 : value);

describe('the plan fixtures of tests/data/plans/manifest.json', () => {
  test('there are fixtures, valid and invalid', () => {
    assert.ok(cases.some((c) => c.valid));
    assert.ok(cases.some((c) => !c.valid));
  });

  for (const c of cases) {
    const scene = readRepoFile(c.scene);
    const plan = readRepoFile(c.plan);

    test(`${c.name}: the checker's verdict is the manifest's`, () => {
      const report = JSON.parse(api.checkPlan(scene, plan));
      assert.equal(report.valid, c.valid);
      if (c.valid) {
        assert.deepEqual(report.violations, []);
        assert.ok(report.samples > 0);
        return;
      }
      assert.ok(report.violations.length >= 1);
      const [first] = report.violations;
      assert.equal(first.rule, c.rule);
      assert.equal(first.segment, index(c.segment));
      assert.equal(first.waypoint, index(c.waypoint));
      assert.ok(first.message.length > 0);
    });

    test(`${c.name}: checkPlan's output equals dualarm check --json`, { skip: needsCli }, () => {
      const cli = runCli(['check', '--json', c.scene, c.plan]);
      assert.equal(cli.status, c.valid ? 0 : 1, cli.stderr);
      assert.equal(cli.stdout, `${api.checkPlan(scene, plan)}\n`);
    });

    test(`${c.name}: renderSvg's filmstrip equals dualarm render`, { skip: needsCli }, () => {
      const cli = runCli(['render', c.scene, c.plan, '-o', '-']);
      assert.equal(cli.status, 0, cli.stderr);
      assert.equal(cli.stdout, api.renderSvg(scene, plan));
    });
  }
});

describe('a malformed plan', () => {
  const sceneFile = cases[0].scene;
  const scene = readRepoFile(sceneFile);
  const plans = [
    ['not JSON', '{"format": '],
    ['a wrong format tag', '{"format": "dualarm-plan/0"}'],
    ['a waypoint with a missing arm', readRepoFile(cases.find((c) => c.valid).plan)
      .replace(/"arms": \[\[2\.2, -2\.2\], \[0\.94, 2\.2\]\]/, '"arms": [[2.2, -2.2]]')],
  ];

  for (const [what, plan] of plans) {
    test(`${what} makes checkPlan throw an Error naming the plan`, () => {
      const error = thrownBy(() => api.checkPlan(scene, plan));
      assert.ok(error instanceof Error);
      assert.match(error.message, /^plan[.:[]/m);
    });

    test(`${what} gets the CLI's message`, { skip: needsCli }, () => {
      withTempFiles([plan], ([planPath]) => {
        const cli = runCli(['check', '--json', sceneFile, planPath]);
        assert.equal(cli.status, 2);
        assert.equal(cli.stderr, `${thrownBy(() => api.checkPlan(scene, plan)).message}\n`);
      });
    });
  }
});

describe('the scene figure', () => {
  for (const { file, text } of bundledScenes()) {
    test(`${file} renders as one SVG document`, () => {
      const svg = api.renderSvg(text, '');
      assert.match(svg, /^(<\?xml[^>]*>\s*)?<svg[\s>]/);
      assert.match(svg, /<\/svg>\s*$/);
      assert.equal(svg.match(/<svg[\s>]/g).length, 1);
    });

    test(`${file} renders as dualarm render draws it`, { skip: needsCli }, () => {
      const cli = runCli(['render', file, '-o', '-']);
      assert.equal(cli.status, 0, cli.stderr);
      assert.equal(cli.stdout, api.renderSvg(text, ''));
    });
  }
});
