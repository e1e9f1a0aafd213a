// Planner 2 in the page: its settings replace Planner 1's grid when it is selected and are read by
// the core; a link carrying them opens into its fields; picking a scene from the list selects the
// planner made for its layout; on figure-4 it plans as the native CLI does, to the same digest, and
// the outcome shows the manipulation graph's figures.

import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { deflateRawSync } from 'node:zlib';
import { after, before, describe } from 'node:test';

import {
  checkPlans, copiedLink, describeState, planDigests, readRepoFile, runCli, Session, setInput,
  showScene, text, timeouts, waitUntil,
} from './harness.mjs';

// Natively Planner 2 takes about 1.7 s on figure-4 and the wasm module about 2.5 s in Node; the
// budget leaves room for a loaded machine.
const planTimeout = timeouts.plan;

// The link format, built independently of web/link.js: base64url(raw DEFLATE(header, settings,
// scene)) (docs/link-format.md).
const linkFragment = (settings, scene) => `#scene=${Buffer.from(deflateRawSync(
  `dualarm-link/1\n${settings}\n${scene}`, { level: 9 })).toString('base64url')}`;

const planner2Defaults = {
  planner: 2, time_limit_s: 60, seed: 1, cgrasp_cells_per_turn: 120, max_jump_points: 30,
  closeness_increments: 3, successor_order: 'goal_then_size',
};
const planner2Ids = ['cgrasp-cells-input', 'max-jump-points-input', 'closeness-increments-input',
  'successor-order-select'];

/** Clicks Plan and waits for the run to end; returns the outcome line. */
async function planAndWait(page, timeout = planTimeout) {
  await page.locator('#plan-button').click();
  await waitUntil(page, 'the plan to finish', () => document.body.dataset.planState === 'done',
    undefined, timeout);
  return text(page, 'outcome');
}

/** Which of the planners' own settings are shown: {grid, planner2: [ids visible]}. */
async function shownFields(page) {
  return page.evaluate((ids) => ({
    grid: document.getElementById('grid-input').checkVisibility(),
    planner2: ids.filter((id) => document.getElementById(id).checkVisibility()),
  }), planner2Ids);
}

async function selectPlanner(page, n) {
  await page.locator('#planner-select').selectOption(String(n));
  await waitUntil(page, `planner ${n} in the settings`,
    (want) => window.dualarmPage.settings().planner === want, n);
}

