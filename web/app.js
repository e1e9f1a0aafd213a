// The page: loads the wasm module, lists the bundled scenes and shows the chosen one.
// All scene logic is in the core (validateScene, describeScene); this file only wires the page.

import { drawScene } from './draw.js';

const ui = {
  select: document.getElementById('scene-select'),
  canvas: document.getElementById('view'),
  status: document.getElementById('status'),
  messages: document.getElementById('messages'),
  legend: document.getElementById('legend'),
  facts: document.getElementById('facts'),
  description: document.getElementById('description'),
  version: document.getElementById('version'),
};

const state = {
  api: null,
  scenes: [],       // entries of /scenes/index.json
  described: null,  // describeScene's output for the scene on show, or null
  request: 0,       // the latest scene request; older answers are dropped
};

function setStatus(text, kind) {
  ui.status.textContent = text;
  ui.status.className = kind;
}

function element(tag, text, className) {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

function showMessages(errors, warnings) {
  ui.messages.replaceChildren(
    ...errors.map((m) => element('li', m, 'error')),
    ...warnings.map((m) => element('li', `warning: ${m}`, 'warning')),
  );
}

function showLegend(scene) {
  const item = (swatch, text) => {
    const li = element('li');
    li.append(element('span', undefined, `swatch ${swatch}`), element('span', text));
    return li;
  };
  ui.legend.replaceChildren(
    item('arm1', `arm 1 '${scene.arms[0].name}'`),
    item('arm2', `arm 2 '${scene.arms[1].name}'`),
    item('bar', 'bar AB'),
    item('obstacle', 'obstacle'),
    item('goal', 'faded, dashed: goal; solid: start'),
  );
}

function showFacts(scene) {
  const { min, max } = scene.workspace;
  const rows = [
    ['workspace', `${max[0] - min[0]} m × ${max[1] - min[1]} m`],
    ['arms layer', scene.arms_layer],
    ['obstacles', String(scene.obstacles.length)],
    ...scene.arms.map((arm, i) => [`arm ${i + 1}`, `${arm.links.length} links: ${arm.links.join(', ')} m`]),
    ['bar', `${scene.object.length} m, radius ${scene.object.radius} m`],
  ];
  ui.facts.replaceChildren(...rows.flatMap(([k, v]) => [element('dt', k), element('dd', v)]));
}

function clearScene() {
  state.described = null;
  ui.legend.replaceChildren();
  ui.facts.replaceChildren();
  ui.description.textContent = '';
  drawScene(ui.canvas, null);
}

/** Validates and draws a scene document given as text; `label` names it in the status line. */
function showSceneText(text, label) {
  const report = JSON.parse(state.api.validateScene(text));
  showMessages(report.errors, report.warnings);
  if (!report.valid) {
    clearScene();
    const count = report.errors.length;
    setStatus(`${label}: invalid scene (${count} error${count === 1 ? '' : 's'})`, 'error');
    return;
  }
  state.described = JSON.parse(state.api.describeScene(text));
  const { scene } = state.described;
  const warned = report.warnings.length ? ` (${report.warnings.length} warnings)` : '';
  setStatus(`${scene.name}: valid scene${warned}`, 'ok');
  showLegend(scene);
  showFacts(scene);
  ui.description.textContent = scene.description;
  drawScene(ui.canvas, state.described);
}

async function fetchText(url) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.text();
}

async function showBundledScene(file) {
  const request = ++state.request;
  setStatus(`Loading ${file}…`, 'pending');
  try {
    const text = await fetchText(`scenes/${encodeURIComponent(file)}`);
    if (request !== state.request) return;
    showSceneText(text, file);
  } catch (error) {
    if (request !== state.request) return;
    clearScene();
    showMessages([], []);
    setStatus(`${file}: ${error.message}`, 'error');
  }
  const url = new URL(window.location.href);
  url.searchParams.set('scene', file.replace(/\.json$/, ''));
  window.history.replaceState(null, '', url);
}

async function loadModule() {
  const { default: createDualarm } = await import('./wasm/dualarm.mjs');
  return createDualarm();
}

async function main() {
  try {
    state.api = await loadModule();
  } catch (error) {
    setStatus(`Cannot load the wasm module (wasm/dualarm.mjs): ${error.message}`, 'error');
    return;
  }
  ui.version.textContent = state.api.version();

  try {
    state.scenes = JSON.parse(await fetchText('scenes/index.json')).scenes;
  } catch (error) {
    setStatus(`Cannot list the bundled scenes: ${error.message}`, 'error');
    return;
  }
  if (state.scenes.length === 0) {
    setStatus('No bundled scenes (the scenes/ folder is empty)', 'error');
    return;
  }
  ui.select.replaceChildren(...state.scenes.map((s) => {
    const option = element('option', s.name);
    option.value = s.file;
    return option;
  }));
  ui.select.disabled = false;
  ui.select.addEventListener('change', () => showBundledScene(ui.select.value));

  const wanted = new URL(window.location.href).searchParams.get('scene');
  const initial = state.scenes.find((s) => s.file === `${wanted}.json`) ?? state.scenes[0];
  ui.select.value = initial.file;
  await showBundledScene(initial.file);

  new ResizeObserver(() => drawScene(ui.canvas, state.described)).observe(ui.canvas);
}

main();
