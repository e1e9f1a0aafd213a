// The wasm module's benchmark under Node: the tables `dualarm bench` prints natively, for the same
// scenes and options, so that the two can be set side by side (docs/benchmarks.md).
//
//   node --no-experimental-fetch wasm/bench.mjs [--runs N | --seeds K] [--scene FILE ...]
//                                               [--scene-dir DIR ...] [--planner N]
//                                               [--module build-wasm/wasm/dualarm.mjs]

import { readdirSync, readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';

const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

const usage = 'usage: node --no-experimental-fetch wasm/bench.mjs [--runs N | --seeds K] ' +
  '[--scene FILE ...] [--scene-dir DIR ...] [--planner N] [--module PATH]';

function fail(message) {
  process.stderr.write(`${message}\n${usage}\n`);
  process.exit(2);
}

let args;
try {
  ({ values: args } = parseArgs({
    options: {
      runs: { type: 'string' },
      seeds: { type: 'string' },
      scene: { type: 'string', multiple: true, default: [] },
      'scene-dir': { type: 'string', multiple: true, default: [] },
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
if (args.runs !== undefined && args.seeds !== undefined) fail('--runs excludes --seeds');
const bySeed = args.seeds !== undefined;
const runs = Number(bySeed ? args.seeds : (args.runs ?? '10'));
if (!Number.isInteger(runs) || runs < 1 || runs > 100000) {
  fail(`${bySeed ? '--seeds' : '--runs'}: must be 1 to 100000 (got ${bySeed ? args.seeds : args.runs})`);
}
const planner = Number(args.planner);
if (!Number.isInteger(planner)) fail(`--planner: must be an integer (got ${args.planner})`);

/** The *.json files of a folder, sorted by name as the native bench sorts its paths. */
function scenesIn(folder) {
  let names;
  try {
    names = readdirSync(folder);
  } catch (error) {
    fail(`cannot read '${folder}': ${error.message}`);
  }
  return names.filter((name) => name.endsWith('.json')).map((name) => path.join(folder, name))
    .sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
}

const files = [...args.scene];
for (const dir of args['scene-dir']) {
  const found = scenesIn(dir);
  if (found.length === 0) fail(`no scenes in '${dir}': no *.json file`);
  files.push(...found);
}
if (files.length === 0) files.push(...scenesIn(path.join(repoRoot, 'scenes')));
if (files.length === 0) fail(`no scenes in '${path.join(repoRoot, 'scenes')}': give them with --scene FILE`);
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

/**
 * Nearest-rank percentile: the smallest value with at least `percent` % of the values at or below
 * it, as native/bench_table.cpp's percentile_of.
 */
function percentileOf(values, percent) {
  const sorted = [...values].sort((a, b) => a - b);
  const n = sorted.length;
  const rank = Math.ceil((percent / 100) * n - 1e-9);
  return sorted[Math.min(Math.max(rank, 1), n) - 1];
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

/** Items of a count map, most frequent first, then in the keys' order (as std::map sorts them). */
function byFrequency(counts) {
  const items = [...counts.entries()].sort((a, b) => (a[0] < b[0] ? -1 : a[0] > b[0] ? 1 : 0));
  return items.sort((a, b) => b[1] - a[1]);  // stable: ties keep the keys' order
}

/** The table of --seeds, as native/bench_table.cpp's seeds_table. */
function seedsTable(scenes) {
  let sceneWidth = 5;
  for (const s of scenes) sceneWidth = Math.max(sceneWidth, s.scene.length);
  const countWidth = 6;
  const numberWidth = 10;
  const solvedNumberWidth = 13;
  let out = `${padded('scene', sceneWidth)}  ${padded('runs', countWidth, true)}  ` +
    `${padded('solved', countWidth, true)}  ${padded('rate', countWidth, true)}  ` +
    `${padded('median', numberWidth, true)}  ${padded('p95', numberWidth, true)}  ` +
    `${padded('median_solved', solvedNumberWidth, true)}  ` +
    `${padded('p95_solved', solvedNumberWidth, true)}\n`;
  const blank = ' '.repeat(sceneWidth);
  for (const s of scenes) {
    if (s.skipped || s.runs.length === 0) {
      out += `${padded(s.scene, sceneWidth)}  skipped: ${s.skipReason}\n`;
      continue;
    }
    const all = [];
    const solved = [];
    const byStatus = new Map();
    const byMessage = new Map();  // key: status + '\0' + message, which sorts as the native pair
    for (const r of s.runs) {
      const t = r.stats.time_ms;
      if (t !== undefined) all.push(t);
      if (r.status === 'solved') {
        if (t !== undefined) solved.push(t);
        continue;
      }
      byStatus.set(r.status, (byStatus.get(r.status) ?? 0) + 1);
      const key = `${r.status}\0${r.message}`;
      byMessage.set(key, (byMessage.get(key) ?? 0) + 1);
    }
    let notSolved = 0;
    for (const n of byStatus.values()) notSolved += n;
    const solvedCount = s.runs.length - notSolved;
    const number = (values, p95, width) => padded(values.length === 0 ? '-'
      : ms(p95 ? percentileOf(values, 95) : spreadOf(values).median), width, true);
    const rate = `${((100 * solvedCount) / s.runs.length).toFixed(1)}%`;
    out += `${padded(s.scene, sceneWidth)}  ${padded(String(s.runs.length), countWidth, true)}  ` +
      `${padded(String(solvedCount), countWidth, true)}  ${padded(rate, countWidth, true)}  ` +
      `${number(all, false, numberWidth)}  ${number(all, true, numberWidth)}  ` +
      `${number(solved, false, solvedNumberWidth)}  ${number(solved, true, solvedNumberWidth)}\n`;
    if (byStatus.size === 0) continue;
    const counts = byFrequency(byStatus).map(([status, n]) => `${n} ${status}`).join(', ');
    out += `${blank}  not solved: ${counts}\n`;
    for (const [key, n] of byFrequency(byMessage)) {
      const [status, message] = key.split('\0');
      out += `${blank}  ${padded(String(n), countWidth, true)}  ${status}` +
        `${message === '' ? '' : `: ${message}`}\n`;
    }
  }
  return out;
}

const info = JSON.parse(api.buildInfo());
let runLine;
if (!bySeed) runLine = `${runs} ${runs === 1 ? 'run' : 'runs'} per scene`;
else if (runs === 1) runLine = 'seed 1, one run per scene';
else runLine = `seeds 1 to ${runs}, one run each per scene`;
const cpus = os.cpus();
const cpu = cpus.length > 0 ? cpus[0].model.trim() : 'unknown CPU';
process.stdout.write(
  `dualarm bench (wasm): planner ${planner}, ${runLine}, default options, times in ms\n` +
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
      // --runs: seed 1 every time; --seeds: seed r + 1
      planText = api.plan(text, { planner, seed: bySeed ? r + 1 : 1 });
    } catch (error) {
      fail(error.message);
    }
    const plan = JSON.parse(planText);
    if (plan.status === 'invalid_scene') {
      entry.skipped = true;
      entry.skipReason = plan.message;
      break;
    }
    entry.runs.push({
      status: plan.status, message: plan.message, stats: plan.stats, digest: api.planDigest(planText),
    });
  }
  table.push(entry);
}
process.stdout.write(bySeed ? seedsTable(table) : benchTable(table));
