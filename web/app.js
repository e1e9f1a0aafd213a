// The planner page: edit a scene, plan in a worker, watch the plan on its trajectory's clock,
// share a link. Every question about a scene or the settings is the core's (validateScene,
// readPlanOptions, plan, renderSvg, trajectoryFiles); this file keeps the
// document, its history and the page's state, and wires the controls.

import { drawPicture, fitView } from './draw.js';
import { scenePicture } from './picture.js';
import { Editor } from './editor.js';
import { roundTo } from './geometry.js';
import { History } from './history.js';
import { keyboardHandler } from './keyboard.js';
import { flipElbow } from './kinematics.js';
import { ScenePanel } from './panel.js';
import { Player } from './player.js';
import { PlannerWorker } from './planner.js';
import { SettingsForm } from './settings_form.js';
import { outcomeText, showPlanStats, showTrajectory, timedPlan } from './plan_view.js';
import { collidingBodies, drawable, newErrors, newScene, sceneToText } from './scene.js';
import { configAt } from './timeline.js';

const $ = (id) => document.getElementById(id);

const ui = {
  body: document.body,
  select: $('scene-select'),
  newScene: $('new-scene'),
  openFile: $('open-file'),
  saveFile: $('save-file'),
  undo: $('undo'),
  redo: $('redo'),
  help: $('help'),
  helpOverlay: $('help-overlay'),
  helpClose: $('help-close'),
  version: $('version'),
  canvas: $('view'),
  editStart: $('edit-start'),
  editGoal: $('edit-goal'),
  addRect: $('add-rect'),
  addPolygon: $('add-polygon'),
  deleteObstacle: $('delete-obstacle'),
  toolHint: $('tool-hint'),
  status: $('status'),
  messages: $('messages'),
  legend: $('legend'),
  description: $('description'),
  scenePanel: $('scene-panel'),
  planner: $('planner-select'),
  plannerNote: $('planner-note'),
  planStats: $('plan-stats'),
  extraOptions: $('extra-options'),
  plan: $('plan-button'),
  cancel: $('cancel-button'),
  progress: $('progress'),
  phase: $('progress-phase'),
  elapsed: $('elapsed'),
  outcome: $('outcome'),
  outcomeMessage: $('outcome-message'),
  planNote: $('plan-note'),
  play: $('play-button'),
  speed: $('speed-select'),
  scrub: $('scrub'),
  prev: $('prev-event'),
  next: $('next-event'),
  time: $('time-display'),
  timeline: $('timeline'),
  showTrace: $('show-trace'),
  downloadSvg: $('download-svg'),
  downloadPlan: $('download-plan'),
  downloadTrajectoryJson: $('download-trajectory-json'),
  downloadTrajectoryCsv: $('download-trajectory-csv'),
  downloadTrajectorySvg: $('download-trajectory-svg'),
  trajectorySummary: $('trajectory-summary'),
  trajectoryMessage: $('trajectory-message'),
  trajectoryPlot: $('trajectory-plot'),
  copyLink: $('copy-link'),
  linkOutput: $('link-output'),
};

// The planners' names in the planner list.
const plannerNames = Object.freeze({
  1: 'arms above the bar (paper §4)',
  2: 'arms in the bar\'s plane (paper §5)',
  3: 'redundant 3-link arms (paper §6)',
});
const progressIntervalS = 0.02;  // short runs still report progress
const fragmentKey = '#scene=';

const state = {
  api: null,
  scenes: [],         // entries of /scenes/index.json
  text: '',           // the scene document as text: what save writes, what sceneText() returns
  doc: null,          // the document parsed (changed in place by drags, then written to `text`)
  scene: null,        // drawable(doc): the numbers the drawing needs, or null
  report: { valid: false, errors: [], warnings: [] },
  red: [],            // bodies named by the core's collision messages
  source: '',         // where the document came from, for the status line and file names
  history: new History(),
  selected: -1,       // selected obstacle
  config: 'start',    // which configuration the handles move
  plan: null,         // {text, doc, sceneText, timeline, trajectory}: the last plan (see showPlan)
  planView: false,    // the canvas shows the plan rather than start and goal
  progressEvents: 0,
  refreshPending: false,
};

