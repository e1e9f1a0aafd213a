// The page's side of the planner worker (worker.js): one run at a time, progress as it comes, and
// a cancel that asks the core to stop (a shared flag its progress callback reads) and terminates
// the worker when the core has not answered within the grace period.

export const cancelGraceMs = 1000;

export class PlannerWorker {
  constructor(url) {
    this.url = url;
    this.worker = null;
    this.current = null;  // {id, resolve, onProgress, flag, timer}
    this.nextId = 1;
  }

  /** Whether cancelling can ask the core to stop (the page is cross-origin isolated). */
  static canShareFlag() {
    return typeof SharedArrayBuffer === 'function' && globalThis.crossOriginIsolated === true;
  }

  start() {
    if (this.worker) return;
    this.worker = new Worker(this.url, { type: 'module' });
    this.worker.addEventListener('message', (e) => this.message(e.data));
    this.worker.addEventListener('error', (e) => {
      e.preventDefault();
      this.finish({ kind: 'error', message: `the planner worker failed: ${e.message || 'it could not be loaded'}` });
      this.stop();
    });
    this.worker.addEventListener('messageerror', () => {
      this.finish({ kind: 'error', message: 'the planner worker sent a message that cannot be read' });
    });
  }

  stop() {
    this.worker?.terminate();
    this.worker = null;
  }

  get running() {
    return this.current !== null;
  }

  /**
   * Runs `plan(sceneText, options)` in the worker. Resolves with {kind: 'plan', planText,
   * trajectory} (trajectory: the worker's texts of a solved plan's trajectory, or null),
   * {kind: 'error', message} or {kind: 'stopped'} (the worker was terminated by cancel).
   */
  plan(sceneText, options, onProgress) {
    if (this.current) return Promise.reject(new Error('a plan is already running'));
    this.start();
    const id = this.nextId++;
    const flag = PlannerWorker.canShareFlag() ? new SharedArrayBuffer(4) : null;
    return new Promise((resolve) => {
      this.current = { id, resolve, onProgress, flag, timer: null };
      this.worker.postMessage({ type: 'plan', id, sceneText, options, cancel: flag });
    });
  }

  /** Asks the running plan to stop; past the grace period the worker is terminated. */
  cancel(graceMs = cancelGraceMs) {
    const run = this.current;
    if (!run || run.timer !== null) return;
    if (!run.flag) {
      this.stop();
      this.finish({ kind: 'stopped' });
      return;
    }
    Atomics.store(new Int32Array(run.flag), 0, 1);
    run.timer = setTimeout(() => {
      if (this.current !== run) return;
      this.stop();
      this.finish({ kind: 'stopped' });
    }, graceMs);
  }

  message(data) {
    const run = this.current;
    if (!run || data?.id !== run.id) return;
    if (data.type === 'progress') {
      run.onProgress?.(data.fraction, data.phase);
    } else if (data.type === 'done') {
      this.finish({ kind: 'plan', planText: data.planText, trajectory: data.trajectory ?? null });
    } else if (data.type === 'error') {
      this.finish({ kind: 'error', message: data.message });
    }
  }

  finish(result) {
    const run = this.current;
    if (!run) return;
    this.current = null;
    if (run.timer !== null) clearTimeout(run.timer);
    run.resolve(result);
  }
}
