// Share links in the page: a copied link opened in a new page restores the identical scene and
// settings; a broken or hostile link shows an error, opens the default scene, and nothing from it
// reaches the page as HTML.
//
// The hostile payloads are built here with Node's zlib, independently of web/link.js, from the
// format: base64url(raw DEFLATE("dualarm-link/1\n" settings "\n" scene)) (docs/link-format.md).

import assert from 'node:assert/strict';
import { deflateRawSync } from 'node:zlib';
import { after, before, describe } from 'node:test';

import {
  dragWorld, grabPoint, pageScene, readRepoFile, Session, setInput, showScene, text, timeouts,
  waitUntil,
} from './harness.mjs';

const header = 'dualarm-link/1';
const markup = '<img src=x onerror=alert(1)>';

const base64url = (bytes) => Buffer.from(bytes).toString('base64url');
const payloadOf = (textOrBytes) => base64url(deflateRawSync(textOrBytes, { level: 9 }));
const framed = (settings, scene) => payloadOf(`${header}\n${settings}\n${scene}`);

/** Bytes from a fixed linear congruential sequence: the same "random" payload every run. */
function pseudoRandomBytes(count, seed) {
  const bytes = new Uint8Array(count);
  let x = seed >>> 0;
  for (let i = 0; i < count; ++i) {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    bytes[i] = x >>> 24;
  }
  return bytes;
}

const figure2 = JSON.parse(readRepoFile('scenes/figure-2.json'));
const settingsText = JSON.stringify({ planner: 1, grid: [64, 64, 60], time_limit_s: 30, seed: 3 });

/** figure-2 with its first obstacle named `name` and moved over the bar's start pose. */
function collidingScene(name) {
  const scene = structuredClone(figure2);
  const [x, y] = scene.start.object;
  scene.obstacles[0] = { name, polygon: [[x - 0.3, y - 0.3], [x + 0.3, y - 0.3], [x + 0.3, y + 0.3],
    [x - 0.3, y + 0.3]] };
  return JSON.stringify(scene, null, 2);
}

