// The page's own code, as far as Node can see it: it parses, maps the workspace into the canvas,
// and keeps to what a strict Content-Security-Policy allows.

import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { test } from 'node:test';

import { fitView } from '../../web/draw.js';
import { readRepoFile } from './support.mjs';

const close = (a, b) => assert.ok(Math.abs(a - b) < 1e-9, `${a} != ${b}`);

for (const file of ['web/app.js', 'web/draw.js']) {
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
  for (const file of ['web/app.js', 'web/draw.js']) {
    assert.doesNotMatch(readRepoFile(file), /innerHTML|outerHTML|insertAdjacentHTML|document\.write|eval\(|new Function/, file);
  }
});
