// The page's own code, as far as Node can see it: every module parses, the view maps the workspace
// into the canvas, and the page keeps to what a strict Content-Security-Policy allows.

import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { test } from 'node:test';

import { readdirSync } from 'node:fs';
import path from 'node:path';

import { fitView } from '../../web/draw.js';
import { readRepoFile, repoRoot } from './support.mjs';

const close = (a, b) => assert.ok(Math.abs(a - b) < 1e-9, `${a} != ${b}`);

// Every module of the page and its worker (serve.mjs is Node's, not the page's).
const pageModules = readdirSync(path.join(repoRoot, 'web'))
  .filter((name) => name.endsWith('.js'))
  .sort()
  .map((name) => `web/${name}`);

test('the page\'s modules are all checked here', () => {
  for (const file of ['web/app.js', 'web/draw.js', 'web/editor.js', 'web/history.js',
    'web/panel.js', 'web/planner.js', 'web/player.js', 'web/stats.js', 'web/timeline.js',
    'web/worker.js']) {
    assert.ok(pageModules.includes(file), file);
  }
});

for (const file of pageModules) {
  test(`${file} is a syntactically valid ES module`, () => {
    const r = spawnSync(process.execPath, ['--input-type=module', '--check'], {
      input: readRepoFile(file), encoding: 'utf8',
    });
    assert.equal(r.status, 0, r.stderr);
  });
}

test('the view fits the workspace in the canvas with y up and equal scales', () => {
  const view = fitView({ min: [0, 0], max: [10, 5] }, 800, 600);
  const [left, top] = view.toCanvas([0, 5]);
  const [right, bottom] = view.toCanvas([10, 0]);
  close(right - left, 10 * view.scale);
  close(bottom - top, 5 * view.scale);
  assert.ok(left >= 0 && right <= 800 && top >= 0 && bottom <= 600);
  close(left, 800 - right);  // centred across
  close(top, 600 - bottom);  // and down
  assert.ok(Math.min(left, top) > 0, 'a margin is kept');
});

test('the view maps canvas points back to the same world points', () => {
  const view = fitView({ min: [-3, 2], max: [4, 9] }, 500, 700);
  for (const p of [[-3, 2], [4, 9], [0.5, 5.25]]) {
    const [x, y] = view.toWorld(view.toCanvas(p));
    close(x, p[0]);
    close(y, p[1]);
  }
});

test('the page has no inline script, inline style or inline handler', () => {
  const html = readRepoFile('web/index.html');
  for (const tag of html.match(/<script\b[^>]*>/g) ?? []) assert.match(tag, /\bsrc=/, tag);
  assert.doesNotMatch(html, /<style\b/);
  assert.doesNotMatch(html, /\son[a-z]+=/i);
  assert.doesNotMatch(html, /\sstyle=/i);
});

test('the page\'s scripts never write HTML from data', () => {
  for (const file of pageModules) {
    assert.doesNotMatch(readRepoFile(file), /innerHTML|outerHTML|insertAdjacentHTML|document\.write|eval\(|new Function/, file);
  }
});

test('the page sets no inline style or handler from its scripts either', () => {
  for (const file of pageModules) {
    const source = readRepoFile(file);
    assert.doesNotMatch(source, /setAttribute\(\s*['"](style|on[a-z]+)['"]/i, file);
    assert.doesNotMatch(source, /\.on(click|load|error|input|change|keydown|message)\s*=/, file);
  }
});

test('the page has every element of its contract, once', () => {
  const html = readRepoFile('web/index.html');
  const ids = [...html.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]);
  for (const id of ['scene-select', 'new-scene', 'open-file', 'save-file', 'view', 'status',
    'messages', 'undo', 'redo', 'help', 'help-overlay', 'add-rect', 'add-polygon',
    'delete-obstacle', 'planner-select', 'grid-input', 'time-limit-input', 'seed-input',
    'plan-button', 'cancel-button', 'progress', 'progress-phase', 'elapsed', 'outcome',
    'outcome-message', 'play-button', 'speed-select', 'scrub', 'prev-event', 'next-event',
    'timeline', 'show-trace', 'download-svg', 'download-plan', 'copy-link', 'link-output',
    'planner-note', 'grid-field', 'planner2-settings', 'cgrasp-cells-input', 'cgrasp-step-degrees',
    'max-jump-points-input', 'closeness-increments-input', 'successor-order-select', 'plan-stats',
    'planner3-settings', 'escape-attempts-input', 'walk-probability-input',
    'download-trajectory-json', 'download-trajectory-csv', 'download-trajectory-svg',
    'trajectory-panel', 'trajectory-summary', 'trajectory-message', 'trajectory-plot']) {
    assert.equal(ids.filter((x) => x === id).length, 1, id);
  }
  assert.match(html, /<body data-plan-state="idle">/);
  assert.match(html, /<div id="help-overlay"[^>]*\shidden>/);
  for (const speed of ['0.25', '0.5', '1', '2', '4']) assert.match(html, new RegExp(`<option value="${speed}"`));
});
