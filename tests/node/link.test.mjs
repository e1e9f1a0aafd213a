// The page's link codec (web/link.js) against the C++ one: the same links from the shared vectors
// (made by the C++ encoder), the texts back from its decoder, the same messages for broken and
// hostile links, and zlib's own streams opened as the C++ decoder opens them.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import zlib from 'node:zlib';

import {
  base64urlDecode, base64urlEncode, decodeLink, deflateFixed, encodeLink, LINK_FRAGMENT,
  LINK_HEADER, MAX_PAYLOAD_CHARS, MAX_SETTINGS_BYTES, MAX_TEXT_BYTES,
} from '../../web/link.js';
import {
  bundledScenes, loadModule, needsCli, readRepoFile, runCli, thrownBy, withTempFiles,
} from './support.mjs';

const api = await loadModule();
const BASE = 'http://127.0.0.1:8080/';

// xorshift32 letters, as tests/data/links/link_vectors.h makes them.
function letters(count, seed) {
  let x = seed >>> 0;
  let out = '';
  for (let k = 0; k < count; ++k) {
    x ^= x << 13;
    x >>>= 0;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    out += String.fromCharCode(97 + (x % 26));
  }
  return out;
}

function sceneOf(vector) {
  if ('scene_file' in vector) return readRepoFile(vector.scene_file);
  if ('scene_text' in vector) return vector.scene_text;
  return vector.scene_pieces.map((piece) => ('letters' in piece
    ? letters(piece.letters, piece.seed) : piece.text.repeat(piece.times))).join('');
}

const vectors = JSON.parse(readRepoFile('tests/data/links/vectors.json')).vectors;
const framed = (settings, scene) => `${LINK_HEADER}\n${settings}\n${scene}`;
const linkOf = (deflated) => BASE + LINK_FRAGMENT + base64urlEncode(deflated);
const utf8 = (text) => new TextEncoder().encode(text);

async function rejection(promise) {
  try {
    await promise;
  } catch (error) {
    return error;
  }
  throw new Error('expected a rejection, got a result');
}

test('the limits are the C++ core\'s', () => {
  assert.equal(MAX_PAYLOAD_CHARS, 65536);
  assert.equal(MAX_TEXT_BYTES, 1048576);
  assert.equal(MAX_SETTINGS_BYTES, 4096);
});

test('the vectors hold every bundled scene', () => {
  const files = new Set(vectors.map((v) => v.scene_file));
  for (const { file } of bundledScenes()) assert.ok(files.has(file), file);
});

for (const vector of vectors) {
  test(`JS encodeLink gives the C++ link: ${vector.name}`, () => {
    assert.equal(encodeLink(sceneOf(vector), vector.settings_text, vector.base), vector.link);
  });

  test(`the wasm module's encodeLink gives the same link: ${vector.name}`, () => {
    assert.equal(api.encodeLink(sceneOf(vector), vector.settings_text, vector.base), vector.link);
  });

  test(`JS decodeLink gives the texts back: ${vector.name}`, async () => {
    const { sceneText, settingsText } = await decodeLink(vector.link);
    assert.equal(sceneText, sceneOf(vector));
    assert.equal(settingsText, vector.settings_text);
  });
}

test('the encoder\'s streams inflate with Node\'s zlib to the framed text', () => {
  for (let seed = 1; seed <= 12; ++seed) {
    const text = letters(seed * 1500, seed).replace(/[f-z]/g, 'e');  // few letters: many matches
    assert.equal(zlib.inflateRawSync(deflateFixed(utf8(text))).toString('utf8'), text);
  }
  assert.deepEqual([...deflateFixed(new Uint8Array(0))], [0x03, 0x00]);
});

