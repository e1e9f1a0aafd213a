// The page loads in Chromium with no console errors, offers every control of its contract, marks
// itself ready and draws the bundled scenes on its canvas.

import assert from 'node:assert/strict';
import { after, before, describe } from 'node:test';

import {
  bundledSceneFiles, canvasPixels, pageScene, pixelsChanged, pixelStats, Session, showScene,
  timeouts, waitUntil,
} from './harness.mjs';

// Every id the tests drive, from the page's contract.
const contractIds = [
  'scene-select', 'new-scene', 'open-file', 'save-file', 'view', 'status', 'messages', 'undo',
  'redo', 'help', 'help-overlay', 'add-rect', 'add-polygon', 'delete-obstacle', 'planner-select',
  'grid-input', 'time-limit-input', 'seed-input', 'plan-button', 'cancel-button', 'progress',
  'progress-phase', 'elapsed', 'outcome', 'outcome-message', 'play-button', 'speed-select', 'scrub',
  'prev-event', 'next-event', 'timeline', 'show-trace', 'download-svg', 'download-plan',
  'copy-link', 'link-output', 'planner-note', 'grid-field', 'planner2-settings', 'cgrasp-cells-input',
  'cgrasp-step-degrees', 'max-jump-points-input', 'closeness-increments-input',
  'successor-order-select', 'plan-stats', 'planner3-settings', 'escape-attempts-input',
  'walk-probability-input',
];
const hooks = ['sceneText', 'settings', 'planText', 'progressEvents', 'worldToClient', 'frame'];

describe('the page in Chromium', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  session.test('loads with every control of its contract and no console errors', async ({ open }) => {
    const page = await open();
    const missing = await page.evaluate((ids) => ids.filter((id) => !document.getElementById(id)),
      contractIds);
    assert.deepEqual(missing, [], 'ids missing from the page');
    const hookTypes = await page.evaluate((names) =>
      names.map((n) => `${n}: ${typeof window.dualarmPage?.[n]}`), hooks);
    assert.deepEqual(hookTypes, hooks.map((n) => `${n}: function`));
    assert.equal(await page.locator('body').getAttribute('data-plan-state'), 'idle');
    assert.equal(await page.locator('#status').evaluate((e) => e.classList.contains('error')), false,
      await page.locator('#status').textContent());

    const options = await page.locator('#scene-select option').evaluateAll(
      (list) => list.map((o) => o.value));
    assert.deepEqual(options.filter((v) => v.endsWith('.json')), bundledSceneFiles());
    assert.equal(await page.locator('#scene-select').inputValue(), bundledSceneFiles()[0]);
    assert.equal((await pageScene(page)).format, 'dualarm-scene/1');
    assert.equal(await page.evaluate(() => window.dualarmPage.planText()), null);

    const settings = await page.evaluate(() => window.dualarmPage.settings());
    assert.deepEqual(Object.keys(settings).sort(), ['grid', 'planner', 'seed', 'time_limit_s']);
    assert.equal(settings.grid.length, 3);
    assert.ok(await page.locator('#planner-select option[value="1"]').count() === 1,
      'planner-select offers Planner 1');
  });

  session.test('draws the first scene and redraws when another is chosen', async ({ open, shot }) => {
    const page = await open();
    const first = await canvasPixels(page);
    const firstStats = pixelStats(first);
    assert.ok(first.width > 0 && first.height > 0, 'the canvas has a size');
    assert.ok(firstStats.colours >= 3, `the canvas has ${firstStats.colours} colour(s)`);
    assert.ok(firstStats.notBackground > firstStats.total / 100,
      `only ${firstStats.notBackground} of ${firstStats.total} pixels drawn`);
    await shot(page, bundledSceneFiles()[0]);

    await showScene(page, 'figure-2.json');
    const second = await canvasPixels(page);
    assert.ok(pixelStats(second).notBackground > pixelStats(second).total / 100);
    const changed = pixelsChanged(first, second);
    assert.ok(changed > first.data.length / 4 / 100, `only ${changed} pixels changed`);
  });

  session.test('opens and closes the help overlay with its button, Escape and ?', async ({ open, shot }) => {
    const page = await open();
    const overlay = page.locator('#help-overlay');
    assert.equal(await overlay.getAttribute('hidden'), '', 'the overlay starts hidden');
    await page.locator('#help').click();
    await waitUntil(page, 'the help overlay to open',
      () => !document.getElementById('help-overlay').hidden);
    assert.match(await overlay.textContent(), /\S/, 'the overlay lists something');
    await shot(page, 'help open');
    await page.keyboard.press('Escape');
    await waitUntil(page, 'Escape to close the overlay',
      () => document.getElementById('help-overlay').hidden);
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('?');
    await waitUntil(page, '? to open the overlay',
      () => !document.getElementById('help-overlay').hidden);
    await page.keyboard.press('?');
    await waitUntil(page, '? to close the overlay',
      () => document.getElementById('help-overlay').hidden);
  });
});
