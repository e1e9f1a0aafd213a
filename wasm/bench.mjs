// The wasm module's benchmark under Node: the table `dualarm bench` prints natively, for the same
// scenes and options, so that the two can be set side by side (docs/benchmarks.md).
//
//   node --no-experimental-fetch wasm/bench.mjs [--runs N] [--scene FILE ...] [--planner N]
//                                               [--module build-wasm/wasm/dualarm.mjs]

import { readdirSync, readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const usage = 'usage: node --no-experimental-fetch wasm/bench.mjs [--runs N] [--scene FILE ...] ' +
  '[--planner N] [--module PATH]';

function fail(message) {
  process.stderr.write(`${message}\n${usage}\n`);
  process.exit(2);
}

let args;
try {
  ({ values: args } = parseArgs({
    options: {
      runs: { type: 'string', default: '10' },
      scene: { type: 'string', multiple: true, default: [] },
      planner: { type: 'string', default: '1' },
      module: {
        type: 'string',
        default: process.env.DUALARM_WASM || path.join('build-wasm', 'wasm', 'dualarm.mjs'),
      },
      help: { type: 'boolean', default: false },
    },
  }));
} catch (error) {
  fail(error.message);
}
if (args.help) {
  process.stdout.write(`${usage}\n`);
  process.exit(0);
}
const runs = Number(args.runs);
if (!Number.isInteger(runs) || runs < 1 || runs > 100000) {
  fail(`--runs: must be 1 to 100000 (got ${args.runs})`);
}
const planner = Number(args.planner);
if (!Number.isInteger(planner)) fail(`--planner: must be an integer (got ${args.planner})`);

function bundledScenes() {
  const folder = path.join(repoRoot, 'scenes');
  return readdirSync(folder).filter((name) => name.endsWith('.json')).sort()
    .map((name) => path.join(folder, name));
}

const files = args.scene.length > 0 ? args.scene : bundledScenes();
const modulePath = path.resolve(repoRoot, args.module);
const api = await import(pathToFileURL(modulePath).href).then((m) => m.default());

const isTimingStat = (key) => key.endsWith('_ms');

/** Median (mean of the middle two for an even count), min and max. */
function spreadOf(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const n = sorted.length;
  const median = n % 2 === 1 ? sorted[(n - 1) / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return { median, min: sorted[0], max: sorted[n - 1] };
}

/** "time_ms" first, then the phases in alphabetical order, as the native table. */
function timingKeys(results) {
  const phases = new Set();
  let total = false;
  for (const r of results) {
    for (const key of Object.keys(r.stats)) {
      if (key === 'time_ms') total = true;
      else if (isTimingStat(key)) phases.add(key);
    }
  }
  return [...(total ? ['time_ms'] : []), ...[...phases].sort()];
}

const padded = (text, width, right = false) => (right ? text.padStart(width) : text.padEnd(width));
const ms = (x) => x.toFixed(3);

function statusOf(results) {
  return results.every((r) => r.status === results[0].status) ? results[0].status : 'mixed';
}

function regraspsOf(results) {
  const n = results[0].stats.regrasps;
  return n === undefined ? '-' : n.toFixed(0);
}

function benchTable(scenes) {
  let sceneWidth = 5;
  let statusWidth = 6;
  let statWidth = 4;
  for (const s of scenes) {
    sceneWidth = Math.max(sceneWidth, s.scene.length);
    if (s.skipped) continue;
    statusWidth = Math.max(statusWidth, statusOf(s.runs).length);
    for (const key of timingKeys(s.runs)) statWidth = Math.max(statWidth, key.length);
  }
  const numberWidth = 10;
  const regraspsWidth = 8;
  let out = `${padded('scene', sceneWidth)}  ${padded('status', statusWidth)}  ` +
    `${padded('regrasps', regraspsWidth, true)}  ${padded('stat', statWidth)}  ` +
    `${padded('median', numberWidth, true)}  ${padded('min', numberWidth, true)}  ` +
    `${padded('max', numberWidth, true)}\n`;
  let notes = '';
  for (const s of scenes) {
    if (s.skipped) {
      out += `${padded(s.scene, sceneWidth)}  skipped: ${s.skipReason}\n`;
      continue;
    }
    const lead = `${padded(s.scene, sceneWidth)}  ${padded(statusOf(s.runs), statusWidth)}  ` +
      `${padded(regraspsOf(s.runs), regraspsWidth, true)}  `;
    const blank = ' '.repeat(lead.length);
    const keys = timingKeys(s.runs);
    if (keys.length === 0) out += `${lead}(no timing stats)\n`;
    keys.forEach((key, k) => {
      const t = spreadOf(s.runs.map((r) => r.stats[key]).filter((x) => x !== undefined));
      out += `${k === 0 ? lead : blank}${padded(key, statWidth)}  ` +
        `${padded(ms(t.median), numberWidth, true)}  ${padded(ms(t.min), numberWidth, true)}  ` +
        `${padded(ms(t.max), numberWidth, true)}\n`;
    });
    const digests = new Set(s.runs.map((r) => r.digest));
    if (digests.size > 1) {
      notes += `note: the ${s.runs.length} runs of ${s.scene} gave ${digests.size} different plans\n`;
    }
  }
  return out + notes;
}

const info = JSON.parse(api.buildInfo());
const cpus = os.cpus();
const cpu = cpus.length > 0 ? cpus[0].model.trim() : 'unknown CPU';
process.stdout.write(
  `dualarm bench (wasm): planner ${planner}, ${runs} ${runs === 1 ? 'run' : 'runs'} per scene, ` +
  'default options, times in ms\n' +
  `machine: ${cpu}, ${cpus.length} ${cpus.length === 1 ? 'core' : 'cores'}; ` +
  `build: ${info.build_type}, ${info.compiler}, ${info.target} under Node ${process.version}\n\n`);

const table = [];
for (const file of files) {
  let text;
  try {
    text = readFileSync(file, 'utf8');
  } catch (error) {
    fail(`cannot read '${file}': ${error.message}`);
  }
  const entry = { scene: path.basename(file, '.json'), skipped: false, skipReason: '', runs: [] };
  for (let r = 0; r < runs; ++r) {
    let planText;
    try {
      planText = api.plan(text, { planner });
    } catch (error) {
      fail(error.message);
    }
    const plan = JSON.parse(planText);
    if (plan.status === 'invalid_scene') {
      entry.skipped = true;
      entry.skipReason = plan.message;
      break;
    }
    entry.runs.push({ status: plan.status, stats: plan.stats, digest: api.planDigest(planText) });
  }
  table.push(entry);
}
process.stdout.write(benchTable(table));
