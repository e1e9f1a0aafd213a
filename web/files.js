// Opening and saving scenes: a bundled scene from scenes/, a new scene, a file from the disk, and
// the downloads (the scene, the plan, its filmstrip and its trajectory's files).

import { drawable, newScene, sceneToText } from './scene.js';
import { setDocument } from './document.js';
import { suggestPlanner } from './planner_choice.js';
import { currentPlan, element, parseJson, setStatus, showMessages, state, ui } from './page.js';

// The core reads at most 16 MiB; one byte more lets it say that a longer file is too long.
const readLimit = 16 * 1024 * 1024 + 1;

export async function fetchText(url) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.text();
}

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A file name from a scene name: letters, digits, '.', '_' and '-' kept, the rest '-'. */
function fileStem(name) {
  const stem = String(name ?? '').replace(/[^A-Za-z0-9._-]+/g, '-').replace(/^[-.]+|-+$/g, '');
  return stem || 'scene';
}

/** Shows which document is open: a bundled scene's entry, or a placeholder naming its source. */
export function showSource(file, label) {
  ui.select.querySelector('option[data-placeholder]')?.remove();
  if (file) {
    ui.select.value = file;
    return;
  }
  const option = element('option', label);
  option.value = '';
  option.dataset.placeholder = 'true';
  ui.select.prepend(option);
  ui.select.value = '';
}

export async function openBundled(file) {
  let text;
  try {
    text = await fetchText(`scenes/${encodeURIComponent(file)}`);
  } catch (error) {
    setStatus(`${file}: ${error.message}`, 'error');
    return false;
  }
  showSource(file);
  setDocument(text, file);
  return true;
}

function pageUrl(params) {
  const url = new URL(window.location.href);
  url.hash = '';
  url.search = '';
  for (const [k, v] of Object.entries(params)) url.searchParams.set(k, v);
  return url;
}

export async function chooseBundled(file) {
  if (await openBundled(file)) {
    window.history.replaceState(null, '', pageUrl({ scene: file.replace(/\.json$/, '') }));
    suggestPlanner();
  }
}

export function openNew() {
  showSource(null, '(new scene)');
  setDocument(sceneToText(newScene()), 'new scene');
  window.history.replaceState(null, '', pageUrl({}));
}

export async function openFile(file) {
  let text;
  try {
    text = await file.slice(0, readLimit).text();
  } catch (error) {
    setStatus(`cannot read '${file.name}': ${error.message}`, 'error');
    return;
  }
  const report = JSON.parse(state.api.validateScene(text));
  if (!drawable(parseJson(text))) {
    // Nothing to draw or edit: the messages say why, and the open scene stays.
    showMessages(report);
    const n = report.errors.length;
    setStatus(`${file.name}: not opened, invalid scene (${n} error${n === 1 ? '' : 's'})`, 'error');
    return;
  }
  showSource(null, file.name);
  setDocument(text, file.name);
  window.history.replaceState(null, '', pageUrl({}));
}

export function saveFile() {
  if (!state.text) return;
  const name = `${fileStem(state.scene?.name ?? state.source)}.json`;
  download(name, 'application/json', state.text);
  setStatus(`Saved the scene as ${name}`, 'ok');
}

/** The download buttons of the last plan: its filmstrip, its JSON and its trajectory's files. */
export function wireDownloads() {
  ui.downloadSvg.addEventListener('click', () => {
    const plan = currentPlan();
    if (!plan) return;
    try {
      download(`${fileStem(state.scene?.name)}-plan.svg`, 'image/svg+xml', state.api.renderSvg(plan.sceneText, plan.text));
    } catch (error) {
      setStatus(`Cannot draw the filmstrip: ${error.message}`, 'error');
    }
  });
  ui.downloadPlan.addEventListener('click', () => {
    const plan = currentPlan();
    if (plan) download(`${fileStem(state.scene?.name)}-plan.json`, 'application/json', `${plan.text}\n`);
  });
  // The trajectory's files as the core returned them: what `dualarm export` writes (-o, --plot).
  const trajectoryDownloads = [
    [ui.downloadTrajectoryJson, 'json', 'trajectory.json', 'application/json'],
    [ui.downloadTrajectoryCsv, 'csv', 'trajectory.csv', 'text/csv'],
    [ui.downloadTrajectorySvg, 'svg', 'trajectory.svg', 'image/svg+xml'],
  ];
  for (const [button, key, suffix, type] of trajectoryDownloads) {
    button.addEventListener('click', () => {
      const text = currentPlan()?.trajectory?.[key];
      if (typeof text === 'string') download(`${fileStem(state.scene?.name)}-${suffix}`, type, text);
    });
  }
}
