// Placed inside the module factory (--post-js). The bindings return a JS Error instead of throwing
// it (see bindings.cpp); once embind has registered them, wrap each so that callers get a throw.
addOnPostRun(() => {
  // Options as JSON text, an object (stringified here) or omitted (the defaults).
  const optionsText = (name, options) => {
    if (options === undefined || options === null) return '';
    if (typeof options === 'object') return JSON.stringify(options);
    if (typeof options !== 'string') throw new TypeError(`${name}: options must be JSON text or an object`);
    return options;
  };

  const names = ['validateScene', 'describeScene', 'checkPlan', 'renderSvg', 'planDigest',
    'encodeLink', 'readPlanOptions', 'version', 'buildInfo'];
  for (const name of names) {
    const binding = Module[name];
    Module[name] = (...args) => {
      const result = binding(...args);
      if (result instanceof Error) throw result;
      return result;
    };
  }

  // exportTrajectory(sceneText, planText, options), trajectorySvg(...) and trajectoryFiles(...):
  // options as for plan (JSON text, an object, or omitted), a `mapping` inside it as an object.
  for (const name of ['exportTrajectory', 'trajectorySvg', 'trajectoryFiles']) {
    const binding = Module[name];
    Module[name] = (sceneText, planText, options) => {
      const result = binding(sceneText, planText, optionsText(name, options));
      if (result instanceof Error) throw result;
      return result;
    };
  }

  // plan(sceneText, options, onProgress): options is JSON text, an object (stringified here) or
  // omitted; onProgress(fraction, phase) must return a truthy value to go on. What onProgress
  // throws cancels the run and is thrown again once the core has unwound.
  const planBinding = Module.plan;
  Module.plan = (sceneText, options, onProgress) => {
    const text = optionsText('plan', options);
    if (onProgress !== undefined && onProgress !== null && typeof onProgress !== 'function') {
      throw new TypeError('plan: onProgress must be a function');
    }
    let thrown = null;
    const progress = onProgress ? (fraction, phase) => {
      try {
        return Boolean(onProgress(fraction, phase));
      } catch (error) {
        thrown = error;
        return false;
      }
    } : null;
    const result = planBinding(sceneText, text, progress);
    if (thrown !== null) throw thrown;
    if (result instanceof Error) throw result;
    return result;
  };
});
