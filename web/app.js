// The planner page: edit a scene, plan in a worker, watch the plan on its trajectory's clock,
// share a link. Every question about a scene or the settings is the core's (validateScene,
// readPlanOptions, plan, renderSvg, trajectoryFiles); this file makes the page's parts, wires the
// controls and starts the page.

import { Editor } from './editor.js';
import { roundTo } from './geometry.js';
import { keyboardHandler } from './keyboard.js';
import { flipElbow } from './kinematics.js';
import { ScenePanel } from './panel.js';
import { Player } from './player.js';
import { PlannerWorker } from './planner.js';
import { SettingsForm } from './settings_form.js';
import { configAt } from './timeline.js';
import { commit, deleteSelected, documentChanged, recordEdit, redo, tryEdit, undo } from './document.js';
import { chooseBundled, fetchText, openBundled, openFile, openNew, saveFile, wireDownloads } from './files.js';
import { element, parts, setStatus, state, ui } from './page.js';
import { plannerLabel, settingChanged } from './planner_choice.js';
import { runPlan } from './planning.js';
import { copyLink, fragmentKey, openFromFragment } from './share.js';
import {
  currentView, draw, leavePlanView, selectObstacle, setEditedConfig, toolChanged, updateControls, watch,
} from './view.js';

// ---- the parts ----

parts.planner = new PlannerWorker(new URL('./worker.js', import.meta.url));

parts.editor = new Editor(ui.canvas, {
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

parts.panel = new ScenePanel(ui.scenePanel, {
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

parts.player = new Player(ui, () => {
  if (state.planView) draw();
});

// ---- the hook for tests ----

window.dualarmPage = Object.freeze({
  sceneText: () => state.text,
  settings: () => parts.form?.settings() ?? {},
  planText: () => state.plan?.text ?? null,
  progressEvents: () => state.progressEvents,
  worldToClient: (x, y) => {
    const view = currentView();
    if (!view) return null;
    const [px, py] = view.toCanvas([x, y]);
    const r = ui.canvas.getBoundingClientRect();
    return { x: r.left + px, y: r.top + py };
  },
  frame: () => parts.player.time,
  duration: () => parts.player.duration,
  clock: () => parts.player.timeline?.clock ?? (parts.player.timeline ? 'plan' : null),
  configuration: () => (parts.player.timeline ? configAt(parts.player.timeline, parts.player.time) : null),
  trajectoryText: () => state.plan?.trajectory?.json ?? null,
});

// ---- start ----

function toggleHelp(open = ui.helpOverlay.hidden) {
  ui.helpOverlay.hidden = !open;
  ui.help.setAttribute('aria-expanded', String(open));
  if (open) ui.helpClose.focus();
  else ui.help.focus();
}

function wire() {
  const { editor, player, planner } = parts;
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
  wireDownloads();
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
    parts.form = new SettingsForm(document, state.api, {
      choiceLabel: (row, value) => (row.type === 'planner' ? plannerLabel(value) : String(value)),
      changed: settingChanged,
    });
  } catch (error) {
    setStatus(`Cannot build the plan settings from the wasm module: ${error.message}`, 'error');
    return;
  }
  parts.form.show(ui.extraOptions);
  parts.planner.start();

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
