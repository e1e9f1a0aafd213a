// The trajectory in the page: Planner 1's plan of figure-2 is timed in the worker; its JSON and CSV
// downloads are byte for byte what the native CLI's `dualarm export` writes for the same plan, the
// plot panel shows the core's SVG of every joint, and the player runs on the trajectory's clock
// (its duration, its samples, its grip times, in real time). A trajectory the core refuses is
// shown with its message, and the animation keeps the plan's own clock.

import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { deflateRawSync } from 'node:zlib';
import { after, before, describe } from 'node:test';

import {
  describeState, readRepoFile, runCli, Session, showScene, text, timeouts, waitUntil,
} from './harness.mjs';

/** Clicks Plan and waits for the run to end; returns the outcome line. */
async function planAndWait(page, timeout = timeouts.plan) {
  await page.locator('#plan-button').click();
  await waitUntil(page, 'the plan to finish', () => document.body.dataset.planState === 'done',
    undefined, timeout);
  return text(page, 'outcome');
}

/** Clicks a download button; returns {name, bytes} of the file the page offered. */
async function download(page, id) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.locator(`#${id}`).click()]);
  return { name: file.suggestedFilename(), bytes: readFileSync(await file.path()) };
}

// The link format, built independently of web/link.js (docs/link-format.md).
const linkFragment = (settings, scene) => `#scene=${Buffer.from(deflateRawSync(
  `dualarm-link/1\n${settings}\n${scene}`, { level: 9 })).toString('base64url')}`;

