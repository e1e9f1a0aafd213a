// The planner's thread: loads the wasm module and runs `plan`, so that the page stays responsive.
// Messages in:  {type: 'plan', id, sceneText, options, cancel}  (cancel: a SharedArrayBuffer of one
//               Int32, set to 1 by the page to stop the run, or null)
// Messages out: {type: 'progress', id, fraction, phase}, {type: 'done', id, planText},
//               {type: 'error', id, message}

let modulePromise = null;

function loadModule() {
  modulePromise ??= import('./wasm/dualarm.mjs').then((m) => m.default());
  return modulePromise;
}

// Loading starts at once, so that the first plan does not wait for it.
loadModule().catch(() => {});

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
    self.postMessage({ type: 'done', id, planText });
  } catch (error) {
    self.postMessage({ type: 'error', id, message: error?.message ?? String(error) });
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
