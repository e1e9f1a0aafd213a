// Shared by the browser tests: the page's server on a free port, Debian's Chromium driven by
// playwright-core, every console and page error recorded per page, a screenshot of each test's
// last state in test-artifacts/browser/, and clean-up of all of it however a test ends.

import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { chromium } from 'playwright-core';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const wasmPath = path.resolve(
  repoRoot, process.env.DUALARM_WASM || path.join('build-wasm', 'wasm', 'dualarm.mjs'));
export const cliPath = path.resolve(
  repoRoot, process.env.DUALARM_CLI || path.join('build', 'native', 'dualarm'));
export const chromiumPath = process.env.DUALARM_CHROMIUM || '/usr/bin/chromium';
export const artifactsDir = path.join(repoRoot, 'test-artifacts', 'browser');

// Generous, but finite: a hung page fails its test, never the whole run.
export const timeouts = Object.freeze({
  server: 30_000,     // until serve.mjs prints its URL
  launch: 60_000,     // Chromium's start
  ready: 30_000,      // body[data-ready=true]: the module loaded and the first scene shown
  action: 15_000,     // one click, fill or wait of Playwright's
  plan: 60_000,       // one Planner 1 run on a bundled scene
  test: 120_000,      // a whole test
});

const chromiumArgs = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

/** The bundled scene files in the order the page lists them (sorted, as serve.mjs does). */
export function bundledSceneFiles() {
  return readdirSync(path.join(repoRoot, 'scenes'))
    .filter((n) => n.endsWith('.json') && n !== 'index.json').sort();
}

export function readRepoFile(relative) {
  return readFileSync(path.join(repoRoot, relative), 'utf8');
}

/** Runs the native CLI: {status, stdout, stderr}. */
export function runCli(args) {
  const result = spawnSync(cliPath, args, { cwd: repoRoot, encoding: 'utf8', timeout: 120_000,
    maxBuffer: 256 * 1024 * 1024 });
  if (result.error) throw result.error;
  return { status: result.status, stdout: result.stdout, stderr: result.stderr };
}

/**
 * Runs `body(api, input)` on the wasm module in a child Node and returns its JSON result. playwright-
 * core needs Node's global fetch, which Emscripten 3.1.6's loader cannot live with, so the module is
 * loaded in a process of its own started with --no-experimental-fetch, as the Node tests run it.
 * `body` is the source of a function; `input` goes through JSON.
 */
function inModule(body, input, what) {
  // Only the message on failure: the module's minified source would otherwise come with it.
  const script = `
    import { readFileSync } from 'node:fs';
    try {
      const { default: createDualarm } = await import(process.argv[1]);
      const api = await createDualarm();
      const input = JSON.parse(readFileSync(0, 'utf8'));
      process.stdout.write(JSON.stringify((${body})(api, input)));
    } catch (error) {
      process.stderr.write(String(error?.message ?? error).slice(0, 2000));
      process.exitCode = 1;
    }`;
  const result = spawnSync(process.execPath,
    ['--no-experimental-fetch', '--input-type=module', '-e', script, pathToFileURL(wasmPath).href],
    { cwd: repoRoot, input: JSON.stringify(input), encoding: 'utf8', timeout: 60_000,
      maxBuffer: 64 * 1024 * 1024 });
  if (result.error) throw result.error;
  assert.equal(result.status, 0, `${what} in Node failed: ${result.stderr.slice(-2000)}`);
  return JSON.parse(result.stdout);
}

/** The wasm module's planDigest of each plan text, computed in a child Node. */
export function planDigests(planTexts) {
  return inModule('(api, texts) => texts.map((t) => api.planDigest(t))', planTexts, 'planDigest');
}

/** The path checker's report (the module's checkPlan, parsed) on each plan text of one scene. */
export function checkPlans(sceneText, planTexts) {
  return inModule('(api, { scene, plans }) => plans.map((p) => JSON.parse(api.checkPlan(scene, p)))',
    { scene: sceneText, plans: planTexts }, 'checkPlan');
}

/** A file name from a test's name: letters, digits, '-', '_' and '.' kept, the rest '-'. */
export function artifactName(name) {
  return name.replace(/[^A-Za-z0-9._-]+/g, '-').replace(/^-+|-+$/g, '').slice(0, 150) || 'unnamed';
}