const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} != ${b}`);
const timeOf = (point) => point.time_from_start.sec + point.time_from_start.nanosec / 1e9;

/** A page that has planned figure-2 with Planner 1 and holds its trajectory. */
async function solvedFigure2(open) {
  const page = await open();
  await showScene(page, 'figure-2.json');
  await page.locator('#planner-select').selectOption('1');
  assert.match(await planAndWait(page), /^solved\b/, await describeState(page));
  await waitUntil(page, 'the trajectory', () => window.dualarmPage.trajectoryText() !== null);
  return page;
}

describe('the trajectory in the page', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  session.test('figure-2\'s trajectory downloads as the native CLI exports it, with its plot',
    async ({ open, shot }) => {
      const page = await solvedFigure2(open);
      await shot(page, 'solved');

      // The plan as the page offers it, and the trajectory's files.
      const plan = await download(page, 'download-plan');
      assert.equal(plan.name, 'figure-2-plan.json');
      const json = await download(page, 'download-trajectory-json');
      const csv = await download(page, 'download-trajectory-csv');
      const svg = await download(page, 'download-trajectory-svg');
      assert.equal(json.name, 'figure-2-trajectory.json');
      assert.equal(csv.name, 'figure-2-trajectory.csv');
      assert.equal(svg.name, 'figure-2-trajectory.svg');

      // The native CLI exports the page's plan of the bundled scene to the same bytes.
      const dir = mkdtempSync(path.join(tmpdir(), 'dualarm-trajectory-'));
      let native;
      try {
        const file = (name) => path.join(dir, name);
        writeFileSync(file('plan.json'), plan.bytes);
        const run = (args) => {
          const r = runCli(['export', 'scenes/figure-2.json', file('plan.json'), ...args]);
          assert.equal(r.status, 0, `dualarm export ${args.join(' ')}: ${r.stderr}`);
        };
        run(['--format', 'json', '-o', file('t.json'), '--plot', file('t.svg')]);
        run(['--format', 'csv', '-o', file('t.csv')]);
        native = { json: readFileSync(file('t.json')), csv: readFileSync(file('t.csv')),
          svg: readFileSync(file('t.svg')) };
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
      assert.ok(json.bytes.equals(native.json), 'the JSON download differs from dualarm export\'s');
      assert.ok(csv.bytes.equals(native.csv), 'the CSV download differs from dualarm export\'s');
      assert.ok(svg.bytes.equals(native.svg), 'the plot differs from dualarm export --plot\'s');
      const doc = JSON.parse(json.bytes.toString('utf8'));
      assert.equal(doc.format, 'dualarm-trajectory/1');
      assert.equal(json.bytes.toString('utf8'), await page.evaluate(() => window.dualarmPage.trajectoryText()));
      // One CSV row per point, at the points' times.
      const rows = csv.bytes.toString('utf8').trimEnd().split('\n');
      assert.equal(rows.length, doc.points.length + 1);
      assert.equal(Number(rows.at(-1).split(',')[0]), doc.duration);

      // The plot panel: the core's SVG as an image that decoded, every joint's panel in it.
      const plotted = await page.locator('#trajectory-plot-image').evaluate(async (img) => {
        await img.decode();
        return { src: img.src, width: img.naturalWidth, height: img.naturalHeight, visible: img.checkVisibility() };
      });
      assert.match(plotted.src, /^blob:/);
      assert.ok(plotted.visible, 'the plot is hidden');
      assert.ok(plotted.width > 0 && plotted.height > 0, `the plot is ${plotted.width} x ${plotted.height}`);
      const svgText = svg.bytes.toString('utf8');
      assert.match(svgText, /^<\?xml|^<svg/);
      // One panel per planar joint, named after its arm, each with a position and a velocity plot.
      const scene = JSON.parse(readRepoFile('scenes/figure-2.json'));
      const wanted = scene.arms.flatMap((arm) => arm.links.map((_, k) => `${arm.name} joint ${k + 1}`));
      const names = [...svgText.matchAll(/<text class="joint-name"[^>]*>([^<]*)<\/text>/g)].map((m) => m[1]);
      assert.deepEqual(names.map((n) => wanted.find((w) => n.startsWith(w)) ?? n), wanted);
      assert.equal(wanted.length, doc.joint_names.length);
      for (const kind of ['joint', 'position', 'velocity']) {
        assert.equal((svgText.match(new RegExp(`class="${kind}"`, 'g')) ?? []).length, wanted.length, kind);
      }

      // Duration and rate near the plot.
      const n = doc.events.length;
      assert.equal((await text(page, 'trajectory-summary')).trim(),
        `${doc.duration.toFixed(2)} s at ${doc.rate_hz} Hz (${doc.points.length} samples, ${n} grip event${n === 1 ? '' : 's'})`);
      assert.equal(doc.rate_hz, 100);
    }, { timeout: timeouts.test + timeouts.plan });

  session.test('the player runs on the trajectory\'s clock: its duration, samples and grip times, in real time',
    async ({ open, shot }) => {
      const page = await solvedFigure2(open);
      const doc = JSON.parse(await page.evaluate(() => window.dualarmPage.trajectoryText()));
      const hook = (name) => page.evaluate((n) => window.dualarmPage[n](), name);

      // The timeline's total time is the trajectory's duration.
      assert.equal(await hook('clock'), 'trajectory');
      assert.equal(await hook('duration'), doc.duration);
      assert.equal(Number(await page.locator('#scrub').getAttribute('max')), doc.duration);
      assert.match(await text(page, 'time-display'), new RegExp(`/ ${doc.duration.toFixed(2)} s$`));
      assert.equal((await text(page, 'trajectory-message')).trim(), '');

      // Every mark on the timeline is at a grip time, and there the drawn configuration is that
      // sample's positions and bar pose.
      const gripTimes = doc.events.map((e) => e.time);
      const marks = page.locator('#timeline .event');
      const count = await marks.count();
      assert.ok(count >= 2, `${count} marks on the timeline`);
      for (let i = 0; i < count; ++i) {
        await marks.nth(i).click();
        const t = await hook('frame');
        const event = doc.events.find((e) => e.time === t);
        assert.ok(event, `mark ${i} at ${t} s, the grip times are ${gripTimes.join(', ')}`);
        const point = doc.points[event.sample];
        near(timeOf(point), t, 1e-9, `event ${event.type} at sample ${event.sample}`);
        const shown = await hook('configuration');
        const q = [...shown.arms[0], ...shown.arms[1]];
        assert.equal(q.length, point.positions.length);
        q.forEach((x, j) => near(x, point.positions[j], 1e-9, `joint ${j} at mark ${i}`));
        shown.object.forEach((x, j) => near(x, doc.object_poses[event.sample][j], 1e-9, `bar ${j} at mark ${i}`));
      }

      // Between two samples the configuration lies between theirs.
      const k = Math.floor(doc.points.length / 2);
      const [a, b] = [doc.points[k], doc.points[k + 1]];
      const mid = (timeOf(a) + timeOf(b)) / 2;
      await page.locator('#scrub').evaluate((input, t) => {
        input.value = String(t);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }, mid);
      assert.ok(Math.abs((await hook('frame')) - mid) < 1e-9);
      const between = await hook('configuration');
      [...between.arms[0], ...between.arms[1]].forEach((q, j) => {
        const [lo, hi] = [Math.min(a.positions[j], b.positions[j]), Math.max(a.positions[j], b.positions[j])];
        assert.ok(q >= lo - 1e-12 && q <= hi + 1e-12, `joint ${j}: ${q} outside [${lo}, ${hi}]`);
      });

      // Playing for about a second advances the time by about a second (1x; a loose bound).
      assert.ok(doc.duration > 3, `the trajectory lasts ${doc.duration} s`);
      await page.keyboard.press('Home');
      assert.equal(await hook('frame'), 0);
      await page.locator('#play-button').click();
      const wallStart = Date.now();
      const t0 = await hook('frame');
      await sleep(1000);
      const t1 = await hook('frame');
      const wall = (Date.now() - wallStart) / 1000;
      await page.locator('#play-button').click();
      await shot(page, 'played');
      const advanced = t1 - t0;
      console.log(`# played ${advanced.toFixed(3)} s of the trajectory in ${wall.toFixed(3)} s`);
      assert.ok(advanced >= 0.5 && advanced <= wall + 0.1,
        `the time advanced ${advanced} s in ${wall} s of playing`);
    }, { timeout: timeouts.test + timeouts.plan });

  session.test('a trajectory the core refuses is shown with its message, and the plan keeps its own clock',
    async ({ open, shot }) => {
      // The page's new scene with a joint so slow that its trajectory would need more samples than
      // the core allows (TrajectorySettings::max_samples); Planner 1 plans it all the same.
      const page = await open();
      await page.locator('#new-scene').click();
      const sceneDoc = JSON.parse(await page.evaluate(() => window.dualarmPage.sceneText()));
      for (const arm of sceneDoc.arms) arm.max_velocity = arm.links.map(() => 1e-5);
      const slow = await open(linkFragment('{"planner":1}', `${JSON.stringify(sceneDoc, null, 2)}\n`));
      assert.match(await planAndWait(slow), /^solved\b/, await describeState(slow));
      await waitUntil(slow, 'the trajectory\'s message',
        () => /^No trajectory: /.test(document.getElementById('trajectory-message').textContent));
      const message = await text(slow, 'trajectory-message');
      assert.match(message, /^No trajectory: trajectory: /);
      assert.match(message, /The animation runs on the plan's own clock instead/);
      assert.equal(await slow.evaluate(() => window.dualarmPage.clock()), 'plan');
      assert.equal(await slow.evaluate(() => window.dualarmPage.trajectoryText()), null);
      for (const id of ['download-trajectory-json', 'download-trajectory-csv', 'download-trajectory-svg']) {
        assert.equal(await slow.locator(`#${id}`).isDisabled(), true, id);
      }
      assert.equal(await slow.locator('#trajectory-plot').isHidden(), true);
      assert.equal((await text(slow, 'trajectory-summary')).trim(), '');
      // The plan still plays.
      assert.equal(await slow.locator('#play-button').isDisabled(), false);
      assert.ok(await slow.evaluate(() => window.dualarmPage.duration()) > 0);
      await shot(slow, 'refused');
    }, { timeout: timeouts.test + timeouts.plan });
});
