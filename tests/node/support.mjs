// Shared by the Node tests: the built module, the native CLI to compare with, and the repo's files.

import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

export const wasmPath = path.resolve(
  repoRoot, process.env.DUALARM_WASM || path.join('build-wasm', 'wasm', 'dualarm.mjs'));

/** The native CLI's path, or '' when DUALARM_CLI is not set (the comparisons are then skipped). */
export const cliPath = process.env.DUALARM_CLI ? path.resolve(repoRoot, process.env.DUALARM_CLI) : '';
export const needsCli = cliPath ? false : 'DUALARM_CLI is not set';

let modulePromise = null;

/** A new instance of the wasm module, apart from the one loadModule gives. */
export function freshModule() {
  return import(pathToFileURL(wasmPath).href).then((m) => m.default());
}

/** The wasm module, instantiated once per test file. */
export function loadModule() {
  if (!modulePromise) {
    modulePromise = import(pathToFileURL(wasmPath).href).then((m) => m.default());
  }
  return modulePromise;
}

export function readRepoFile(relative) {
  return readFileSync(path.join(repoRoot, relative), 'utf8');
}

/** Every bundled scene: [{file: 'scenes/x.json', text}], sorted. */
export function bundledScenes() {
  return readdirSync(path.join(repoRoot, 'scenes'))
    .filter((name) => name.endsWith('.json'))
    .sort()
    .map((name) => ({ file: `scenes/${name}`, text: readRepoFile(`scenes/${name}`) }));
}

/** Runs the native CLI; returns {status, stdout, stderr} as text. */
export function runCli(args) {
  const result = spawnSync(cliPath, args, {
    cwd: repoRoot,
    encoding: 'utf8',
    maxBuffer: 256 * 1024 * 1024,
  });
  if (result.error) throw result.error;
  return { status: result.status, stdout: result.stdout, stderr: result.stderr };
}

/** Calls `use(paths)` with each text written to a temporary file; removes them afterwards. */
export function withTempFiles(texts, use) {
  const dir = mkdtempSync(path.join(tmpdir(), 'dualarm-node-'));
  try {
    const paths = texts.map((text, i) => {
      const file = path.join(dir, `doc${i}.json`);
      writeFileSync(file, text);
      return file;
    });
    return use(paths);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The Error thrown by `f`, failing when it returns instead. */
export function thrownBy(f) {
  try {
    f();
  } catch (error) {
    return error;
  }
  throw new Error('expected a throw, got a return');
}
