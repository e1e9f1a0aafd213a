// The page's shared state: its elements by role, what it has open, and the parts app.js makes at
// start-up (the editor, the panel, the player, the settings form and the planner's worker).

import { History } from './history.js';

const $ = (id) => document.getElementById(id);

export const ui = {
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

export const state = {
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
  plan: null,         // {text, doc, sceneText, timeline, trajectory}: the last plan (see planning.js)
  planView: false,    // the canvas shows the plan rather than start and goal
  progressEvents: 0,
  refreshPending: false,
};

// The page's parts, made by app.js before anything runs; the modules reach each other's through it.
export const parts = {
  editor: null,
  panel: null,
  player: null,
  form: null,         // the plan settings, built from the core's table of options once it is loaded
  planner: null,
};

export function setStatus(text, kind) {
  ui.status.textContent = text;
  ui.status.className = kind;
}

export function element(tag, text, className) {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

export function parseJson(text) {
  try {
    return JSON.parse(text);
  } catch {
    return null;
  }
}

/** The core's errors and warnings of a scene in the message list. */
export function showMessages({ errors, warnings }) {
  ui.messages.replaceChildren(
    ...errors.map((m) => element('li', m, 'error')),
    ...warnings.map((m) => element('li', `warning: ${m}`, 'warning')),
  );
}

/** The last plan when it is of the scene open now, else null. */
export function currentPlan() {
  return state.plan && state.plan.sceneText === state.text ? state.plan : null;
}
