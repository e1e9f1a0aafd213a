// The built module loads under Node, names its version, and turns every failure into a JS Error.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadModule, needsCli, readRepoFile, runCli, thrownBy } from './support.mjs';

const api = await loadModule();

test('the module exposes the five api functions', () => {
  for (const name of ['validateScene', 'describeScene', 'checkPlan', 'renderSvg', 'version']) {
    assert.equal(typeof api[name], 'function', name);
  }
});

test('the version names the core and a semantic version', () => {
  assert.match(api.version(), /^dualarm \d+\.\d+\.\d+$/);
});

test('the version is the CLI\'s', { skip: needsCli }, () => {
  const cli = runCli(['--version']);
  assert.equal(cli.status, 0, cli.stderr);
  assert.equal(cli.stdout.trim(), api.version());
});

test('a C++ error reaches JavaScript as an Error with its message', () => {
  const error = thrownBy(() => api.describeScene('{'));
  assert.ok(error instanceof Error);
  assert.notEqual(error.message, '');
  assert.doesNotMatch(error.message, /^\d+$/, 'a raw exception pointer, not a message');
});

test('a JavaScript argument of the wrong type is an Error, not a crash', () => {
  assert.ok(thrownBy(() => api.validateScene(42)) instanceof Error);
  assert.ok(thrownBy(() => api.checkPlan('{}')) instanceof Error);
  assert.ok(thrownBy(() => api.renderSvg(null, '')) instanceof Error);
  // and the module still works afterwards
  assert.equal(JSON.parse(api.validateScene(readRepoFile('scenes/figure-1.json'))).valid, true);
});

test('repeated bad input does not grow the wasm memory', () => {
  // Each call passes 1 MiB of text; an error path that leaked its arguments would need 300 MiB.
  const text = `{"format": "dualarm-scene/1", "description": "${'x'.repeat(1 << 20)}"}`;
  for (let i = 0; i < 20; ++i) thrownBy(() => api.describeScene(text));
  const before = api.HEAP8.length;
  for (let i = 0; i < 300; ++i) {
    thrownBy(() => api.describeScene(text));
    thrownBy(() => api.checkPlan(text, text));
  }
  assert.equal(api.HEAP8.length, before);
});