test('decodeLink opens zlib\'s stored, fixed and dynamic blocks and the fragment alone', async () => {
  const scene = readRepoFile('scenes/figure-3.json');
  const text = framed('{"seed":3}', scene);
  for (const level of [0, 1, 6, 9]) {
    const link = linkOf(zlib.deflateRawSync(Buffer.from(text), { level }));
    assert.deepEqual(await decodeLink(link), { sceneText: scene, settingsText: '{"seed":3}' });
    assert.equal((await decodeLink(link.slice(link.indexOf('#')))).sceneText, scene);
  }
});

test('base64url follows RFC 4648 section 5 without padding', () => {
  const table = [['', ''], ['f', 'Zg'], ['fo', 'Zm8'], ['foo', 'Zm9v'], ['foob', 'Zm9vYg'],
    ['fooba', 'Zm9vYmE'], ['foobar', 'Zm9vYmFy']];
  for (const [bytes, text] of table) {
    assert.equal(base64urlEncode(utf8(bytes)), text);
    assert.equal(new TextDecoder().decode(base64urlDecode(text)), bytes);
  }
  assert.equal(base64urlEncode(new Uint8Array([0xfb, 0xff])), '-_8');
  assert.deepEqual([...base64urlDecode('ABCD')], [0x00, 0x10, 0x83]);
});

// [what, link or fragment, the message], the same texts as tests/core/link_test.cpp's.
const good = encodeLink('{}', '{}', BASE);
const figure2Deflated = deflateFixed(utf8(framed('{}', readRepoFile('scenes/figure-2.json'))));
const brokenLinks = [
  ['no fragment', BASE, "link: no '#scene=' fragment"],
  ['another fragment', `${BASE}#plan=abc`, "link: no '#scene=' fragment"],
  ['an empty payload', `${BASE}#scene=`, 'link: the payload is empty'],
  ['a payload too long', `${BASE}#scene=${'A'.repeat(70001)}`,
    'link: the payload is longer than 65536 characters (got 70001)'],
  ['a character outside base64url', `${good.slice(0, 40)}%${good.slice(41)}`,
    "link: the payload is not base64url (character 12 is '%')"],
  ['padding', `${BASE}#scene=Zm9vYg==`, "link: the payload is not base64url (character 7 is '=')"],
  ['a space', `${BASE}#scene=Zm9 v`, 'link: the payload is not base64url (character 4 is U+0020)'],
  ['a letter beyond ASCII', `${BASE}#scene=Zm\u00e9`,
    'link: the payload is not base64url (character 3 is U+00E9)'],
  ['a character outside the BMP', `${BASE}#scene=Zm\u{1f9be}`,
    'link: the payload is not base64url (character 3 is U+1F9BE)'],
  ['a length of 4k+1', `${BASE}#scene=Zm9vY`,
    'link: the payload is not base64url (its length, 5 characters, cannot be whole bytes)'],
  ['bytes that are not DEFLATE', linkOf(new Uint8Array([0xff, 0xff, 0xff])),
    'link: the payload is not raw DEFLATE data'],
  ['a truncated stream', linkOf(figure2Deflated.subarray(0, figure2Deflated.length - 5)),
    'link: the payload is not raw DEFLATE data'],
  ['a text that is not UTF-8', linkOf(deflateFixed(new Uint8Array([...utf8(framed('{}',
    '{"name": "')), 0xc3, 0x28, ...utf8('"}')]))), 'link: the text is not UTF-8'],
  ['a wrong header', linkOf(deflateFixed(utf8('dualarm-link/2\n{}\n{}'))),
    "link: the text does not start with 'dualarm-link/1'"],
  ['a byte-order mark before the header', linkOf(deflateFixed(utf8('\ufeffdualarm-link/1\n{}\n{}'))),
    "link: the text does not start with 'dualarm-link/1'"],
  ['a header without its line break', linkOf(deflateFixed(utf8('dualarm-link/1{}\n{}'))),
    "link: the text does not start with 'dualarm-link/1'"],
  ['no line break after the settings', linkOf(deflateFixed(utf8('dualarm-link/1\n{}'))),
    'link: the text has no line break after the settings'],
  ['settings too long', linkOf(deflateFixed(utf8(framed(' '.repeat(4097), '{}')))),
    'link: the settings are longer than 4096 bytes (got 4097)'],
];

