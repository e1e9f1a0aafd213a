// Planner 3 in the page: listed in words, its selection shows the seed, the time limit and its own
// settings (read by the core) in place of the other planners'; picking a 3-link scene selects it;
// on figure-1 with seed 33 the page plans as the native CLI does, and the outcome's table shows the
// search's stats that the plan carries. Whether figure-1 is solved is not asserted here: that is
// Planner 3's own test.

import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, describe } from 'node:test';

import {
  copiedLink, describeState, planDigests, runCli, Session, setInput, showScene, text, timeouts,
  waitUntil,
} from './harness.mjs';

// The planner's own time limit, raised from the default so that a slow machine's wasm run does
// not stop at a limit the native run stays under (a timeout is the one outcome that depends on
// the machine, and two timeouts are not compared); the harness gives the CLI 120 s.
const timeLimitS = 90;
const planTimeout = (timeLimitS + 30) * 1000;

const planner3Defaults = {
  planner: 3, time_limit_s: 60, seed: 1, escape_attempts: 16, walk_probability: 0.8,
};
const planner3Ids = ['planner3-settings', 'escape-attempts-input', 'walk-probability-input'];
const planner2Ids = ['planner2-settings', 'cgrasp-cells-input', 'max-jump-points-input',
  'closeness-increments-input', 'successor-order-select'];
const sharedIds = ['time-limit-input', 'seed-input'];

/** Which of the settings are shown: {grid, shared, planner2, planner3} (ids visible). */
async function shownFields(page) {
  return page.evaluate(({ p2, p3, shared }) => {
    const visible = (ids) => ids.filter((id) => document.getElementById(id).checkVisibility());
    return {
      grid: document.getElementById('grid-input').checkVisibility(),
      shared: visible(shared),
      planner2: visible(p2),
      planner3: visible(p3),
    };
  }, { p2: planner2Ids, p3: planner3Ids, shared: sharedIds });
}

async function selectPlanner(page, n) {
  await page.locator('#planner-select').selectOption(String(n));
  await waitUntil(page, `planner ${n} in the settings`,
    (want) => window.dualarmPage.settings().planner === want, n);
}

const settingsOf = (page) => page.evaluate(() => window.dualarmPage.settings());

/** The plan text with every timing ("time_ms", "search_ms", ...) written as 0. */
const untimed = (planText) => planText.replace(/("[A-Za-z0-9_]*_ms"):(-?[0-9][0-9.eE+-]*)/g, '$1:0');