describe('Planner 2 in the page', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  session.test('the planner list names the planners, and each shows its own settings',
    async ({ open, shot }) => {
      const page = await open();
      const options = await page.locator('#planner-select option').evaluateAll(
        (list) => list.map((o) => ({ value: o.value, label: o.textContent })));
      assert.deepEqual(options.slice(0, 2), [
        { value: '1', label: '1 — arms above the bar (paper §4)' },
        { value: '2', label: '2 — arms in the bar\'s plane (paper §5)' },
      ]);
      assert.equal(await page.locator('#planner-select').inputValue(), '1');
      assert.deepEqual(await shownFields(page), { grid: true, planner2: [] });

      await selectPlanner(page, 2);
      assert.deepEqual(await shownFields(page), { grid: false, planner2: planner2Ids });
      assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()), planner2Defaults);
      assert.equal(await page.locator('#cgrasp-cells-input').inputValue(), '120');
      assert.equal((await text(page, 'cgrasp-step-degrees')).trim(), '3° a cell');
      assert.equal(await page.locator('#successor-order-select').inputValue(), 'goal_then_size');
      await shot(page, 'planner 2 settings');

      await selectPlanner(page, 1);
      assert.deepEqual(await shownFields(page), { grid: true, planner2: [] });
      assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()),
        { planner: 1, grid: [128, 128, 120], time_limit_s: 60, seed: 1 });
    });

  session.test('planner 2\'s settings are read by the core: a refused value keeps the last valid one',
    async ({ open }) => {
      const page = await open();
      await selectPlanner(page, 2);
      const refused = [
        ['max-jump-points-input', '0',
          /^options\.max_jump_points: must be from 1 to 100000 \(got 0\); keeping the last valid value$/],
        ['cgrasp-cells-input', '7',
          /^options\.cgrasp_cells_per_turn: must be from 8 to 200 \(got 7\); keeping/],
        ['cgrasp-cells-input', '12.5', /^options\.cgrasp_cells_per_turn: must be an integer/],
        ['closeness-increments-input', '0', /^options\.closeness_increments: must be > 0 \(got 0\)/],
        ['closeness-increments-input', 'three', /^options\.closeness_increments: /],
      ];
      for (const [id, value, says] of refused) {
        await setInput(page, id, value);
        const message = await page.locator(`#${id}`).evaluate(
          (input) => input.parentElement.querySelector('.field-error').textContent);
        assert.match(message, says, `${id} = ${value}`);
        assert.equal(await page.locator(`#${id}`).getAttribute('aria-invalid'), 'true', id);
        assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()), planner2Defaults,
          `${id} = ${value} changed the settings`);
      }
      // Refused values are not sent: neither in the settings the planner gets nor in a link.
      assert.deepEqual((await copiedLink(page)).settings, planner2Defaults);

      // Accepted values replace them and clear the messages.
      await setInput(page, 'max-jump-points-input', '12');
      await setInput(page, 'cgrasp-cells-input', '90');
      await setInput(page, 'closeness-increments-input', '2.5');
      await page.locator('#successor-order-select').selectOption('index');
      const wanted = { ...planner2Defaults, max_jump_points: 12, cgrasp_cells_per_turn: 90,
        closeness_increments: 2.5, successor_order: 'index' };
      await waitUntil(page, 'the successor order in the settings',
        () => window.dualarmPage.settings().successor_order === 'index');
      assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()), wanted);
      assert.equal((await text(page, 'cgrasp-step-degrees')).trim(), '4° a cell');
      assert.equal(await page.locator('[aria-invalid="true"]').count(), 0);
      assert.deepEqual((await copiedLink(page)).settings, wanted);

      // Planner 1's settings do not carry planner 2's, and back again they are still there.
      await selectPlanner(page, 1);
      const planner1 = (await copiedLink(page)).settings;
      assert.deepEqual(Object.keys(planner1).sort(), ['grid', 'planner', 'seed', 'time_limit_s']);
      await selectPlanner(page, 2);
      assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()), wanted);
    });

  session.test('a link carrying planner 2\'s settings opens into its fields, and Copy link keeps them',
    async ({ open }) => {
      // figure-2 is a Planner 1 scene: opened from a link, the link's planner stays all the same.
      const figure2 = readRepoFile('scenes/figure-2.json');
      const page = await open(linkFragment('{"planner":2,"max_jump_points":5}', figure2));
      assert.equal(await page.locator('#status').evaluate((e) => e.classList.contains('error')),
        false, await text(page, 'status'));
      assert.equal(await page.locator('#planner-select').inputValue(), '2');
      assert.equal(await page.locator('#max-jump-points-input').inputValue(), '5');
      assert.deepEqual(await shownFields(page), { grid: false, planner2: planner2Ids });
      assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()),
        { ...planner2Defaults, max_jump_points: 5 });
      assert.equal(await page.locator('#extra-options').isHidden(), true);
      assert.equal((await text(page, 'planner-note')).trim(), '');
      assert.equal(await page.evaluate(() => window.dualarmPage.sceneText()), figure2);

      // Every planner-2 key, and an option the page has no field for, survive a copied link.
      const all = { planner: 2, time_limit_s: 20, seed: 7, cgrasp_cells_per_turn: 60,
        max_jump_points: 9, closeness_increments: 1.5, successor_order: 'index',
        jump_max_expansions: 20000 };
      const second = await open(linkFragment(JSON.stringify(all), figure2));
      const { jump_max_expansions: extra, ...shown } = all;
      assert.deepEqual(await second.evaluate(() => window.dualarmPage.settings()), shown);
      assert.equal(await second.locator('#successor-order-select').inputValue(), 'index');
      assert.match(await text(second, 'extra-options'), /"jump_max_expansions":20000/);
      const copied = await copiedLink(second);
      assert.deepEqual(copied.settings, { ...shown, jump_max_expansions: extra });
      const third = await open(copied.link);
      assert.deepEqual(await third.evaluate(() => window.dualarmPage.settings()), shown);
      assert.equal(await third.evaluate(() => window.dualarmPage.sceneText()), figure2);

      // A link whose planner-2 value the core refuses is refused as a whole, with its message.
      const bad = await open(linkFragment('{"planner":2,"max_jump_points":0}', figure2));
      assert.match(await text(bad, 'status'),
        /^Cannot open the link: options\.max_jump_points: must be from 1 to 100000 \(got 0\)/);
      assert.equal(await bad.locator('#planner-select').inputValue(), '1');
    });

  session.test('picking a scene from the list selects the planner made for its layout',
    async ({ open, shot }) => {
      const page = await open();
      await showScene(page, 'figure-4.json');
      await waitUntil(page, 'planner 2 for figure-4',
        () => document.getElementById('planner-select').value === '2');
      assert.match(await text(page, 'planner-note'), /Planner 2 selected: figure-4 has its arms in the bar's plane/);
      assert.deepEqual(await shownFields(page), { grid: false, planner2: planner2Ids });
      await showScene(page, 'figure-2.json');
      await waitUntil(page, 'planner 1 for figure-2',
        () => document.getElementById('planner-select').value === '1');
      assert.match(await text(page, 'planner-note'), /Planner 1 selected: figure-2 has its arms above the bar/);
      // figure-1's arms have three links: Planner 3 is its (tests/browser/planner3.test.mjs).
      await showScene(page, 'figure-1.json');
      await waitUntil(page, 'planner 3 for figure-1', () => document.getElementById('planner-select').value === '3');
      assert.match(await text(page, 'planner-note'), /Planner 3 selected: figure-1 has two 3-link arms/);

      // A planner chosen by hand is kept for the scene open: Planner 1 on figure-4 is refused by
      // the core, which says why, and the outcome has no graph figures.
      await showScene(page, 'figure-4.json');
      await waitUntil(page, 'planner 2 for figure-4',
        () => document.getElementById('planner-select').value === '2');
      await selectPlanner(page, 1);
      assert.equal((await text(page, 'planner-note')).trim(), '');
      assert.match(await planAndWait(page), /^invalid_scene\b/, await describeState(page));
      assert.match(await text(page, 'outcome-message'), /\S/);
      assert.equal(await page.locator('#plan-stats').isHidden(), true);
      await shot(page, 'planner 1 on figure-4');
    });

  session.test('Planner 2 solves figure-4 as the native CLI does, and shows its graph\'s figures',
    async ({ open, shot }) => {
      const page = await open();
      await showScene(page, 'figure-4.json');
      await selectPlanner(page, 2);
      const started = Date.now();
      const outcome = await planAndWait(page);
      const seconds = (Date.now() - started) / 1000;
      assert.match(outcome, /^solved\b/, await describeState(page));
      assert.match(outcome, /\b1 regrasp\b/);
      assert.equal((await text(page, 'outcome-message')).trim(), '');
      assert.ok(await page.evaluate(() => window.dualarmPage.progressEvents()) > 0,
        'no progress report reached the page');
      await shot(page, 'solved');
      const planText = await page.evaluate(() => window.dualarmPage.planText());
      const sceneText = await page.evaluate(() => window.dualarmPage.sceneText());
      const settings = await page.evaluate(() => window.dualarmPage.settings());
      const plan = JSON.parse(planText);
      assert.equal(plan.planner, 'planner2');
      assert.equal(plan.status, 'solved');
      console.log(`# figure-4, Planner 2 in the page: ${seconds.toFixed(2)} s to solved, ` +
        `planner's time ${(plan.stats.time_ms / 1000).toFixed(2)} s`);

      // The module's checker accepts it.
      const [report] = checkPlans(sceneText, [planText]);
      assert.equal(report.valid, true, JSON.stringify(report.violations.slice(0, 3)));

      // The native CLI, given the page's scene and settings, plans the same, and its checker agrees.
      const dir = mkdtempSync(path.join(tmpdir(), 'dualarm-planner2-'));
      try {
        const files = { scene: path.join(dir, 'scene.json'), options: path.join(dir, 'options.json'),
          plan: path.join(dir, 'plan.json') };
        writeFileSync(files.scene, sceneText);
        writeFileSync(files.options, JSON.stringify(settings));
        const cli = runCli(['plan', files.scene, '--options', files.options, '-o', files.plan, '--json']);
        assert.equal(cli.status, 0, cli.stderr);
        const check = runCli(['check', files.scene, files.plan]);
        assert.equal(check.status, 0, `${check.stdout}${check.stderr}`);
        const [browser, native] = planDigests([planText, readFileSync(files.plan, 'utf8')]);
        assert.match(native, /^[0-9a-f]{16}$/);
        assert.equal(browser, native, 'the page\'s plan differs from the native CLI\'s: were ' +
          'build-wasm and build built from the same sources?');
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }

      // The outcome lists the manipulation graph's figures, from the plan's stats.
      assert.equal(await page.locator('#plan-stats').isVisible(), true);
      const rows = Object.fromEntries(await page.locator('#plan-stats tbody tr').evaluateAll(
        (list) => list.map((tr) => [tr.cells[0].textContent, tr.cells[1].textContent])));
      const count = (x) => Math.round(x).toLocaleString('en-US');
      const s = plan.stats;
      assert.equal(rows['C_grasp components, pairing [0, 1]'], count(s.components_p01));
      assert.equal(rows['C_grasp components, pairing [1, 0]'], count(s.components_p10));
      assert.equal(rows['nodes reached'], count(s.nodes_reached));
      assert.equal(rows['links found'], count(s.links));
      assert.equal(rows['jump points tried'], `${count(s.jump_points_tried)} of ${count(s.jump_points)}`);
      for (const label of ['C_grasp grid', 'components', 'graph search', 'transfer paths', 'check']) {
        assert.match(rows[`time: ${label}`] ?? '', /^[\d,]+ ms$/, label);
      }
    }, { timeout: timeouts.test + planTimeout });
});