const planner = new PlannerWorker(new URL('./worker.js', import.meta.url));
// The plan settings, built from the core's table of options once the module is loaded.
let form = null;

// ---- small helpers ----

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

function parseJson(text) {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}

function currentPlan() {
  return state.plan && state.plan.sceneText === state.text ? state.plan : null;
}

// ---- the document ----

/** Validates the current text with the core and shows what it says. */
function validate() {
  state.report = JSON.parse(state.api.validateScene(state.text));
  const { errors, warnings } = state.report;
  ui.messages.replaceChildren(
    ...errors.map((m) => element('li', m, 'error')),
    ...warnings.map((m) => element('li', `warning: ${m}`, 'warning')),
  );
  state.red = state.scene ? collidingBodies(state.scene, errors) : [];
  const name = state.scene?.name ?? (state.source || 'scene');
  if (state.report.valid) {
    const warned = warnings.length ? ` (${warnings.length} warning${warnings.length === 1 ? '' : 's'})` : '';
    setStatus(`${name}: valid scene${warned}`, 'ok');
  } else {
    const n = errors.length;
    setStatus(`${name}: invalid scene (${n} error${n === 1 ? '' : 's'})`, 'error');
  }
}

/** Everything that follows a change of the document: validation, drawing, panel, controls. */
function refresh() {
  state.refreshPending = false;
  validate();
  showLegend();
  panel.render();
  updateControls();
  draw();
}

// Drags change the document at pointer rate; validation and drawing follow once per frame.
function scheduleRefresh() {
  if (state.refreshPending) return;
  state.refreshPending = true;
  requestAnimationFrame(() => {
    if (state.refreshPending) refresh();
  });
}

/** Makes `text` the document, exactly as given (no reformatting until the first edit). */
function setDocument(text, source, { keepHistory = false } = {}) {
  state.text = text;
  state.doc = parseJson(text);
  state.scene = drawable(state.doc);
  state.source = source;
  if (!keepHistory) {
    state.history.clear();
    ui.plannerNote.textContent = '';
  }
  if (!state.scene || state.selected >= state.scene.obstacles.length) state.selected = -1;
  if (!keepHistory) state.selected = -1;
  state.planView = false;
  ui.description.textContent = typeof state.doc?.description === 'string' ? state.doc.description : '';
  editor.setTool('select');
  panel.render(true);
  refresh();
}

/** After an in-place change of state.doc: the new text, drawn now or at the next frame. */
function documentChanged(now) {
  state.text = sceneToText(state.doc);
  state.scene = drawable(state.doc);
  if (now) refresh();
  else scheduleRefresh();
}

function recordEdit(before) {
  if (state.refreshPending) refresh();
  state.history.record(before, state.text);
  updateControls();
}

/** A one-shot edit of the document, recorded for undo. */
function commit(mutate) {
  if (!state.doc) return;
  const before = state.text;
  mutate(state.doc);
  documentChanged(true);
  recordEdit(before);
}

/**
 * An edit typed into the panel: tried on a copy first. Refused (the core's new messages returned,
 * the document untouched) when the core finds an error the scene did not have; collisions are
 * not refused, they are drawn in red.
 */
function tryEdit(mutate) {
  if (!state.doc) return ['no scene to edit'];
  const copy = structuredClone(state.doc);
  try {
    mutate(copy);
  } catch (error) {
    return [`cannot apply this value: ${error.message}`];
  }
  const text = sceneToText(copy);
  const report = JSON.parse(state.api.validateScene(text));
  const fresh = newErrors(state.report.errors, report.errors);
  if (fresh.length) return fresh;
  const before = state.text;
  state.doc = copy;
  documentChanged(true);
  recordEdit(before);
  return [];
}

