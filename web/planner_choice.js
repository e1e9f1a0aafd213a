// The planner list's words and the planner a picked scene's layout suggests (1 for arms above the
// bar, 2 or 3 for two 2-link or 3-link arms in its plane); the core still judges the scene.

import { parts, state, ui } from './page.js';

// The planners' names in the planner list.
const plannerNames = Object.freeze({
  1: 'arms above the bar (paper §4)',
  2: 'arms in the bar\'s plane (paper §5)',
  3: 'redundant 3-link arms (paper §6)',
});

// What a scene that suggestPlanner switched for has, in words.
const layoutWords = Object.freeze({
  1: 'its arms above the bar',
  2: 'its arms in the bar\'s plane',
  3: 'two 3-link arms in the bar\'s plane',
});

export function plannerLabel(n) {
  return plannerNames[n] ? `${n} — ${plannerNames[n]}` : String(n);
}

/** After a value is accepted: a new planner clears the note on why a scene changed it. */
export function settingChanged(row) {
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

/**
 * After a bundled scene is picked from the list: switches to the scene's planner (1, 2 or 3) when
 * another one is selected, and says so under the planner. Never on a link, a file or a new scene,
 * whose planner (or the user's) stays.
 */
export function suggestPlanner() {
  const form = parts.form;
  const current = form.planner;
  const wanted = plannerForLayout(state.scene);
  if (!Object.hasOwn(layoutWords, current) || wanted === null || wanted === current) return;
  if (!ui.planner.querySelector(`option[value="${wanted}"]`)) return;
  if (form.trySet(form.plannerKey, wanted)) return;
  ui.plannerNote.textContent =
    `Planner ${wanted} selected: ${state.scene.name || 'this scene'} has ${layoutWords[wanted]}, Planner ${current} does not plan it.`;
}