/** Starts `node web/serve.mjs --port 0 --wasm MODULE`; resolves to {url, process} once it listens. */
function startServer() {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath,
      [path.join(repoRoot, 'web', 'serve.mjs'), '--port', '0', '--wasm', wasmPath],
      { cwd: repoRoot, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const fail = (why) => {
      clearTimeout(timer);
      child.kill('SIGKILL');
      reject(new Error(`web/serve.mjs ${why}; stdout: ${out.trim()} stderr: ${err.trim()}`));
    };
    const timer = setTimeout(() => fail(`printed no URL in ${timeouts.server} ms`), timeouts.server);
    child.stdout.setEncoding('utf8');
    child.stderr.setEncoding('utf8');
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const match = /serving (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
      if (match) {
        clearTimeout(timer);
        resolve({ url: match[1], process: child });
      }
    });
    child.stderr.on('data', (chunk) => { err += chunk; });
    child.on('error', (error) => fail(`did not start: ${error.message}`));
    child.on('exit', (code, signal) => fail(`exited (code ${code}, signal ${signal})`));
  });
}

/**
 * One server and one Chromium for a test file. Call `start()` in a `before` hook and `stop()` in an
 * `after` hook; `test()` declares a test that gets fresh pages and is checked for errors.
 */
export class Session {
  url = '';
  #server = null;
  #context = null;
  #profile = '';
  #exitHandler = () => this.#server?.process.kill('SIGKILL');

  async start() {
    assert.ok(existsSync(wasmPath), `${wasmPath} is missing: build the wasm module first`);
    assert.ok(existsSync(chromiumPath), `${chromiumPath} is missing: install Debian's chromium`);
    process.on('exit', this.#exitHandler);
    this.#server = await startServer();
    this.url = this.#server.url;
    this.#profile = mkdtempSync(path.join(tmpdir(), 'dualarm-chromium-'));
    this.#context = await chromium.launchPersistentContext(this.#profile, {
      executablePath: chromiumPath,
      headless: true,
      args: chromiumArgs,
      timeout: timeouts.launch,
      viewport: { width: 1280, height: 900 },
    });
    this.#context.setDefaultTimeout(timeouts.action);
    this.#context.setDefaultNavigationTimeout(timeouts.ready);
    // The page may write the link to the clipboard; allow it, so that the path runs for real.
    await this.#context.grantPermissions(['clipboard-read', 'clipboard-write'],
      { origin: this.url.replace(/\/$/, '') });
    // The persistent context opens one blank tab of its own.
    for (const page of this.#context.pages()) await page.close();
  }

  /** Closes the browser, stops the server and removes the profile; safe to call more than once. */
  async stop() {
    const context = this.#context;
    this.#context = null;
    if (context) {
      let timer;
      await Promise.race([context.close().catch(() => {}),
        new Promise((resolve) => { timer = setTimeout(resolve, 15_000); })]);
      clearTimeout(timer);
    }
    const server = this.#server;
    this.#server = null;
    if (server && server.process.exitCode === null && server.process.signalCode === null) {
      const exited = new Promise((resolve) => server.process.once('exit', resolve));
      server.process.kill('SIGTERM');
      const timer = setTimeout(() => server.process.kill('SIGKILL'), 5_000);
      await exited;
      clearTimeout(timer);
    }
    process.off('exit', this.#exitHandler);
    if (this.#profile) rmSync(this.#profile, { recursive: true, force: true });
    this.#profile = '';
  }

  /**
   * Declares a node:test test. `body({open, shot})` opens pages with `open(fragment, options)`;
   * after it, every page must have logged no console error and thrown no page error except those
   * matching `options.allowErrors` (regexps). The last page opened is screenshot as
   * `<test name>.png` whatever the outcome, and every page is closed.
   */
  test(name, body, options = {}) {
    test(name, { timeout: options.timeout ?? timeouts.test }, async () => {
      const pages = [];
      const shot = async (page, state) => {
        mkdirSync(artifactsDir, { recursive: true });
        const file = path.join(artifactsDir,
          `${artifactName(state ? `${name} -- ${state}` : name)}.png`);
        await page.screenshot({ path: file, timeout: timeouts.action });
        return file;
      };
      const open = async (fragment = '', openOptions = {}) => {
        assert.ok(this.#context, 'the session has no browser (start() failed or was not called)');
        const page = await this.#context.newPage();
        const record = { page, errors: [], dialogs: [], allow: openOptions.allowErrors ?? [] };
        pages.push(record);
        page.on('console', (message) => {
          if (message.type() === 'error') {
            const where = message.location();
            record.errors.push(`console.error: ${message.text()} (${where.url}:${where.lineNumber})`);
          }
        });
        page.on('pageerror', (error) => record.errors.push(`page error: ${error.message}`));
        page.on('crash', () => record.errors.push('the page crashed'));
        page.on('dialog', (dialog) => {
          record.dialogs.push(`${dialog.type()}: ${dialog.message()}`);
          dialog.dismiss().catch(() => {});
        });
        page.dialogs = record.dialogs;
        await page.goto(new URL(fragment, this.url).href, { waitUntil: 'load' });
        if (openOptions.waitReady !== false) await waitReady(page);
        return page;
      };
      let failed = true;
      try {
        await body({ open, shot, url: this.url });
        failed = false;
      } finally {
        const last = pages.at(-1);
        if (last && !last.page.isClosed()) await shot(last.page).catch(() => {});
        const unexpected = pages.flatMap((r) => r.errors.filter(
          (e) => !r.allow.some((pattern) => pattern.test(e))));
        const dialogs = pages.flatMap((r) => r.dialogs);
        for (const r of pages) await r.page.close().catch(() => {});
        // A failure of the body is the one to report; these checks come after a passing body.
        if (!failed) {
          assert.deepEqual(unexpected, [], 'console or page errors');
          assert.deepEqual(dialogs, [], 'dialogs opened');
        }
      }
    });
  }
}

/** Waits for body[data-ready=true]; the message names the status line when it does not come. */
export async function waitReady(page, timeout = timeouts.ready) {
  try {
    await page.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout });
  } catch (error) {
    const status = await page.locator('#status').textContent({ timeout: 1_000 }).catch(() => '?');
    throw new Error(`the page was not ready within ${timeout} ms (status: ${status}): ${error.message}`);
  }
}