function undo() {
  const text = state.history.undo(state.text);
  if (text !== null) setDocument(text, state.source, { keepHistory: true });
}

function redo() {
  const text = state.history.redo(state.text);
  if (text !== null) setDocument(text, state.source, { keepHistory: true });
}

function selectObstacle(index) {
  if (state.selected === index) return;
  state.selected = index;
  panel.render();
  updateControls();
  draw();
}

function deleteSelected() {
  const index = state.selected;
  if (index < 0 || !Array.isArray(state.doc?.obstacles) || index >= state.doc.obstacles.length) return;
  state.selected = -1;
  commit((doc) => doc.obstacles.splice(index, 1));
}

function setEditedConfig(config) {
  state.config = config;
  ui.editStart.setAttribute('aria-pressed', String(config === 'start'));
  ui.editGoal.setAttribute('aria-pressed', String(config === 'goal'));
  leavePlanView();
  draw();
}

function leavePlanView() {
  if (!state.planView) return;
  state.planView = false;
  player.pause();
  draw();
}

// ---- drawing ----

function picture() {
  const plan = currentPlan();
  const preview = editor.preview();
  return scenePicture({
    scene: state.scene,
    red: state.red,
    config: state.config,
    selected: state.selected,
    timeline: state.planView ? plan?.timeline ?? null : null,
    time: player.time,
    trace: ui.showTrace.checked,
    handles: editor.handles(),
    preview,
  });
}

/** The view of the canvas as it is laid out now (a resize may not have been drawn yet). */
function currentView() {
  if (!state.scene) return null;
  return fitView(state.scene.workspace, ui.canvas.clientWidth, ui.canvas.clientHeight);
}

function draw() {
  if (!state.api) return;
  drawPicture(ui.canvas, picture());
}

function showLegend() {
  const scene = state.scene;
  if (!scene) {
    ui.legend.replaceChildren();
    return;
  }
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
    item('collide', 'in collision'),
    item('goal', 'dashed: goal; faded: the configuration not being dragged'),
  );
}

// ---- controls ----

function updateControls() {
  const hasDoc = state.doc !== null && state.scene !== null;
  ui.undo.disabled = !state.history.canUndo;
  ui.redo.disabled = !state.history.canRedo;
  ui.deleteObstacle.disabled = state.selected < 0;
  ui.saveFile.disabled = !state.text;
  ui.copyLink.disabled = !state.text;
  ui.addRect.disabled = !hasDoc;
  ui.addPolygon.disabled = !hasDoc;
  const running = planner.running;
  ui.plan.disabled = running || !state.api || !state.text;
  ui.cancel.disabled = !running;
  const plan = currentPlan();
  ui.downloadPlan.disabled = !plan;
  ui.downloadSvg.disabled = !plan;
  ui.downloadTrajectoryJson.disabled = !plan?.trajectory?.json;
  ui.downloadTrajectoryCsv.disabled = !plan?.trajectory?.csv;
  ui.downloadTrajectorySvg.disabled = !plan?.trajectory?.svg;
  showTrajectory(ui, plan);
  if (state.plan && !plan) ui.planNote.textContent = 'The scene has changed since the last plan; plan again to watch it.';
  else ui.planNote.textContent = '';
  const shownTimeline = plan?.timeline ?? null;
  if (player.timeline !== shownTimeline) player.load(shownTimeline);
}

function toolChanged(tool) {
  ui.addRect.setAttribute('aria-pressed', String(tool === 'rect'));
  ui.addPolygon.setAttribute('aria-pressed', String(tool === 'polygon'));
  ui.toolHint.textContent = {
    rect: 'drag a box on the canvas; Escape cancels',
    polygon: 'click the vertices; double-click or Enter closes; Backspace takes one back; Escape cancels',
    select: '',
  }[tool];
}

// ---- plan settings ----