for (const [what, link, message] of brokenLinks) {
  test(`decodeLink refuses ${what}`, async () => {
    const error = await rejection(decodeLink(link));
    assert.ok(error instanceof Error);
    assert.equal(error.message, message);
  });
}

test('decodeLink opens settings of exactly 4096 bytes and a text of exactly 1 MiB', async () => {
  const settings = ' '.repeat(4096);
  assert.equal((await decodeLink(linkOf(deflateFixed(utf8(framed(settings, '{}')))))).settingsText,
    settings);
  const head = framed('{}', '');
  const atLimit = head + 'x'.repeat(MAX_TEXT_BYTES - head.length);
  const opened = await decodeLink(linkOf(zlib.deflateRawSync(Buffer.from(atLimit), { level: 9 })));
  assert.equal(opened.sceneText.length, MAX_TEXT_BYTES - head.length);
  const error = await rejection(decodeLink(linkOf(zlib.deflateRawSync(Buffer.from(`${atLimit}x`)))));
  assert.equal(error.message, 'link: the scene inflates to more than 1048576 bytes');
});

test('a deflate bomb is refused without inflating it', async () => {
  // 40 MB of zeros fit in a link (about 54000 characters); 100 MB do not
  const bomb = linkOf(zlib.deflateRawSync(Buffer.concat([Buffer.from(framed('{}', '')),
    Buffer.alloc(40e6)]), { level: 9 }));
  assert.ok(bomb.length - bomb.indexOf('=') - 1 <= MAX_PAYLOAD_CHARS);
  const before = process.memoryUsage().arrayBuffers;
  const error = await rejection(decodeLink(bomb));
  assert.equal(error.message, 'link: the scene inflates to more than 1048576 bytes');
  // what was inflated is about the cap, not the 40 MB (a bound on memory, not on time)
  assert.ok(process.memoryUsage().arrayBuffers - before < 16 * MAX_TEXT_BYTES);

  const bigger = linkOf(zlib.deflateRawSync(Buffer.alloc(100e6), { level: 9 }));
  const tooLong = await rejection(decodeLink(bigger));
  assert.match(tooLong.message, /^link: the payload is longer than 65536 characters \(got \d+\)$/);
});

test('encodeLink refuses what no decoder would open, with the C++ messages', () => {
  const cases = [
    [['{}', '{}', 'http://x/#top'], "link: the base must not hold a '#'"],
    [['{}', '{\n}', BASE], 'link: the settings must be one line (they hold a line break)'],
    [['{}', ' '.repeat(4097), BASE], 'link: the settings are longer than 4096 bytes (got 4097)'],
    [['{"name": "\ud800"}', '{}', BASE], 'link: the text is not UTF-8'],
    [[' '.repeat(MAX_TEXT_BYTES), '{}', BASE],
      'link: the text is longer than 1048576 bytes (got 1048594)'],
  ];
  for (const [args, message] of cases) {
    assert.equal(thrownBy(() => encodeLink(...args)).message, message, message);
    // Emscripten 3.1.6 turns a lone surrogate into UTF-8 of a made-up code point before the core
    // sees the text, so only web/link.js can refuse it
    if (!args.some((text) => /\p{Surrogate}/u.test(text))) {
      assert.equal(thrownBy(() => api.encodeLink(...args)).message, message, `wasm: ${message}`);
    }
  }
  const noise = letters(60000, 11);
  assert.match(thrownBy(() => encodeLink(noise, '{}', BASE)).message,
    /^link: the payload is longer than 65536 characters \(got \d+\)$/);
  assert.equal(thrownBy(() => encodeLink(noise, '{}', BASE)).message,
    thrownBy(() => api.encodeLink(noise, '{}', BASE)).message);
  assert.ok(thrownBy(() => encodeLink(null, '{}', BASE)) instanceof TypeError);
});