// Each: the fragment after '#', and what the error must say (the decoder's or the reader's words).
const hostile = [
  { what: 'a payload that is not base64url', fragment: 'scene=this*is!not$base64url',
    says: /not base64url/ },
  { what: 'random bytes', fragment: `scene=${base64url(pseudoRandomBytes(300, 12345))}`,
    says: /not raw DEFLATE|not UTF-8|does not start with|line break/ },
  { what: 'a deflate bomb (32 MiB of spaces)',
    fragment: `scene=${framed('{}', `{${' '.repeat(32 * 1024 * 1024)}}`)}`,
    says: /inflates to more than 1048576 bytes/ },
  { what: 'a fragment 200 KB long', fragment: `scene=${'A'.repeat(200 * 1024)}`,
    says: /longer than 65536 characters/ },
  { what: 'a payload with the wrong header',
    fragment: `scene=${payloadOf(`dualarm-link/9\n${settingsText}\n${JSON.stringify(figure2)}`)}`,
    says: /does not start with 'dualarm-link\/1'/ },
  { what: 'a payload that is not UTF-8',
    fragment: `scene=${payloadOf(Buffer.concat([Buffer.from(`${header}\n{}\n{"name": "`),
      Buffer.from([0xff, 0xfe, 0x80]), Buffer.from('"}')]))}`,
    says: /not UTF-8/ },
  { what: 'a valid payload whose scene is invalid',
    fragment: `scene=${framed(settingsText, JSON.stringify({
      ...figure2, arms: [{ ...figure2.arms[0], links: [-1, 4.339] }, figure2.arms[1]] }))}`,
    says: /link length must be > 0 \(got -1\)/ },
  { what: 'a valid payload whose settings are invalid',
    fragment: `scene=${framed(JSON.stringify({ planner: 1, grid: [4, 4, 4] }),
      JSON.stringify(figure2))}`,
    says: /grid\[2\]: must be from 8 to 720 \(got 4\)/ },
  { what: 'an empty payload', fragment: 'scene=', says: /empty/ },
  { what: `a scene whose obstacle, named ${markup}, collides with the bar`,
    fragment: `scene=${framed(settingsText, collidingScene(markup))}`,
    says: new RegExp(`bar and obstacle '${markup.replace(/[()]/g, '\\$&')}'`) },
];

/** No <img>, <script>, <iframe> or other element made from the link's text, and no handler ran. */
async function assertNoInjectedMarkup(page) {
  const found = await page.evaluate(() => ({
    images: document.querySelectorAll('img').length,
    handlers: [...document.querySelectorAll('*')].filter(
      (e) => [...e.attributes].some((a) => /^on/i.test(a.name))).map((e) => e.tagName),
  }));
  assert.deepEqual(found, { images: 0, handlers: [] });
  assert.deepEqual(page.dialogs, [], 'a dialog opened');
}

describe('share links', () => {
  const session = new Session();
  before(() => session.start(), { timeout: timeouts.launch + timeouts.server });
  after(() => session.stop());

  // What a page without a fragment shows, read once by the first test that needs it.
  let defaults = null;
  const stateOf = (page) => page.evaluate(() => ({
    scene: window.dualarmPage.sceneText(),
    settings: window.dualarmPage.settings(),
    selected: document.getElementById('scene-select').value,
  }));
  const readDefaults = async (open) => {
    defaults ??= await stateOf(await open());
    return defaults;
  };

  session.test('a page without a fragment opens the first bundled scene', async ({ open }) => {
    const page = await open();
    defaults ??= await stateOf(page);
    assert.equal(defaults.selected, 'figure-1.json');
    assert.equal(JSON.parse(defaults.scene).name, 'figure-1');
    assert.equal(await page.locator('#status').evaluate((e) => e.classList.contains('error')), false);
  });

  session.test('a copied link opened in a new page restores the identical scene and settings',
    async ({ open, shot, url }) => {
      const page = await open();
      await showScene(page, 'figure-3.json');
      await setInput(page, 'seed-input', '42');
      await setInput(page, 'grid-input', '96x80x72');
      // A small drag of the first obstacle that keeps the scene valid.
      const scene = await pageScene(page);
      const grab = grabPoint(scene, 0);
      let edited = false;
      for (const [dx, dy] of [[0.25, 0], [-0.25, 0], [0, 0.25], [0, -0.25]]) {
        await dragWorld(page, grab.point, [grab.point[0] + dx, grab.point[1] + dy]);
        const valid = await page.locator('#messages li.error').count() === 0;
        const changed = JSON.stringify((await pageScene(page)).obstacles[0].polygon) !==
          JSON.stringify(scene.obstacles[0].polygon);
        if (valid && changed) {
          edited = true;
          break;
        }
        if (changed) await page.locator('#undo').click();
      }
      assert.ok(edited, 'no small drag of the first obstacle kept figure-3 valid');
      const sceneText = await page.evaluate(() => window.dualarmPage.sceneText());
      const settings = await page.evaluate(() => window.dualarmPage.settings());
      assert.equal(settings.seed, 42);
      assert.deepEqual(settings.grid, [96, 80, 72]);
      assert.notEqual(sceneText, readRepoFile('scenes/figure-3.json'));

      await page.locator('#copy-link').click();
      await waitUntil(page, 'the link in link-output',
        () => document.getElementById('link-output').value.includes('#scene='));
      const link = await page.locator('#link-output').inputValue();
      assert.ok(link.startsWith(url), `${link.slice(0, 80)}... does not start with ${url}`);
      assert.match(link, /#scene=[A-Za-z0-9_-]+$/);
      const clipboard = await page.evaluate(() => navigator.clipboard.readText());
      assert.equal(clipboard, link, 'the clipboard holds the link');
      await shot(page, 'copied');

      const restored = await open(link);
      assert.equal(await restored.evaluate(() => window.dualarmPage.sceneText()), sceneText);
      assert.deepEqual(await restored.evaluate(() => window.dualarmPage.settings()), settings);
      assert.equal(await restored.locator('#status').evaluate((e) => e.classList.contains('error')),
        false, await text(restored, 'status'));
    });

  for (const h of hostile) {
    session.test(`a link with ${h.what} shows the error and opens the default scene`,
      async ({ open }) => {
        const defaults = await readDefaults(open);
        const page = await open(`#${h.fragment}`);
        const status = page.locator('#status');
        assert.equal(await status.evaluate((e) => e.classList.contains('error')), true,
          `status "${await status.textContent()}" is not an error`);
        const shown = `${await text(page, 'status')}\n${await text(page, 'messages')}`;
        assert.match(shown, h.says);
        assert.equal(await page.evaluate(() => window.dualarmPage.sceneText()), defaults.scene);
        assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()), defaults.settings);
        assert.equal(await page.locator('#scene-select').inputValue(), defaults.selected);
        await assertNoInjectedMarkup(page);
      });
  }

  session.test(`a valid scene whose names are ${markup} opens with them as text`,
    async ({ open }) => {
      const scene = structuredClone(figure2);
      scene.name = markup;
      scene.description = `${markup}<script>alert(2)</script>`;
      scene.obstacles[0].name = markup;
      scene.arms[0].name = markup;
      const sceneText = JSON.stringify(scene, null, 2);
      const page = await open(`#scene=${framed(settingsText, sceneText)}`);
      assert.equal(await page.locator('#status').evaluate((e) => e.classList.contains('error')),
        false, await text(page, 'status'));
      assert.equal(await page.evaluate(() => window.dualarmPage.sceneText()), sceneText);
      assert.deepEqual(await page.evaluate(() => window.dualarmPage.settings()),
        JSON.parse(settingsText));
      await assertNoInjectedMarkup(page);
      assert.equal(await page.locator('script:not([src])').count(), 0, 'an inline script appeared');
    });
});