function plannerLabel(n) {
  return plannerNames[n] ? `${n} — ${plannerNames[n]}` : String(n);
}

/** After a value is accepted: a new planner clears the note on why a scene changed it. */
function settingChanged(row) {
  if (row.type === 'planner') ui.plannerNote.textContent = '';
}

/**
 * The planner made for a scene's layout: 1 for arms above the bar, 2 for two 2-link arms in its
 * plane, 3 for two 3-link arms in its plane, null otherwise. Only a suggestion when a scene is
 * picked; the core judges the scene.
 */
function plannerForLayout(scene) {
  if (!scene) return null;
  if (scene.armsLayer === 'above') return 1;
  const links = (n) => scene.arms.length === 2 && scene.arms.every((arm) => arm.links.length === n);
  if (links(2)) return 2;
  return links(3) ? 3 : null;
}

// What a scene that suggestPlanner switched for has, in words.
const layoutWords = Object.freeze({
  1: 'its arms above the bar',
  2: 'its arms in the bar\'s plane',
  3: 'two 3-link arms in the bar\'s plane',
});

/**
 * After a bundled scene is picked from the list: switches to the scene's planner (1, 2 or 3) when
 * another one is selected, and says so under the planner. Never on a link, a file or a new scene,
 * whose planner (or the user's) stays.
 */
function suggestPlanner() {
  const current = form.planner;
  const wanted = plannerForLayout(state.scene);
  if (!Object.hasOwn(layoutWords, current) || wanted === null || wanted === current) return;
  if (!ui.planner.querySelector(`option[value="${wanted}"]`)) return;
  if (form.trySet(form.plannerKey, wanted)) return;
  ui.plannerNote.textContent =
    `Planner ${wanted} selected: ${state.scene.name || 'this scene'} has ${layoutWords[wanted]}, Planner ${current} does not plan it.`;
}

function dropPlan() {
  const url = state.plan?.trajectory?.plotUrl;
  if (url) URL.revokeObjectURL(url);
  state.plan = null;
}

// ---- planning ----

let elapsedTimer = 0;

async function runPlan() {
  if (planner.running || !state.text || !form) return;
  const sceneText = state.text;
  const options = { ...form.options(), progress_interval_s: progressIntervalS };
  state.progressEvents = 0;
  // A new run replaces the last plan, whatever it ends with.
  dropPlan();
  state.planView = false;
  ui.body.dataset.planState = 'running';
  ui.progress.value = 0;
  ui.phase.textContent = 'starting';
  ui.outcome.textContent = '';
  ui.outcomeMessage.textContent = '';
  showPlanStats(ui, null);
  const started = performance.now();
  const showElapsed = () => { ui.elapsed.textContent = `${((performance.now() - started) / 1000).toFixed(1)} s`; };
  showElapsed();
  clearInterval(elapsedTimer);
  elapsedTimer = setInterval(showElapsed, 100);
  const running = planner.plan(sceneText, options, (fraction, phase) => {
    state.progressEvents += 1;
    ui.progress.value = fraction;
    ui.phase.textContent = phase;
  });
  updateControls();
  draw();
  const result = await running;
  clearInterval(elapsedTimer);
  showElapsed();
  const seconds = (performance.now() - started) / 1000;

  if (result.kind === 'plan') {
    const doc = parseJson(result.planText);
    if (!doc) {
      ui.outcome.textContent = 'error';
      ui.outcomeMessage.textContent = 'the planner returned a document that is not JSON';
    } else {
      let timed = { timeline: null, trajectory: null, error: null };
      const scene = drawable(parseJson(sceneText));
      if (doc.status === 'solved' && scene) timed = timedPlan(scene, doc, result.trajectory);
      const { timeline, trajectory, error: trajectoryError } = timed;
      state.plan = { text: result.planText, doc, sceneText, timeline, trajectory, trajectoryError };
      ui.outcome.textContent = outcomeText(doc);
      showPlanStats(ui, doc);
      ui.outcomeMessage.textContent = doc.status === 'solved' ? '' : String(doc.message ?? '');
      if (doc.status === 'solved') ui.progress.value = 1;
      ui.phase.textContent = doc.status === 'solved' ? 'done' : doc.status;
      if (timeline && state.text === sceneText) {
        state.planView = true;
        player.load(timeline);
        // Space now plays the plan rather than pressing Plan again.
        if (document.activeElement === ui.plan || document.activeElement === document.body) {
          ui.play.focus();
        }
      }
    }
  } else if (result.kind === 'stopped') {
    ui.outcome.textContent = `cancelled after ${seconds.toFixed(2)} s, 0 regrasps`;
    ui.outcomeMessage.textContent = PlannerWorker.canShareFlag()
      ? 'The planner did not stop within 1 s of the cancel, so its worker was terminated.'
      : 'The page is not cross-origin isolated, so cancel terminated the planner\'s worker.';
    ui.phase.textContent = 'cancelled';
  } else {
    ui.outcome.textContent = 'error';
    ui.outcomeMessage.textContent = result.message;
    ui.phase.textContent = 'error';
  }
  ui.body.dataset.planState = 'done';
  updateControls();
  draw();
}