/** Waits until `predicate(arg)` is truthy in the page; the message says what was awaited. */
export async function waitUntil(page, what, predicate, arg, timeout = timeouts.action) {
  try {
    await page.waitForFunction(predicate, arg, { timeout, polling: 50 });
  } catch (error) {
    const state = await describeState(page).catch(() => '?');
    throw new Error(`${what}: not within ${timeout} ms (${state}): ${error.message.split('\n')[0]}`);
  }
}

/**
 * Clicks Copy link and returns the new link and the settings it carries, decoded in the page by
 * its own codec. The field is emptied first, so that a link already there is not taken for it.
 */
export async function copiedLink(page) {
  await page.locator('#link-output').evaluate((field) => { field.value = ''; });
  await page.locator('#copy-link').click();
  await waitUntil(page, 'the link in link-output',
    () => document.getElementById('link-output').value.includes('#scene='));
  const link = await page.locator('#link-output').inputValue();
  const settingsText = await page.evaluate(async (href) => {
    const { decodeLink } = await import('./link.js');
    return (await decodeLink(new URL(href).hash)).settingsText;
  }, link);
  return { link, settings: JSON.parse(settingsText) };
}

/** The plan state, outcome and status line, for failure messages. */
export async function describeState(page) {
  return page.evaluate(() => {
    const text = (id) => document.getElementById(id)?.textContent ?? '(missing)';
    return `plan-state=${document.body.dataset.planState} outcome="${text('outcome')}" ` +
      `status="${text('status')}" outcome-message="${text('outcome-message')}"`;
  });
}

export async function text(page, id) {
  return (await page.locator(`#${id}`).textContent()) ?? '';
}

/** Sets a text input and fires change, as a person typing and leaving the field would. */
export async function setInput(page, id, value) {
  const input = page.locator(`#${id}`);
  await input.fill(String(value));
  await input.dispatchEvent('change');
}

/**
 * The canvas's pixels, read through a copy (so it works whatever context draws it): {width,
 * height, data (number[] of RGBA)} downsampled to at most 200 x 200 cells.
 */
export async function canvasPixels(page, id = 'view') {
  return page.evaluate((canvasId) => {
    const canvas = document.getElementById(canvasId);
    if (!canvas) throw new Error(`no #${canvasId}`);
    const width = Math.min(200, canvas.width);
    const height = Math.min(200, canvas.height);
    if (width === 0 || height === 0) return { width, height, data: [] };
    const copy = document.createElement('canvas');
    copy.width = width;
    copy.height = height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0, width, height);
    return { width, height, data: Array.from(context.getImageData(0, 0, width, height).data) };
  }, id);
}

