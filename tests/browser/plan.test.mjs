// Planner 1 in the page's worker: figure-2 solved with progress shown, the animation plays, the
// timeline shows the plan's segments and events, the plan is the native CLI's, and cancel stops
// a long run while the page stays live.

import assert from 'node:assert/strict';
import { setTimeout as sleep } from 'node:timers/promises';
import { after, before, describe } from 'node:test';

import {
  canvasPixels, describeState, pixelsChanged, planDigests, runCli, Session, setInput, showScene,
  text, timeouts, waitUntil,
} from './harness.mjs';

const segmentKinds = ['one_arm_transit', 'transfer', 'two_arm_transit'];
const eventKinds = ['grasp', 'regrasp', 'swap', 'ungrasp'];

/** Clicks Plan and waits for the run to end; returns the outcome line. */
async function planAndWait(page, timeout = timeouts.plan) {
  await page.locator('#plan-button').click();
  await waitUntil(page, 'the plan to finish', () => document.body.dataset.planState === 'done',
    undefined, timeout);
  return text(page, 'outcome');
}

describe('planning in the page', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  session.test('Planner 1 solves figure-2 with progress, then plays it along a timeline',
    async ({ open, shot }) => {
      const page = await open();
      await showScene(page, 'figure-2.json');
      await page.locator('#planner-select').selectOption('1');
      const outcome = await planAndWait(page);
      assert.match(outcome, /^solved\b/, await describeState(page));
      assert.match(outcome, /\b2 regrasps\b/);
      assert.equal((await text(page, 'outcome-message')).trim(), '');
      assert.ok(await page.evaluate(() => window.dualarmPage.progressEvents()) > 0,
        'no progress report reached the page');
      assert.equal(await page.locator('#progress').evaluate((e) => e.value), 1);
      const plan = JSON.parse(await page.evaluate(() => window.dualarmPage.planText()));
      assert.equal(plan.status, 'solved');
      assert.equal(plan.stats.regrasps, 2);
      await shot(page, 'solved');

      // The timeline: the plan's three kinds of segment, and events that move the animation.
      const segments = await page.locator('#timeline .segment').evaluateAll(
        (list) => list.map((e) => e.dataset.kind));
      assert.deepEqual([...new Set(segments)].sort(), segmentKinds);
      assert.deepEqual([...new Set(plan.segments.map((s) => s.kind))].sort(), segmentKinds);
      const events = page.locator('#timeline .event');
      const kinds = await events.evaluateAll((list) => list.map((e) => e.dataset.kind));
      assert.ok(kinds.length >= 2, `${kinds.length} event(s) on the timeline`);
      for (const kind of kinds) assert.ok(eventKinds.includes(kind), `event kind ${kind}`);
      await events.last().click();
      const atLast = await page.evaluate(() => window.dualarmPage.frame());
      await events.first().click();
      const atFirst = await page.evaluate(() => window.dualarmPage.frame());
      assert.ok(Number.isFinite(atLast) && Number.isFinite(atFirst), `${atFirst}, ${atLast}`);
      assert.ok(atLast > atFirst, `the last event at ${atLast}, the first at ${atFirst}`);

      // Play: the animation's time moves and the canvas changes between two frames.
      await page.locator('#play-button').click();
      const before = await canvasPixels(page);
      const frameBefore = await page.evaluate(() => window.dualarmPage.frame());
      await sleep(400);
      const later = await canvasPixels(page);
      const frameLater = await page.evaluate(() => window.dualarmPage.frame());
      await shot(page, 'playing');
      assert.ok(frameLater > frameBefore, `frame ${frameBefore} then ${frameLater}`);
      const changed = pixelsChanged(before, later);
      assert.ok(changed > 20, `only ${changed} pixels changed while playing`);

      // Pause holds the frame.
      await page.locator('#play-button').click();
      const paused = await page.evaluate(() => window.dualarmPage.frame());
      await sleep(300);
      assert.equal(await page.evaluate(() => window.dualarmPage.frame()), paused);
    });

  session.test('the page plans figure-2 as the native CLI does, to the same digest',
    async ({ open }) => {
      const page = await open();
      await showScene(page, 'figure-2.json');
      const outcome = await planAndWait(page);
      assert.match(outcome, /^solved\b/, await describeState(page));
      const planText = await page.evaluate(() => window.dualarmPage.planText());
      const settings = await page.evaluate(() => window.dualarmPage.settings());
      const cli = runCli(['plan', 'scenes/figure-2.json', '--json',
        '--planner', String(settings.planner), '--grid', settings.grid.join('x'),
        '--time-limit', String(settings.time_limit_s), '--seed', String(settings.seed)]);
      assert.equal(cli.status, 0, cli.stderr);
      const [browser, native] = planDigests([planText, cli.stdout]);
      assert.match(native, /^[0-9a-f]{16}$/);
      assert.equal(browser, native);
      assert.equal(JSON.parse(planText).seed, settings.seed);
    });

  session.test(
    'a planner module that fails inside is recreated, the outcome says so, and the next plan is solved',
    async ({ open }) => {
      const page = await open();
      await showScene(page, 'figure-2.json');
      assert.match(await planAndWait(page), /^solved\b/, await describeState(page));
      const worker = page.workers().find((w) => w.url().endsWith('/worker.js'));
      assert.ok(worker, `no planner worker among ${page.workers().map((w) => w.url())}`);
      // A JS exception thrown through the core's frames, as an abort or a trap would be: the
      // core reads the clock (performance.now) as it plans.
      await worker.evaluate(() => {
        performance.now = () => {
          delete performance.now;
          throw new RangeError('injected failure');
        };
      });
      assert.equal(await planAndWait(page), 'error', await describeState(page));
      assert.match(await text(page, 'outcome-message'), new RegExp(
        '^dualarm: the module cannot be used any more: plan\\(\\) failed inside it ' +
        '\\(RangeError: injected failure\\); .*\\. The planner\'s wasm module was recreated: ' +
        'plan again\\.$'));
      assert.match(await planAndWait(page), /^solved\b/, await describeState(page));
    });

  session.test('cancel stops a long run within seconds and the page plans again after it',
    async ({ open, shot }) => {
      // p1-wall has no solution: at this grid its search runs for tens of seconds even natively,
      // so the run is surely still going when Cancel is pressed, however fast the machine.
      const page = await open();
      await showScene(page, 'p1-wall.json');
      await setInput(page, 'grid-input', '512x512x720');
      await setInput(page, 'time-limit-input', '600');
      const settings = await page.evaluate(() => window.dualarmPage.settings());
      assert.deepEqual(settings.grid, [512, 512, 720]);
      assert.equal(settings.time_limit_s, 600);

      await page.locator('#plan-button').click();
      await waitUntil(page, 'the run to report progress', () =>
        document.body.dataset.planState === 'running' && window.dualarmPage.progressEvents() > 0,
      undefined, 30_000);
      // The page stays live while the worker plans: the elapsed time keeps moving.
      const elapsed = await text(page, 'elapsed');
      await waitUntil(page, 'the elapsed time to move while planning',
        (was) => document.getElementById('elapsed').textContent !== was, elapsed, 5_000);
      assert.match(await text(page, 'progress-phase'), /\S/, 'no phase shown while running');
      await shot(page, 'running');

      await page.locator('#cancel-button').click();
      await waitUntil(page, 'cancel to end the run', () =>
        document.body.dataset.planState === 'done', undefined, 5_000);
      assert.match(await text(page, 'outcome'), /^cancelled\b/, await describeState(page));
      await shot(page, 'cancelled');

      await showScene(page, 'figure-2.json');
      await setInput(page, 'grid-input', '128x128x120');
      assert.match(await planAndWait(page), /^solved\b/, await describeState(page));
    });
});