// ---- opening scenes ----

async function fetchText(url) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.text();
}

/** Shows which document is open: a bundled scene's entry, or a placeholder naming its source. */
function showSource(file, label) {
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

async function openBundled(file) {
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

async function chooseBundled(file) {
  if (await openBundled(file)) {
    window.history.replaceState(null, '', pageUrl({ scene: file.replace(/\.json$/, '') }));
    suggestPlanner();
  }
}

function openNew() {
  showSource(null, '(new scene)');
  setDocument(sceneToText(newScene()), 'new scene');
  window.history.replaceState(null, '', pageUrl({}));
}

// The core reads at most 16 MiB; one byte more lets it say that a longer file is too long.
const readLimit = 16 * 1024 * 1024 + 1;

async function openFile(file) {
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
    ui.messages.replaceChildren(
      ...report.errors.map((m) => element('li', m, 'error')),
      ...report.warnings.map((m) => element('li', `warning: ${m}`, 'warning')),
    );
    const n = report.errors.length;
    setStatus(`${file.name}: not opened, invalid scene (${n} error${n === 1 ? '' : 's'})`, 'error');
    return;
  }
  showSource(null, file.name);
  setDocument(text, file.name);
  window.history.replaceState(null, '', pageUrl({}));
}

function saveFile() {
  if (!state.text) return;
  const name = `${fileStem(state.scene?.name ?? state.source)}.json`;
  download(name, 'application/json', state.text);
  setStatus(`Saved the scene as ${name}`, 'ok');
}

// ---- sharing ----

async function linkCodec() {
  try {
    return await import('./link.js');
  } catch (error) {
    throw new Error(`the link codec (link.js) cannot be loaded: ${error.message}`);
  }
}

async function copyLink() {
  let link;
  try {
    const { encodeLink } = await linkCodec();
    link = encodeLink(state.text, form.linkSettingsText(), window.location.origin + window.location.pathname);
  } catch (error) {
    setStatus(`Cannot make a link: ${error.message}`, 'error');
    return;
  }
  ui.linkOutput.value = link;
  try {
    if (!navigator.clipboard?.writeText) throw new Error('no clipboard');
    await navigator.clipboard.writeText(link);
    setStatus(`Link copied to the clipboard (${link.length} characters)`, 'ok');
  } catch {
    setStatus(`Link below, not copied: the clipboard is not available here (${link.length} characters)`, 'ok');
  }
  ui.linkOutput.select();
}

/** Opens the scene and settings of a #scene= fragment; throws with what is wrong. */
async function openLink(fragment) {
  const { decodeLink } = await linkCodec();
  const { sceneText, settingsText } = await decodeLink(fragment);
  const report = JSON.parse(state.api.validateScene(sceneText));
  if (!report.valid) {
    throw new Error(`the link's scene is invalid: ${report.errors.join('; ')}`);
  }
  form.fromLink(settingsText);
  form.show(ui.extraOptions);
  showSource(null, '(from a link)');
  setDocument(sceneText, 'link');
  const name = report.name || 'scene';
  setStatus(`${name}: opened from the link`, 'ok');
}

async function openFromFragment() {
  try {
    await openLink(window.location.hash);
    return true;
  } catch (error) {
    const first = state.scenes[0];
    if (first) await openBundled(first.file);
    setStatus(`Cannot open the link: ${error.message}`, 'error');
    return false;
  }
}

// ---- keyboard ----

function toggleHelp(open = ui.helpOverlay.hidden) {
  ui.helpOverlay.hidden = !open;
  ui.help.setAttribute('aria-expanded', String(open));
  if (open) ui.helpClose.focus();
  else ui.help.focus();
}

/** A player action shows the plan on the canvas. */
function watch(action) {
  if (!player.timeline) return;
  state.planView = true;
  action();
  draw();
}

// ---- the parts that need the functions above ----

const editor = new Editor(ui.canvas, {
  scene: () => state.scene,
  doc: () => state.doc,
  view: currentView,
  config: () => state.config,
  selected: () => state.selected,
  select: selectObstacle,
  begin: () => state.text,
  live: () => documentChanged(false),
  end: (before) => recordEdit(before),
  commit,
  planView: () => state.planView,
  leavePlanView,
  redraw: () => draw(),
  toolChanged,
});

const panel = new ScenePanel(ui.scenePanel, {
  doc: () => state.doc,
  scene: () => state.scene,
  selected: () => state.selected,
  tryEdit,
  begin: () => state.text,
  live: () => {
    leavePlanView();
    documentChanged(false);
  },
  end: (before) => recordEdit(before),
  flipElbow: (config, i) => {
    const arm = state.scene?.arms[i];
    if (!arm) return;
    leavePlanView();
    commit((doc) => {
      doc[config].arms[i] = flipElbow(arm.base, arm.links, doc[config].arms[i], arm.limits)
        .map((q) => roundTo(q, 6));
    });
  },
});

const player = new Player(ui, () => {
  if (state.planView) draw();
});

// ---- the hook for tests ----

window.dualarmPage = Object.freeze({
  sceneText: () => state.text,
  settings: () => form?.settings() ?? {},
  planText: () => state.plan?.text ?? null,
  progressEvents: () => state.progressEvents,
  worldToClient: (x, y) => {
    const view = currentView();
    if (!view) return null;
    const [px, py] = view.toCanvas([x, y]);
    const r = ui.canvas.getBoundingClientRect();
    return { x: r.left + px, y: r.top + py };
  },
  frame: () => player.time,
  duration: () => player.duration,
  clock: () => player.timeline?.clock ?? (player.timeline ? 'plan' : null),
  configuration: () => (player.timeline ? configAt(player.timeline, player.time) : null),
  trajectoryText: () => state.plan?.trajectory?.json ?? null,
});

// ---- start ----

function wire() {
  ui.select.addEventListener('change', () => {
    if (ui.select.value) chooseBundled(ui.select.value);
  });
  ui.newScene.addEventListener('click', openNew);
  ui.openFile.addEventListener('change', () => {
    const [file] = ui.openFile.files;
    if (file) openFile(file);
    ui.openFile.value = '';
  });
  ui.saveFile.addEventListener('click', saveFile);
  ui.undo.addEventListener('click', undo);
  ui.redo.addEventListener('click', redo);
  ui.help.addEventListener('click', () => toggleHelp());
  ui.helpClose.addEventListener('click', () => toggleHelp(false));
  ui.helpOverlay.addEventListener('click', (e) => {
    if (e.target === ui.helpOverlay) toggleHelp(false);
  });
  ui.editStart.addEventListener('click', () => setEditedConfig('start'));
  ui.editGoal.addEventListener('click', () => setEditedConfig('goal'));
  ui.addRect.addEventListener('click', () => editor.setTool(editor.tool === 'rect' ? 'select' : 'rect'));
  ui.addPolygon.addEventListener('click', () => editor.setTool(editor.tool === 'polygon' ? 'select' : 'polygon'));
  ui.deleteObstacle.addEventListener('click', deleteSelected);
  ui.plan.addEventListener('click', runPlan);
  ui.cancel.addEventListener('click', () => planner.cancel());
  ui.showTrace.addEventListener('change', draw);
  // Using the player shows the plan: these run before the player's own handlers.
  const playerControls = [ui.play, ui.prev, ui.next, ui.scrub];
  for (const area of [ui.play.parentElement, ui.timeline]) {
    for (const type of ['click', 'input']) {
      area.addEventListener(type, (e) => {
        if (player.timeline && (playerControls.includes(e.target) || ui.timeline.contains(e.target))) {
          state.planView = true;
        }
      }, true);
    }
  }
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
  ui.copyLink.addEventListener('click', copyLink);
  document.addEventListener('keydown', keyboardHandler({
    helpOpen: () => !ui.helpOverlay.hidden,
    toggleHelp,
    scrub: ui.scrub,
    plan: runPlan,
    undo,
    redo,
    save: saveFile,
    escape: () => {
      if (!editor.cancelTool()) selectObstacle(-1);
    },
    closePolygon: () => editor.closePolygon(),
    dropLastVertex: () => editor.dropLastVertex(),
    deleteSelected,
    toggleTool: (tool) => editor.setTool(editor.tool === tool ? 'select' : tool),
    switchConfig: () => setEditedConfig(state.config === 'start' ? 'goal' : 'start'),
    player: (action) => watch(() => {
      if (action === 'end') player.seek(player.duration);
      else if (action === 'home') player.seek(0);
      else player[action]();
    }),
  }));
  window.addEventListener('hashchange', () => {
    if (window.location.hash.startsWith(fragmentKey)) openFromFragment();
  });
  new ResizeObserver(() => draw()).observe(ui.canvas);
}

async function main() {
  wire();
  try {
    const { default: createDualarm } = await import('./wasm/dualarm.mjs');
    state.api = await createDualarm();
  } catch (error) {
    setStatus(`Cannot load the wasm module (wasm/dualarm.mjs): ${error.message}`, 'error');
    return;
  }
  ui.version.textContent = state.api.version();
  try {
    form = new SettingsForm(document, state.api, {
      choiceLabel: (row, value) => (row.type === 'planner' ? plannerLabel(value) : String(value)),
      changed: settingChanged,
    });
  } catch (error) {
    setStatus(`Cannot build the plan settings from the wasm module: ${error.message}`, 'error');
    return;
  }
  form.show(ui.extraOptions);
  planner.start();

  try {
    state.scenes = JSON.parse(await fetchText('scenes/index.json')).scenes;
  } catch (error) {
    setStatus(`Cannot list the bundled scenes: ${error.message}`, 'error');
    return;
  }
  ui.select.replaceChildren(...state.scenes.map((s) => {
    const option = element('option', s.name);
    option.value = s.file;
    option.title = s.description;
    return option;
  }));
  ui.select.disabled = false;

  if (window.location.hash.startsWith(fragmentKey)) {
    await openFromFragment();
  } else if (state.scenes.length === 0) {
    openNew();
    setStatus('No bundled scenes (the scenes/ folder is empty): a new scene is open', 'error');
  } else {
    const wanted = new URL(window.location.href).searchParams.get('scene');
    const initial = state.scenes.find((s) => s.file === `${wanted}.json`) ?? state.scenes[0];
    if (!(await openBundled(initial.file))) openNew();
  }
  if (!state.text) openNew();
  updateControls();
  ui.body.dataset.ready = 'true';
}

main();