describe('Planner 3 in the page', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  session.test('planner 3 is listed in words; selected, it shows the seed and its own settings',
    async ({ open, shot }) => {
      const page = await open();
      const options = await page.locator('#planner-select option').evaluateAll(
        (list) => list.map((o) => ({ value: o.value, label: o.textContent })));
      assert.deepEqual(options.find((o) => o.value === '3'),
        { value: '3', label: '3 — redundant 3-link arms (paper §6)' });
      assert.deepEqual(await shownFields(page),
        { grid: true, shared: sharedIds, planner2: [], planner3: [] });

      await selectPlanner(page, 3);
      assert.deepEqual(await shownFields(page),
        { grid: false, shared: sharedIds, planner2: [], planner3: planner3Ids });
      assert.deepEqual(await settingsOf(page), planner3Defaults);
      assert.equal(await page.locator('#escape-attempts-input').inputValue(), '16');
      assert.equal(await page.locator('#walk-probability-input').inputValue(), '0.8');
      const about = await page.locator('#planner3-settings .planner-about').textContent();
      assert.match(about, /3-link arms in the bar's plane/);
      assert.match(about, /randomized potential field/);
      assert.match(about, /seed/);
      await shot(page, 'planner 3 settings');

      // Back to planner 2 and 1: planner 3's settings hide, theirs show.
      await selectPlanner(page, 2);
      assert.deepEqual(await shownFields(page),
        { grid: false, shared: sharedIds, planner2: planner2Ids, planner3: [] });
      await selectPlanner(page, 1);
      assert.deepEqual(await shownFields(page),
        { grid: true, shared: sharedIds, planner2: [], planner3: [] });
      assert.deepEqual(Object.keys(await settingsOf(page)).sort(),
        ['grid', 'planner', 'seed', 'time_limit_s']);
    });

  session.test('planner 3\'s settings are read by the core: a refused value keeps the last valid one',
    async ({ open }) => {
      const page = await open();
      await selectPlanner(page, 3);
      const refused = [
        ['escape-attempts-input', '0',
          /^options\.escape_attempts: must be from 1 to 1000 \(got 0\); keeping the last valid value$/],
        ['escape-attempts-input', '2.5', /^options\.escape_attempts: must be an integer \(got 2\.5\)/],
        ['walk-probability-input', '1.5',
          /^options\.walk_probability: must be from 0 to 1 \(got 1\.5\); keeping the last valid value$/],
        ['walk-probability-input', 'often', /^options\.walk_probability: /],
        ['seed-input', '-3', /^options\.seed: /],
      ];
      for (const [id, value, says] of refused) {
        await setInput(page, id, value);
        const message = await page.locator(`#${id}`).evaluate(
          (input) => input.parentElement.querySelector('.field-error').textContent);
        assert.match(message, says, `${id} = ${value}`);
        assert.equal(await page.locator(`#${id}`).getAttribute('aria-invalid'), 'true', id);
        assert.deepEqual(await settingsOf(page), planner3Defaults, `${id} = ${value} changed the settings`);
      }
      assert.deepEqual((await copiedLink(page)).settings, planner3Defaults);

      await setInput(page, 'escape-attempts-input', '5');
      await setInput(page, 'walk-probability-input', '0.5');
      await setInput(page, 'seed-input', '7');
      const wanted = { ...planner3Defaults, escape_attempts: 5, walk_probability: 0.5, seed: 7 };
      assert.deepEqual(await settingsOf(page), wanted);
      assert.equal(await page.locator('[aria-invalid="true"]').count(), 0);
      assert.deepEqual((await copiedLink(page)).settings, wanted);

      // Another planner's link leaves planner 3's keys out; back on planner 3 they are there.
      await selectPlanner(page, 2);
      assert.equal('escape_attempts' in (await copiedLink(page)).settings, false);
      await selectPlanner(page, 3);
      assert.deepEqual(await settingsOf(page), wanted);
    });

  session.test('picking a scene of two 3-link arms in the bar\'s plane selects planner 3',
    async ({ open }) => {
      const page = await open();
      await showScene(page, 'figure-1.json');
      await waitUntil(page, 'planner 3 for figure-1',
        () => document.getElementById('planner-select').value === '3');
      assert.match(await text(page, 'planner-note'),
        /^Planner 3 selected: figure-1 has two 3-link arms in the bar's plane, Planner 1 does not plan it\.$/);
      assert.deepEqual((await shownFields(page)).planner3, planner3Ids);
      await showScene(page, 'figure-4.json');
      await waitUntil(page, 'planner 2 for figure-4',
        () => document.getElementById('planner-select').value === '2');
      assert.match(await text(page, 'planner-note'), /^Planner 2 selected: figure-4 .* Planner 3 does not plan it\.$/);
      await showScene(page, 'figure-5.json');
      await waitUntil(page, 'planner 3 for figure-5',
        () => document.getElementById('planner-select').value === '3');
    });

  session.test('planner 3 on figure-1 with seed 33 plans as the native CLI does; its stats in a table',
    async ({ open, shot }) => {
      const page = await open();
      await showScene(page, 'figure-1.json');
      await waitUntil(page, 'planner 3 for figure-1',
        () => document.getElementById('planner-select').value === '3');
      await setInput(page, 'seed-input', '33');
      await setInput(page, 'time-limit-input', String(timeLimitS));
      const settings = await settingsOf(page);
      assert.deepEqual(settings, { ...planner3Defaults, seed: 33, time_limit_s: timeLimitS });

      const started = Date.now();
      await page.locator('#plan-button').click();
      await waitUntil(page, 'the plan to finish', () => document.body.dataset.planState === 'done',
        undefined, planTimeout);
      const seconds = (Date.now() - started) / 1000;
      const outcome = await text(page, 'outcome');
      await shot(page, 'planned');
      const planText = await page.evaluate(() => window.dualarmPage.planText());
      assert.ok(planText, `no plan came back: ${await describeState(page)}`);
      const sceneText = await page.evaluate(() => window.dualarmPage.sceneText());
      const plan = JSON.parse(planText);
      assert.equal(plan.planner, 'planner3');
      assert.equal(plan.seed, 33);
      assert.match(outcome, new RegExp(`^${plan.status} in `));
      console.log(`# figure-1, Planner 3 seed 33 in the page: ${plan.status} after ` +
        `${seconds.toFixed(2)} s, planner's time ${(plan.stats.time_ms / 1000).toFixed(2)} s`);

      // The native CLI, given the page's scene and settings, gives the same document.
      const dir = mkdtempSync(path.join(tmpdir(), 'dualarm-planner3-'));
      try {
        const files = { scene: path.join(dir, 'scene.json'), options: path.join(dir, 'options.json'),
          plan: path.join(dir, 'plan.json') };
        writeFileSync(files.scene, sceneText);
        writeFileSync(files.options, JSON.stringify(settings));
        const cli = runCli(['plan', files.scene, '--options', files.options, '-o', files.plan, '--json']);
        assert.ok(cli.status === 0 || cli.status === 1, `exit ${cli.status}: ${cli.stderr}`);
        const nativeText = readFileSync(files.plan, 'utf8').replace(/\n$/, '');
        const nativePlan = JSON.parse(nativeText);
        assert.equal(cli.status, nativePlan.status === 'solved' ? 0 : 1, cli.stderr);
        assert.equal(nativePlan.planner, 'planner3');
        assert.equal(nativePlan.seed, 33);
        assert.equal(nativePlan.status, 'solved', 'figure-1 seed 33 solves natively in about 0.1 s');
        const [browser, native] = planDigests([planText, nativeText]);
        assert.match(native, /^[0-9a-f]{16}$/);
        if (plan.status === 'timeout' || nativePlan.status === 'timeout') {
          console.log(`# not compared: the page's plan is ${plan.status}, the CLI's ` +
            `${nativePlan.status} (a time limit was reached)`);
        } else {
          assert.equal(browser, native, 'the page\'s plan differs from the native CLI\'s: were ' +
            'build-wasm and the CLI built from the same sources?');
          assert.equal(untimed(planText), untimed(nativeText));
        }
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }

      // The table holds a row for each of Planner 3's stats the plan carries, and is shown iff any.
      const rows = Object.fromEntries(await page.locator('#plan-stats tbody tr').evaluateAll(
        (list) => list.map((tr) => [tr.cells[0].textContent, tr.cells[1].textContent])));
      const count = (x) => Math.round(x).toLocaleString('en-US');
      const s = plan.stats;
      const expected = {};
      if (typeof s.minima === 'number') expected['local minima'] = count(s.minima);
      if (typeof s.escapes_won === 'number' && typeof s.escapes_tried === 'number') {
        expected['escapes won'] = `${count(s.escapes_won)} of ${count(s.escapes_tried)}`;
      }
      if (typeof s.random_walks === 'number') expected['random walks'] = count(s.random_walks);
      if (typeof s.backtracks === 'number') expected.backtracks = count(s.backtracks);
      if (typeof s.search_ms === 'number') expected['time: search'] = `${count(s.search_ms)} ms`;
      for (const [label, value] of Object.entries(expected)) assert.equal(rows[label], value, label);
      const anyStat = ['minima', 'escapes_tried', 'down_steps', 'potential_ms', 'search_ms',
        'check_ms', 'smoothing_gain', 'transit_attempts'].some((k) => typeof s[k] === 'number');
      assert.equal(await page.locator('#plan-stats').isVisible(), anyStat, JSON.stringify(s));
      if (anyStat) {
        assert.equal((await page.locator('#plan-stats caption').textContent()).trim(),
          'randomized potential field search');
      }
    }, { timeout: timeouts.test + planTimeout });
});
