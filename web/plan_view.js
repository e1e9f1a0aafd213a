// The plan view's panels: the outcome line, the plan's figures, and the trajectory panel (its
// summary, its plot, or why there is none), with the timeline the player runs a solved plan on.

import { planFigures } from './stats.js';
import { planTimeline } from './timeline.js';
import { trajectorySummary, trajectoryTimeline } from './trajectory.js';

const trajectoryPrompt = 'A solved plan\'s timed trajectory appears here.';
const planClock = 'The animation runs on the plan\'s own clock instead: each step at its slowest ' +
  'joint\'s top speed, accelerations left out.';

/**
 * The player's timeline of a solved plan: its trajectory's (the JSON of the worker's trajectoryFiles)
 * when there is one, else planTimeline's max-velocity clock, with the reason in `error`.
 * Returns {timeline, trajectory: {json, csv, svg, ms, plotUrl} or null, error}.
 */
export function timedPlan(scene, doc, exported) {
  const fallback = () => planTimeline(scene, doc);
  if (!exported) return { timeline: fallback(), trajectory: null, error: 'the worker computed no trajectory' };
  if (exported.error !== null || exported.json === null) {
    return { timeline: fallback(), trajectory: null, error: exported.error ?? 'no trajectory' };
  }
  let timeline;
  try {
    let parsed;
    try {
      parsed = JSON.parse(exported.json);
    } catch {
      throw new Error('the core returned a trajectory that is not JSON');
    }
    timeline = trajectoryTimeline(scene, parsed);
  } catch (error) {
    return { timeline: fallback(), trajectory: null, error: error.message };
  }
  // The plot: an <img> of a Blob URL, so that nothing of the SVG runs or reaches the page's DOM.
  const plotUrl = exported.svg !== null
    ? URL.createObjectURL(new Blob([exported.svg], { type: 'image/svg+xml' })) : null;
  return { timeline, trajectory: { ...exported, plotUrl }, error: null };
}

/** The plot's <img>, made only while there is a plot to show (the page holds no image otherwise). */
function showPlot(ui, url) {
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
export function showTrajectory(ui, plan) {
  const { trajectory = null, trajectoryError = null, timeline = null } = plan ?? {};
  showPlot(ui, trajectory?.plotUrl ?? null);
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

/** The plan's figures under the outcome (Planner 2's graph, Planner 3's search), or nothing. */
export function showPlanStats(ui, plan) {
  const { caption, rows } = planFigures(plan);
  ui.planStats.caption.textContent = caption;
  ui.planStats.tBodies[0].replaceChildren(...rows.map(([label, value]) => {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.textContent = label;
    th.scope = 'row';
    const td = document.createElement('td');
    td.textContent = value;
    tr.append(th, td);
    return tr;
  }));
  ui.planStats.hidden = rows.length === 0;
}

/** "solved in 1.20 s, 2 regrasps": the outcome line of a plan. */
export function outcomeText(plan) {
  const seconds = (Number(plan.stats?.time_ms) || 0) / 1000;
  const regrasps = Number(plan.stats?.regrasps) || 0;
  return `${plan.status} in ${seconds.toFixed(2)} s, ${regrasps} regrasp${regrasps === 1 ? '' : 's'}`;
}
