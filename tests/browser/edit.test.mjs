// Editing with the mouse: an obstacle dragged onto the bar's start pose is named, with the bar, in
// an error of the live validation; undo takes the drag back, redo brings it again.

import assert from 'node:assert/strict';
import { after, before, describe } from 'node:test';

import {
  dragWorld, grabPoint, pageScene, Session, showScene, timeouts, waitUntil,
} from './harness.mjs';

/** The texts of the messages list's error items. */
function errorMessages(page) {
  return page.locator('#messages li.error').evaluateAll((list) => list.map((li) => li.textContent));
}

describe('editing the scene', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  session.test('an obstacle dragged onto the bar\'s start is shown colliding, and undo clears it',
    async ({ open, shot }) => {
      const page = await open();
      await showScene(page, 'figure-2.json');
      assert.deepEqual(await errorMessages(page), [], 'figure-2 starts valid');
      const originalText = await page.evaluate(() => window.dualarmPage.sceneText());
      const scene = JSON.parse(originalText);
      const index = 0;
      const name = scene.obstacles[index].name;
      assert.ok(name, 'the obstacle has a name to look for');
      const grab = grabPoint(scene, index);
      assert.ok(grab.clearance > 0.2, `the obstacle's best grab point is ${grab.clearance} m from others`);
      const target = scene.start.object.slice(0, 2);
      await dragWorld(page, grab.point, target);

      // The obstacle moved by the drag (to within a few pixels' worth of metres).
      const moved = (await pageScene(page)).obstacles[index].polygon;
      const [dx, dy] = [target[0] - grab.point[0], target[1] - grab.point[1]];
      scene.obstacles[index].polygon.forEach(([x, y], i) => {
        assert.ok(Math.abs(moved[i][0] - (x + dx)) < 0.1 && Math.abs(moved[i][1] - (y + dy)) < 0.1,
          `vertex ${i} at ${moved[i]}, expected near ${[x + dx, y + dy]}`);
      });

      await waitUntil(page, 'an error naming the bar and the obstacle', (obstacle) =>
        [...document.querySelectorAll('#messages li.error')].some(
          (li) => /\bbar\b/.test(li.textContent) && li.textContent.includes(obstacle)), name);
      const errors = await errorMessages(page);
      assert.ok(errors.some((m) => m.includes(`obstacle '${name}'`)), errors.join('\n'));
      await shot(page, 'collision');

      await page.locator('#undo').click();
      await waitUntil(page, 'undo to clear the error',
        () => document.querySelectorAll('#messages li.error').length === 0);
      assert.equal(await page.evaluate(() => window.dualarmPage.sceneText()), originalText);

      await page.locator('#redo').click();
      await waitUntil(page, 'redo to bring the error back', (obstacle) =>
        [...document.querySelectorAll('#messages li.error')].some(
          (li) => li.textContent.includes(obstacle)), name);
      assert.deepEqual((await pageScene(page)).obstacles[index].polygon, moved);
    });
});
