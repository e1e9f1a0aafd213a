// The planner page: edit a scene, plan in a worker, watch the plan on its trajectory's clock,
// share a link. Every question about a scene or the settings is the core's (validateScene,
// readPlanOptions, plan, renderSvg, trajectoryFiles); this file keeps the
// document, its history and the page's state, and wires the controls.

import { drawPicture, fitView } from './draw.js';
import { Editor } from './editor.js';
import { roundTo } from './geometry.js';
import { History } from './history.js';
import { flipElbow, graspPoint } from './kinematics.js';
import { ScenePanel, typedNumber } from './panel.js';
import { Player } from './player.js';
import { PlannerWorker } from './planner.js';
import { planFigures } from './stats.js';
import { collidingBodies, drawable, newErrors, newScene, sceneToText } from './scene.js';
import { bodiesAt, configAt, heldGrasps, planTimeline } from './timeline.js';
import { trajectorySummary, trajectoryTimeline } from './trajectory.js';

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
  grid: $('grid-input'),
  timeLimit: $('time-limit-input'),
  seed: $('seed-input'),
  cgraspCells: $('cgrasp-cells-input'),
  cgraspDegrees: $('cgrasp-step-degrees'),
  maxJumpPoints: $('max-jump-points-input'),
  closenessIncrements: $('closeness-increments-input'),
  successorOrder: $('successor-order-select'),
  escapeAttempts: $('escape-attempts-input'),
  walkProbability: $('walk-probability-input'),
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

// The settings the page shows. Time limit and seed apply to every planner; the others to one
// planner each, and only the selected planner's are sent and written into links. The values are
// the core's defaults (read from it at start), these only until then.
const defaultFields = Object.freeze({
  planner: 1, grid: Object.freeze([128, 128, 120]), time_limit_s: 60, seed: 1,
  cgrasp_cells_per_turn: 120, max_jump_points: 30, closeness_increments: 3,
  successor_order: 'goal_then_size', escape_attempts: 16, walk_probability: 0.8,
});
const sharedKeys = ['planner', 'time_limit_s', 'seed'];
const plannerKeys = Object.freeze({
  1: ['grid'],
  2: ['cgrasp_cells_per_turn', 'max_jump_points', 'closeness_increments', 'successor_order'],
  3: ['escape_attempts', 'walk_probability'],
});
const fieldKeys = Object.keys(defaultFields);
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
  fields: structuredClone(defaultFields),  // every setting's last valid value, of every planner
  extraOptions: {},   // other plan options a link carried, kept and passed on
  plan: null,         // {text, doc, sceneText, timeline, trajectory}: the last plan (see showPlan)
  planView: false,    // the canvas shows the plan rather than start and goal
  progressEvents: 0,
  refreshPending: false,
};

const planner = new PlannerWorker(new URL('./worker.js', import.meta.url));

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

function poseOf(scene, config, look) {
  const bodies = bodiesAt(scene, config);
  return {
    ...look,
    arms: bodies.arms,
    bar: bodies.bar,
    grasps: scene.object.grasp.map((g) => graspPoint(g, config.object)),
  };
}

function redOf(which) {
  const links = [new Set(), new Set()];
  let bar = false;
  for (const body of state.red) {
    if (body.config !== which) continue;
    if (body.kind === 'link') links[body.arm].add(body.link);
    if (body.kind === 'bar') bar = true;
  }
  return { links, bar };
}