/** How many pixels are not the most common colour, and how many colours there are. */
export function pixelStats(pixels) {
  const counts = new Map();
  for (let i = 0; i < pixels.data.length; i += 4) {
    const key = pixels.data.slice(i, i + 4).join(',');
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const total = pixels.data.length / 4;
  const most = Math.max(0, ...counts.values());
  return { total, colours: counts.size, notBackground: total - most };
}

/** How many pixels differ between two reads of the same canvas. */
export function pixelsChanged(a, b) {
  assert.equal(a.data.length, b.data.length, 'the canvas changed size');
  let changed = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] ||
        a.data[i + 2] !== b.data[i + 2] || a.data[i + 3] !== b.data[i + 3]) ++changed;
  }
  return changed;
}

/** Drags with the mouse from workspace point `from` to `to` (metres), through the page's hook. */
export async function dragWorld(page, from, to, steps = 12) {
  const a = await page.evaluate(([x, y]) => window.dualarmPage.worldToClient(x, y), from);
  const b = await page.evaluate(([x, y]) => window.dualarmPage.worldToClient(x, y), to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps });
  await page.mouse.up();
}

/** Selects a bundled scene and waits until the page shows it. */
export async function showScene(page, file) {
  await page.locator('#scene-select').selectOption(file);
  const name = file.replace(/\.json$/, '');
  await waitUntil(page, `the page to show ${file}`, (expected) => {
    try {
      return JSON.parse(window.dualarmPage.sceneText()).name === expected;
    } catch {
      return false;
    }
  }, name);
}

/** The page's current scene, parsed. */
export async function pageScene(page) {
  return JSON.parse(await page.evaluate(() => window.dualarmPage.sceneText()));
}

/** Joint positions of an arm at configuration q (the first angle absolute, the rest relative). */
export function armPoints(arm, q) {
  const points = [arm.base];
  let angle = 0;
  let [x, y] = arm.base;
  arm.links.forEach((length, i) => {
    angle += q[i];
    x += length * Math.cos(angle);
    y += length * Math.sin(angle);
    points.push([x, y]);
  });
  return points;
}

function distanceToSegment(p, a, b) {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const length2 = dx * dx + dy * dy;
  const t = length2 === 0 ? 0 :
    Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

function insidePolygon(p, polygon) {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [a, b] = [polygon[i], polygon[j]];
    if ((a[1] > p[1]) !== (b[1] > p[1]) &&
        p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) inside = !inside;
  }
  return inside;
}

/**
 * A point inside obstacle `index` of `scene` that is as far as possible from everything else a
 * press could grab (arms, bases, the bar at start and goal, the polygon's own vertices and edges),
 * so that pressing there takes hold of the obstacle's body.
 */
export function grabPoint(scene, index) {
  const polygon = scene.obstacles[index].polygon;
  const others = [];  // segments (a point is a segment from itself to itself)
  for (const pose of ['start', 'goal']) {
    const [x, y, theta] = scene[pose].object;
    const half = scene.object.length / 2;
    const d = [half * Math.cos(theta), half * Math.sin(theta)];
    others.push([[x - d[0], y - d[1]], [x + d[0], y + d[1]]]);
    scene.arms.forEach((arm, i) => {
      const points = armPoints(arm, scene[pose].arms[i]);
      for (let k = 1; k < points.length; ++k) others.push([points[k - 1], points[k]]);
    });
  }
  polygon.forEach((v, i) => others.push([v, polygon[(i + 1) % polygon.length]]));
  scene.obstacles.forEach((o, j) => {
    if (j !== index) o.polygon.forEach((v, i) => others.push([v, o.polygon[(i + 1) % o.polygon.length]]));
  });
  const xs = polygon.map((p) => p[0]);
  const ys = polygon.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  let best = null;
  for (let i = 1; i < 40; ++i) {
    for (let j = 1; j < 40; ++j) {
      const p = [x0 + ((x1 - x0) * i) / 40, y0 + ((y1 - y0) * j) / 40];
      if (!insidePolygon(p, polygon)) continue;
      const clearance = Math.min(...others.map(([a, b]) => distanceToSegment(p, a, b)));
      if (!best || clearance > best.clearance) best = { point: p, clearance };
    }
  }
  assert.ok(best, `obstacle ${index} has no interior point on a 40 x 40 raster`);
  return best;
}
