// What the canvas and the controls show: the picture (start and goal, or the plan at the player's
// time), the legend, which buttons are enabled, and the switches between editing and watching.

import { drawPicture, fitView } from './draw.js';
import { scenePicture } from './picture.js';
import { showTrajectory } from './plan_view.js';
import { currentPlan, element, parts, state, ui } from './page.js';

function picture() {
  const plan = currentPlan();
  const { editor, player } = parts;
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
export function currentView() {
  if (!state.scene) return null;
  return fitView(state.scene.workspace, ui.canvas.clientWidth, ui.canvas.clientHeight);
}

export function draw() {
  if (!state.api) return;
  drawPicture(ui.canvas, picture());
}

export function showLegend() {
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

export function updateControls() {
  const { player, planner } = parts;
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

export function toolChanged(tool) {
  ui.addRect.setAttribute('aria-pressed', String(tool === 'rect'));
  ui.addPolygon.setAttribute('aria-pressed', String(tool === 'polygon'));
  ui.toolHint.textContent = {
    rect: 'drag a box on the canvas; Escape cancels',
    polygon: 'click the vertices; double-click or Enter closes; Backspace takes one back; Escape cancels',
    select: '',
  }[tool];
}

export function selectObstacle(index) {
  if (state.selected === index) return;
  state.selected = index;
  parts.panel.render();
  updateControls();
  draw();
}

export function leavePlanView() {
  if (!state.planView) return;
  state.planView = false;
  parts.player.pause();
  draw();
}

export function setEditedConfig(config) {
  state.config = config;
  ui.editStart.setAttribute('aria-pressed', String(config === 'start'));
  ui.editGoal.setAttribute('aria-pressed', String(config === 'goal'));
  leavePlanView();
  draw();
}

/** A player action shows the plan on the canvas. */
export function watch(action) {
  if (!parts.player.timeline) return;
  state.planView = true;
  action();
  draw();
}