function picture() {
  const { scene } = state;
  if (!scene) return null;
  const plan = currentPlan();
  if (state.planView && plan?.timeline) {
    const t = player.time;
    const config = configAt(plan.timeline, t);
    const poses = [{ ...poseOf(scene, scene.goal, { alpha: 0.25, dashed: true }), arms: [] }];
    if (config) {
      poses.push({ ...poseOf(scene, config, { alpha: 1, dashed: false }), tag: '' });
    }
    const held = config ? heldGrasps(plan.timeline, config.segment).map(({ arm, grasp }) => ({
      arm, at: graspPoint(scene.object.grasp[grasp], config.object),
    })) : [];
    const trace = ui.showTrace.checked ? plan.timeline.trace.filter((m) => m.time <= t).map((m) => m.bar) : [];
    return { scene, poses, red: null, selected: state.selected, handles: [], trace, held };
  }
  const red = { obstacles: new Set(), wall: false };
  for (const body of state.red) {
    if (body.kind === 'obstacle') red.obstacles.add(body.index);
    if (body.kind === 'wall') red.wall = true;
  }
  // The configuration being edited is drawn on top and in full; the other one faded.
  const order = state.config === 'start' ? ['goal', 'start'] : ['start', 'goal'];
  const poses = order.map((which) => ({
    ...poseOf(scene, scene[which], { alpha: which === state.config ? 1 : 0.35, dashed: which === 'goal' }),
    tag: which,
    red: redOf(which),
  }));
  const preview = editor.preview();
  return {
    scene,
    poses,
    red,
    selected: state.selected,
    handles: editor.handles(),
    preview: preview?.points ?? null,
    previewClosed: preview?.closed ?? false,
    trace: [],
    held: [],
  };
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
  showTrajectory(plan);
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

function readPlanOptions(text) {
  if (typeof state.api.readPlanOptions !== 'function') {
    throw new Error('this build of the wasm module cannot read plan options (no readPlanOptions)');
  }
  return JSON.parse(state.api.readPlanOptions(text));
}

/** The planners the module accepts, by asking it about each number. */
function availablePlanners() {
  if (typeof state.api.readPlanOptions !== 'function') return [1];
  const accepted = [];
  for (let n = 1; n <= 9; ++n) {
    try {
      state.api.readPlanOptions(JSON.stringify({ planner: n }));
      accepted.push(n);
    } catch {
      // not in this build
    }
  }
  return accepted.length ? accepted : [1];
}

/** The settings that apply to the fields' planner: what is sent, linked and returned by the hook. */
function settingsOf(fields) {
  const keys = [...sharedKeys, ...(plannerKeys[fields.planner] ?? [])];
  return Object.fromEntries(keys.map((key) => [key, structuredClone(fields[key])]));
}

/** The plan options the fields give: the link's other options, then the settings shown. */
function optionsOf(fields) {
  return { ...state.extraOptions, ...settingsOf(fields) };
}

/** The fields' values from the core's reading of an options document (its defaults for the rest). */
function fieldsFrom(normalized) {
  return Object.fromEntries(fieldKeys.map((key) =>
    [key, structuredClone(normalized[key] ?? defaultFields[key])]));
}

function plannerLabel(n) {
  return plannerNames[n] ? `${n} — ${plannerNames[n]}` : String(n);
}

/** "3° a cell": the C_grasp step that a count of cells per turn gives. */
function cgraspDegrees(cells) {
  return Number.isInteger(cells) && cells > 0 ? `${roundTo(360 / cells, 3)}° a cell` : '';
}

// Each settings field: the key it sets, how its text is read and how a value is written into it.
function settingFields() {
  const number = { parse: typedNumber, show: String };
  return [
    { input: ui.planner, key: 'planner', parse: Number, show: String },
    { input: ui.grid, key: 'grid', parse: parseGrid, show: (v) => v.join('x') },
    { input: ui.timeLimit, key: 'time_limit_s', ...number },
    { input: ui.seed, key: 'seed', parse: parseSeed, show: String },
    { input: ui.cgraspCells, key: 'cgrasp_cells_per_turn', ...number },
    { input: ui.maxJumpPoints, key: 'max_jump_points', ...number },
    { input: ui.closenessIncrements, key: 'closeness_increments', ...number },
    { input: ui.successorOrder, key: 'successor_order', parse: String, show: String },
    { input: ui.escapeAttempts, key: 'escape_attempts', ...number },
    { input: ui.walkProbability, key: 'walk_probability', ...number },
  ];
}

/** Shows the selected planner's own settings and hides the other planners'. */
function showPlannerFields() {
  const planner = String(state.fields.planner);
  for (const element of document.querySelectorAll('[data-planner]')) {
    element.hidden = element.dataset.planner !== planner;
  }
}

function showSettings() {
  for (const { input, key, show } of settingFields()) {
    input.value = show(state.fields[key]);
    fieldMessage(input, '');
  }
  ui.cgraspDegrees.textContent = cgraspDegrees(state.fields.cgrasp_cells_per_turn);
  showPlannerFields();
  const extra = Object.keys(state.extraOptions);
  ui.extraOptions.hidden = extra.length === 0;
  ui.extraOptions.textContent = extra.length ? `Also from the link: ${JSON.stringify(state.extraOptions)}` : '';
}

function fieldMessage(input, text) {
  const message = input.parentElement.querySelector('.field-error');
  input.classList.toggle('invalid', text !== '');
  if (text) input.setAttribute('aria-invalid', 'true');
  else input.removeAttribute('aria-invalid');
  if (message) message.textContent = text;
}

/** The grid as typed: "NXxNYxNTHETA" (the CLI's --grid); the core judges the numbers. */
function parseGrid(text) {
  const m = /^\s*(\d+)\s*[xX×]\s*(\d+)\s*[xX×]\s*(\d+)\s*$/.exec(text);
  if (!m) throw new Error(`grid: must be NXxNYxNTHETA, such as 128x128x120 (got '${text}')`);
  return [Number(m[1]), Number(m[2]), Number(m[3])];
}

function parseSeed(text) {
  const t = text.trim();
  if (/^\d+$/.test(t) && !Number.isSafeInteger(Number(t))) {
    throw new Error(`seed: the page takes seeds up to 2^53 - 1 = ${Number.MAX_SAFE_INTEGER} (got ${t})`);
  }
  return typedNumber(t);
}

/**
 * A settings field changed: the core reads the options the page would send with it; a refused
 * value keeps the last valid one (a refused planner goes back to it in the list).
 */
function settingChanged(input) {
  const field = settingFields().find((f) => f.input === input);
  let candidate;
  try {
    candidate = { ...state.fields, [field.key]: field.parse(input.value) };
    readPlanOptions(JSON.stringify(optionsOf(candidate)));
  } catch (error) {
    fieldMessage(input, `${error.message}; keeping the last valid value`);
    if (input.tagName === 'SELECT') input.value = field.show(state.fields[field.key]);
    return;
  }
  state.fields = candidate;
  fieldMessage(input, '');
  if (field.key === 'planner') {
    ui.plannerNote.textContent = '';
    showPlannerFields();
  }
  if (field.key === 'cgrasp_cells_per_turn') ui.cgraspDegrees.textContent = cgraspDegrees(candidate[field.key]);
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
  const current = state.fields.planner;
  const wanted = plannerForLayout(state.scene);
  if (!Object.hasOwn(layoutWords, current) || wanted === null || wanted === current) return;
  if (!ui.planner.querySelector(`option[value="${wanted}"]`)) return;
  const candidate = { ...state.fields, planner: wanted };
  try {
    readPlanOptions(JSON.stringify(optionsOf(candidate)));
  } catch {
    return;
  }
  state.fields = candidate;
  ui.planner.value = String(wanted);
  fieldMessage(ui.planner, '');
  showPlannerFields();
  ui.plannerNote.textContent =
    `Planner ${wanted} selected: ${state.scene.name || 'this scene'} has ${layoutWords[wanted]}, Planner ${current} does not plan it.`;
}

// ---- the trajectory ----

const trajectoryPrompt = 'A solved plan\'s timed trajectory appears here.';
const planClock = 'The animation runs on the plan\'s own clock instead: each step at its slowest ' +
  'joint\'s top speed, accelerations left out.';

/**
 * The player's timeline of a solved plan: its trajectory's (the JSON of the worker's trajectoryFiles)
 * when there is one, else planTimeline's max-velocity clock, with the reason in `error`.
 * Returns {timeline, trajectory: {json, csv, svg, ms, plotUrl} or null, error}.
 */
function timedPlan(scene, doc, exported) {
  const fallback = () => planTimeline(scene, doc);
  if (!exported) return { timeline: fallback(), trajectory: null, error: 'the worker computed no trajectory' };
  if (exported.error !== null || exported.json === null) {
    return { timeline: fallback(), trajectory: null, error: exported.error ?? 'no trajectory' };
  }
  let timeline;
  try {
    const parsed = parseJson(exported.json);
    if (!parsed) throw new Error('the core returned a trajectory that is not JSON');
    timeline = trajectoryTimeline(scene, parsed);
  } catch (error) {
    return { timeline: fallback(), trajectory: null, error: error.message };
  }
  // The plot: an <img> of a Blob URL, so that nothing of the SVG runs or reaches the page's DOM.
  const plotUrl = exported.svg !== null
    ? URL.createObjectURL(new Blob([exported.svg], { type: 'image/svg+xml' })) : null;
  return { timeline, trajectory: { ...exported, plotUrl }, error: null };
}

function dropPlan() {
  const url = state.plan?.trajectory?.plotUrl;
  if (url) URL.revokeObjectURL(url);
  state.plan = null;
}

/** The plot's <img>, made only while there is a plot to show (the page holds no image otherwise). */
function showPlot(url) {
  let image = document.getElementById('trajectory-plot-image');
  if (url && !image) {
    image = document.createElement('img');
    image.id = 'trajectory-plot-image';
    image.alt = 'Each joint\'s position and velocity over time, its limits dashed, the grip events marked';
    ui.trajectoryPlot.prepend(image);
  }
  if (url && image.getAttribute('src') !== url) image.src = url;
  if (!url) image?.remove();
  ui.trajectoryPlot.hidden = !url;
}

/** The trajectory panel for the current plan: duration and rate, the plot, or what went wrong. */
function showTrajectory(plan) {
  const { trajectory = null, trajectoryError = null, timeline = null } = plan ?? {};
  showPlot(trajectory?.plotUrl ?? null);
  let summary = '';
  let message = trajectoryPrompt;
  let kind = 'muted';
  if (plan && trajectory) {
    summary = trajectorySummary(timeline);
    message = '';
  } else if (plan && timeline) {
    message = `No trajectory: ${trajectoryError}. ${planClock}`;
    kind = 'error';
  } else if (plan) {
    message = plan.doc?.status === 'solved' ? '' : 'No trajectory: the plan is not solved.';
  }
  ui.trajectorySummary.textContent = summary;
  ui.trajectoryMessage.textContent = message;
  ui.trajectoryMessage.className = kind;
}

// ---- planning ----

let elapsedTimer = 0;

/** The plan's figures under the outcome (Planner 2's graph, Planner 3's search), or nothing. */
function showPlanStats(plan) {
  const { caption, rows } = planFigures(plan);
  ui.planStats.caption.textContent = caption;
  ui.planStats.tBodies[0].replaceChildren(...rows.map(([label, value]) => {
    const tr = element('tr');
    const th = element('th', label);
    th.scope = 'row';
    tr.append(th, element('td', value));
    return tr;
  }));
  ui.planStats.hidden = rows.length === 0;
}

function outcomeText(plan) {
  const seconds = (Number(plan.stats?.time_ms) || 0) / 1000;
  const regrasps = Number(plan.stats?.regrasps) || 0;
  return `${plan.status} in ${seconds.toFixed(2)} s, ${regrasps} regrasp${regrasps === 1 ? '' : 's'}`;
}

async function runPlan() {
  if (planner.running || !state.text) return;
  const sceneText = state.text;
  const options = { ...optionsOf(state.fields), progress_interval_s: progressIntervalS };
  state.progressEvents = 0;
  // A new run replaces the last plan, whatever it ends with.
  dropPlan();
  state.planView = false;
  ui.body.dataset.planState = 'running';
  ui.progress.value = 0;
  ui.phase.textContent = 'starting';
  ui.outcome.textContent = '';
  ui.outcomeMessage.textContent = '';
  showPlanStats(null);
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
      showPlanStats(doc);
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

function linkSettingsText() {
  return JSON.stringify({ ...settingsOf(state.fields), ...state.extraOptions });
}

async function copyLink() {
  let link;
  try {
    const { encodeLink } = await linkCodec();
    link = encodeLink(state.text, linkSettingsText(), window.location.origin + window.location.pathname);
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

/**
 * The settings of a link: the core reads them, the page keeps those it has fields for (of every
 * planner: another planner's wait in its hidden fields) and passes the rest on.
 */
function settingsFromLink(settingsText) {
  const normalized = readPlanOptions(settingsText);
  const given = parseJson(settingsText) ?? {};
  const fields = fieldsFrom({ ...normalized, ...given });
  if (!Number.isSafeInteger(fields.seed)) {
    throw new Error(`seed: the page takes seeds up to 2^53 - 1 = ${Number.MAX_SAFE_INTEGER}; this link's is larger`);
  }
  const extra = {};
  for (const [k, v] of Object.entries(given)) if (!fieldKeys.includes(k)) extra[k] = v;
  return { fields, extra };
}

/** Opens the scene and settings of a #scene= fragment; throws with what is wrong. */
async function openLink(fragment) {
  const { decodeLink } = await linkCodec();
  const { sceneText, settingsText } = await decodeLink(fragment);
  const report = JSON.parse(state.api.validateScene(sceneText));
  if (!report.valid) {
    throw new Error(`the link's scene is invalid: ${report.errors.join('; ')}`);
  }
  const { fields, extra } = settingsFromLink(settingsText);
  state.fields = fields;
  state.extraOptions = extra;
  showSettings();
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

// Fields take their own keys; the scrub slider leaves Space and the arrows to the player.
function typing(target) {
  if (!(target instanceof HTMLElement) || target === ui.scrub) return false;
  if (target.isContentEditable || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT') return true;
  return target.tagName === 'INPUT' && !['checkbox', 'button', 'file'].includes(target.type);
}

const pressable = (target) => target instanceof HTMLButtonElement ||
  (target instanceof HTMLInputElement && ['checkbox', 'file'].includes(target.type));

function toggleHelp(open = ui.helpOverlay.hidden) {
  ui.helpOverlay.hidden = !open;
  ui.help.setAttribute('aria-expanded', String(open));
  if (open) ui.helpClose.focus();
  else ui.help.focus();
}

function keydown(e) {
  const mod = e.ctrlKey || e.metaKey;
  const key = e.key;
  if (!ui.helpOverlay.hidden) {
    if (key === 'Escape' || key === '?') {
      e.preventDefault();
      toggleHelp(false);
    }
    return;
  }
  if (mod && key === 'Enter') {
    e.preventDefault();
    runPlan();
    return;
  }
  if (typing(e.target)) {
    if (key === 'Escape') e.target.blur();
    return;
  }
  // A focused button or checkbox takes Space and Enter itself.
  if (pressable(e.target) && (key === ' ' || key === 'Enter')) return;
  const lower = key.toLowerCase();
  let handled = true;
  if (mod && lower === 'z' && !e.shiftKey) undo();
  else if (mod && (lower === 'y' || (lower === 'z' && e.shiftKey))) redo();
  else if (mod && lower === 's') saveFile();
  else if (mod || e.altKey) handled = false;
  else if (key === '?') toggleHelp(true);
  else if (key === 'Escape') {
    if (!editor.cancelTool()) selectObstacle(-1);
  } else if (key === 'Enter') handled = editor.closePolygon();
  else if (key === 'Backspace' && editor.dropLastVertex()) handled = true;
  else if (key === 'Delete' || key === 'Backspace') deleteSelected();
  else if (lower === 'r') editor.setTool(editor.tool === 'rect' ? 'select' : 'rect');
  else if (lower === 'p') editor.setTool(editor.tool === 'polygon' ? 'select' : 'polygon');
  else if (lower === 'g') setEditedConfig(state.config === 'start' ? 'goal' : 'start');
  else if (key === ' ') watch(() => player.toggle());
  else if (key === 'ArrowRight') watch(() => player.nextEvent());
  else if (key === 'ArrowLeft') watch(() => player.previousEvent());
  else if (key === 'Home') watch(() => player.seek(0));
  else if (key === 'End') watch(() => player.seek(player.duration));
  else handled = false;
  if (handled) e.preventDefault();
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
  settings: () => settingsOf(state.fields),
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
  for (const { input } of settingFields()) input.addEventListener('change', () => settingChanged(input));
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
  document.addEventListener('keydown', keydown);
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
  ui.planner.replaceChildren(...availablePlanners().map((n) => {
    const option = element('option', plannerLabel(n));
    option.value = String(n);
    return option;
  }));
  try {
    state.fields = fieldsFrom(readPlanOptions(''));
  } catch {
    // an older module: the page's own copy of the defaults stays
  }
  showSettings();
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
