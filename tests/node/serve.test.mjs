// The page's static server: routes, content types, the scene listing, and no way out of its folders.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { request } from 'node:http';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, describe, test } from 'node:test';

import { createDualarmServer, safeSegments, sceneIndex } from '../../web/serve.mjs';
import { bundledScenes } from './support.mjs';

// Raw requests: fetch() would normalise '..' away before sending.
function get(port, rawPath, method = 'GET') {
  return new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port, path: rawPath, method }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({
        status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks).toString('utf8'),
      }));
    });
    req.on('error', reject);
    req.end();
  });
}

describe('the static server', () => {
  let server;
  let port;
  let dir;

  before(async () => {
    dir = mkdtempSync(path.join(tmpdir(), 'dualarm-serve-'));
    const wasmPath = path.join(dir, 'dualarm.mjs');
    writeFileSync(wasmPath, 'export default function createDualarm() {}\n');
    server = createDualarmServer({ wasmPath });
    await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
    port = server.address().port;
  });

  after(() => {
    server.closeAllConnections();
    server.close();
    rmSync(dir, { recursive: true, force: true });
  });

  test('serves the page at / as HTML', async () => {
    const r = await get(port, '/');
    assert.equal(r.status, 200);
    assert.match(r.headers['content-type'], /^text\/html/);
    assert.match(r.body, /<script type="module" src="app.js">/);
  });

  test('serves the page\'s modules and style with their types', async () => {
    for (const module of ['/app.js', '/draw.js', '/worker.js', '/timeline.js']) {
      assert.match((await get(port, module)).headers['content-type'], /^text\/javascript/, module);
    }
    assert.match((await get(port, '/style.css')).headers['content-type'], /^text\/css/);
  });

  test('serves the wasm module as JavaScript from the given path', async () => {
    const r = await get(port, '/wasm/dualarm.mjs');
    assert.equal(r.status, 200);
    assert.match(r.headers['content-type'], /^text\/javascript/);
    assert.match(r.body, /createDualarm/);
  });

  test('lists every bundled scene in /scenes/index.json', async () => {
    const r = await get(port, '/scenes/index.json');
    assert.equal(r.status, 200);
    assert.match(r.headers['content-type'], /^application\/json/);
    const files = JSON.parse(r.body).scenes.map((s) => `scenes/${s.file}`);
    assert.deepEqual(files, bundledScenes().map((s) => s.file));
    for (const s of JSON.parse(r.body).scenes) assert.equal(typeof s.name, 'string');
  });

  test('serves a bundled scene as JSON', async () => {
    const [first] = bundledScenes();
    const r = await get(port, `/${first.file}`);
    assert.equal(r.status, 200);
    assert.match(r.headers['content-type'], /^application\/json/);
    assert.equal(r.body, first.text);
  });

  test('sends a Content-Security-Policy without unsafe-eval or inline scripts', async () => {
    const csp = (await get(port, '/')).headers['content-security-policy'];
    assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
    assert.doesNotMatch(csp, /unsafe-inline|'unsafe-eval'/);
  });

  test('makes the page cross-origin isolated, so that it may share a cancel flag with its worker', async () => {
    for (const p of ['/', '/worker.js', '/wasm/dualarm.mjs', '/scenes/index.json', '/nothing-here.js']) {
      const { headers } = await get(port, p);
      assert.equal(headers['cross-origin-opener-policy'], 'same-origin', p);
      assert.equal(headers['cross-origin-embedder-policy'], 'require-corp', p);
      assert.equal(headers['cross-origin-resource-policy'], 'same-origin', p);
    }
  });

  for (const raw of [
    '/../CMakeLists.txt',
    '/%2e%2e/CMakeLists.txt',
    '/%2E%2E%2FCMakeLists.txt',
    '/scenes/..%2fCMakeLists.txt',
    '/scenes/%2e%2e/scripts/test.sh',
    '/wasm/..%2f..%2fCMakeLists.txt',
    '/..%5cCMakeLists.txt',
    '/a%00b',
    '/%E0%A4%A',
  ]) {
    test(`rejects ${raw} with 400`, async () => {
      const r = await get(port, raw);
      assert.equal(r.status, 400);
      assert.doesNotMatch(r.body, /cmake_minimum_required|add_subdirectory/);
    });
  }

  test('answers 404 for a missing file and for other files of the build', async () => {
    assert.equal((await get(port, '/nothing-here.js')).status, 404);
    assert.equal((await get(port, '/wasm/other.js')).status, 404);
    assert.equal((await get(port, '/scenes/missing.json')).status, 404);
    assert.equal((await get(port, '/scenes/')).status, 404);
  });

  test('answers HEAD without a body and refuses other methods', async () => {
    const head = await get(port, '/', 'HEAD');
    assert.equal(head.status, 200);
    assert.equal(head.body, '');
    const post = await get(port, '/', 'POST');
    assert.equal(post.status, 405);
    assert.equal(post.headers.allow, 'GET, HEAD');
  });
});

describe('the scene listing', () => {
  test('lists a folder\'s scenes by file, with the name inside or the file\'s stem', async () => {
    const dir = mkdtempSync(path.join(tmpdir(), 'dualarm-scenes-'));
    try {
      writeFileSync(path.join(dir, 'b.json'), '{"name": "named", "description": "d"}');
      writeFileSync(path.join(dir, 'a.json'), 'not JSON');
      writeFileSync(path.join(dir, 'notes.txt'), 'ignored');
      assert.deepEqual(await sceneIndex(dir), {
        scenes: [
          { file: 'a.json', name: 'a', description: '' },
          { file: 'b.json', name: 'named', description: 'd' },
        ],
      });
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  test('is empty for a missing folder', async () => {
    assert.deepEqual(await sceneIndex(path.join(tmpdir(), 'dualarm-no-such-folder')), { scenes: [] });
  });
});

describe('request path splitting', () => {
  test('decodes segments and drops empty ones', () => {
    assert.deepEqual(safeSegments('/scenes//figure%201.json'), ['scenes', 'figure 1.json']);
    assert.deepEqual(safeSegments('/'), []);
  });

  test('refuses a parent segment however it is spelt', () => {
    for (const p of ['/..', '/a/../b', '/%2e%2e', '/a/%2E%2E/b', '/a%2f..%2fb']) {
      assert.equal(safeSegments(p), null, p);
    }
  });
});
