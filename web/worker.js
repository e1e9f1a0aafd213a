// The planner's thread: loads the wasm module and runs `plan`, then the timed trajectory of a
// solved plan (its JSON, CSV and plot, by trajectoryFiles), so that the page stays responsive.
// Messages in:  {type: 'plan', id, sceneText, options, cancel}  (cancel: a SharedArrayBuffer of one
//               Int32, set to 1 by the page to stop the run, or null)
// Messages out: {type: 'progress', id, fraction, phase}, {type: 'done', id, planText, trajectory},
//               {type: 'error', id, message}
// trajectory: null for a plan that is not solved, else {json, csv, svg, error, ms}: the texts the
// core returned (trajectoryFiles: one timing for all three), or the message of what it refused.

let modulePromise = null;

function loadModule() {
  modulePromise ??= import('./wasm/dualarm.mjs').then((m) => m.default());
  return modulePromise;
}

// Loading starts at once, so that the first plan does not wait for it.
loadModule().catch(() => {});

function solved(planText) {
  try {
    return JSON.parse(planText).status === 'solved';
  } catch {
    return false;
  }
}

// A module that failed inside refuses every later call (its errors say `unusable`): the next plan
// gets a new one, and the message says so.
function messageOf(error) {
  const message = error?.message ?? String(error);
  if (error?.unusable !== true) return message;
  modulePromise = null;
  loadModule().catch(() => {});
  return `${message}. The planner's wasm module was recreated: plan again.`;
}

// A binding returns or throws an Error; either way its message is what the page shows.
function call(api, name, ...args) {
  if (typeof api[name] !== 'function') {
    throw new Error(`this build of the wasm module has no ${name}`);
  }
  const result = api[name](...args);
  if (result instanceof Error) throw result;
  return result;
}

/** The trajectory's texts at the core's default settings (those of `dualarm export`), from one
 * timing of the plan. */
function exportTrajectory(api, sceneText, planText) {
  const started = performance.now();
  const out = { json: null, csv: null, svg: null, error: null, ms: 0 };
  try {
    const files = JSON.parse(call(api, 'trajectoryFiles', sceneText, planText, '{}'));
    out.json = files.json;
    out.csv = files.csv;
    out.svg = files.svg;
  } catch (error) {
    out.error = messageOf(error);
  }
  out.ms = performance.now() - started;
  return out;
}

async function runPlan({ id, sceneText, options, cancel }) {
  let api;
  try {
    api = await loadModule();
  } catch (error) {
    self.postMessage({ type: 'error', id, message: `cannot load the wasm module: ${error.message}` });
    return;
  }
  const flag = cancel ? new Int32Array(cancel) : null;
  try {
    // The core polls this callback; a false return makes it stop with status "cancelled".
    const planText = api.plan(sceneText, options, (fraction, phase) => {
      self.postMessage({ type: 'progress', id, fraction, phase });
      return !(flag && Atomics.load(flag, 0) !== 0);
    });
    let trajectory = null;
    if (solved(planText)) {
      self.postMessage({ type: 'progress', id, fraction: 1, phase: 'trajectory' });
      trajectory = exportTrajectory(api, sceneText, planText);
    }
    self.postMessage({ type: 'done', id, planText, trajectory });
  } catch (error) {
    self.postMessage({ type: 'error', id, message: messageOf(error) });
  }
}

self.addEventListener('message', (event) => {
  const message = event.data;
  if (message?.type === 'plan') {
    runPlan(message);
  } else {
    self.postMessage({ type: 'error', id: message?.id ?? null, message: `unknown message type '${message?.type}'` });
  }
});
