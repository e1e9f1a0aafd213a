// A plan run: the settings and the scene sent to the planner's worker, its progress and elapsed
// time as they come, and its outcome (a plan to watch, a cancel, or an error) when it ends.

import { PlannerWorker } from './planner.js';
import { outcomeText, showPlanStats, timedPlan } from './plan_view.js';
import { drawable } from './scene.js';
import { parseJson, parts, state, ui } from './page.js';
import { draw, updateControls } from './view.js';

// The page's own progress rate, sent beside the form's settings: short runs still report progress.
const progressRate = Object.freeze({ progress_interval_s: 0.02 });

let elapsedTimer = 0;

function dropPlan() {
  const url = state.plan?.trajectory?.plotUrl;
  if (url) URL.revokeObjectURL(url);
  state.plan = null;
}

/** Keeps a run's plan, timed on its trajectory, and shows its outcome; on the canvas if still current. */
function showPlan(result, sceneText) {
  const doc = parseJson(result.planText);
  if (!doc) {
    ui.outcome.textContent = 'error';
    ui.outcomeMessage.textContent = 'the planner returned a document that is not JSON';
    return;
  }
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
    parts.player.load(timeline);
    // Space now plays the plan rather than pressing Plan again.
    if (document.activeElement === ui.plan || document.activeElement === document.body) {
      ui.play.focus();
    }
  }
}

export async function runPlan() {
  const { form, planner } = parts;
  if (planner.running || !state.text || !form) return;
  const sceneText = state.text;
  const options = { ...form.options(), ...progressRate };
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
    showPlan(result, sceneText);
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