test('a link whose scene is not JSON comes back with the scene reader\'s message', async () => {
  const { sceneText, settingsText } = await decodeLink(encodeLink('{"format": ', '{}', BASE));
  const report = JSON.parse(api.validateScene(sceneText));
  assert.equal(report.valid, false);
  assert.ok(report.errors.length > 0);
  assert.match(thrownBy(() => api.plan(sceneText, settingsText)).message, /^scene: /);
});

test('readPlanOptions gives every key normalized, or the options reader\'s message', () => {
  const normalized = JSON.parse(api.readPlanOptions('{"grid":[64,64,60],"seed":42}'));
  assert.deepEqual(Object.keys(normalized), ['planner', 'grid', 'time_limit_s', 'seed',
    'allow_regrasps', 'arbitration', 'arbitration_epsilon', 'bar_potential', 'closeness_cells',
    'transit_step_deg',
    'bar_margin_m', 'arm_clearance_m', 'closeness_max_turn_deg', 'regrasp_placement',
    'transit_retries', 'transit_shortcuts', 'cgrasp_cells_per_turn', 'closeness_increments',
    'glue_increments', 'max_jump_points', 'jump_max_expansions', 'successor_order',
    'walk_probability', 'escape_attempts', 'walk_max_steps', 'max_minima', 'transit_walk_max_steps',
    'transit_max_motions', 'transit_goals_tried', 'smoothing_trials', 'potential_grid',
    'comfort_weight', 'arm_potential_weight', 'reach_votes_swap', 'transit_fallback',
    'progress_interval_s']);
  assert.deepEqual(normalized.grid, [64, 64, 60]);
  assert.equal(normalized.seed, 42);
  assert.equal(normalized.time_limit_s, 60);
  assert.equal(api.readPlanOptions(''), api.readPlanOptions('{}'));
  assert.equal(thrownBy(() => api.readPlanOptions('{"grid":[32,32,4]}')).message,
    'options.grid[2]: must be from 8 to 720 (got 4)');
  assert.match(thrownBy(() => api.readPlanOptions('{"gird":1}')).message, /^options\.gird: unknown key/);
});

test('the page\'s settings in a link plan the same as the options file from the CLI',
  { skip: needsCli }, async () => {
    const scene = readRepoFile('tests/data/scenes/p1-free.json');
    const settings = JSON.stringify({ planner: 1, grid: [32, 32, 40], time_limit_s: 20, seed: 5 });
    const link = encodeLink(scene, settings, BASE);
    const fromLink = runCli(['plan', link, '--json']);
    assert.equal(fromLink.status, 0, fromLink.stderr);
    withTempFiles([scene, settings], ([sceneFile, optionsFile]) => {
      const fromFile = runCli(['plan', sceneFile, '--options', optionsFile, '--json']);
      assert.equal(fromFile.status, 0, fromFile.stderr);
      assert.equal(api.planDigest(fromLink.stdout), api.planDigest(fromFile.stdout));
      // and `dualarm link` makes the same link from those files
      const printed = runCli(['link', sceneFile, '--options', optionsFile]);
      assert.equal(printed.status, 0, printed.stderr);
      assert.equal(printed.stdout, `${link}\n`);
    });
  });

test('the CLI refuses a hostile link with the JS decoder\'s message', { skip: needsCli },
  async () => {
    for (const [what, link, message] of brokenLinks) {
      if (!link.includes(LINK_FRAGMENT)) continue;  // the CLI takes it for a file name
      const r = runCli(['render', link, '-o', '-']);
      assert.equal(r.status, 2, what);
      assert.equal(r.stderr, `${message}\n`, what);
    }
  });
