// The scene document: its text (exactly as opened until the first edit), its parse, the core's
// report on it, its undo history, and the edits made to it by drags, the panel and the buttons.

import { collidingBodies, drawable, newErrors, sceneToText } from './scene.js';
import { parseJson, parts, setStatus, showMessages, state, ui } from './page.js';
import { draw, showLegend, updateControls } from './view.js';

/** Validates the current text with the core and shows what it says. */
function validate() {
  state.report = JSON.parse(state.api.validateScene(state.text));
  const { errors, warnings } = state.report;
  showMessages(state.report);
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
  parts.panel.render();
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
export function setDocument(text, source, { keepHistory = false } = {}) {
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
  parts.editor.setTool('select');
  parts.panel.render(true);
  refresh();
}

/** After an in-place change of state.doc: the new text, drawn now or at the next frame. */
export function documentChanged(now) {
  state.text = sceneToText(state.doc);
  state.scene = drawable(state.doc);
  if (now) refresh();
  else scheduleRefresh();
}

/** Ends an edit that began with the document's text `before`: one step of undo. */
export function recordEdit(before) {
  if (state.refreshPending) refresh();
  state.history.record(before, state.text);
  updateControls();
}

/** A one-shot edit of the document, recorded for undo. */
export function commit(mutate) {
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
export function tryEdit(mutate) {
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

export function undo() {
  const text = state.history.undo(state.text);
  if (text !== null) setDocument(text, state.source, { keepHistory: true });
}

export function redo() {
  const text = state.history.redo(state.text);
  if (text !== null) setDocument(text, state.source, { keepHistory: true });
}

export function deleteSelected() {
  const index = state.selected;
  if (index < 0 || !Array.isArray(state.doc?.obstacles) || index >= state.doc.obstacles.length) return;
  state.selected = -1;
  commit((doc) => doc.obstacles.splice(index, 1));
}
