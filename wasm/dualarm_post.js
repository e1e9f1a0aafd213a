// Placed inside the module factory (--post-js). The bindings return a JS Error instead of throwing
// it (see bindings.cpp); once embind has registered them, each is wrapped here, the one door of
// the module: it keeps from the module what would harm it (a text too long to copy into its
// memory, a call made while another runs, an options object that JSON cannot carry) and throws
// the Error the binding returned.
addOnPostRun(() => {
  const maxTextBytes = Module.maxTextBytes;
  let running = null;   // the name of the call in progress
  let unusable = null;  // why the module cannot be used any more, once that has happened

  // embind copies a text into the module's memory before C++ sees it, and an allocation that fails
  // there is written over that memory from address 0. The core refuses a document of more than
  // maxTextBytes bytes and a UTF-16 code unit is at least one byte of UTF-8, so of a longer text
  // only the first maxTextBytes + 1 code units are passed on: enough for the core to refuse it
  // in its own words, as the CLI and the page read no more of a file.
  const cut = (text) => {
    const n = maxTextBytes + 1;
    if (typeof text === 'string') return text.length > maxTextBytes ? text.slice(0, n) : text;
    // embind also takes bytes: an ArrayBuffer or an array of bytes
    const bytes = text instanceof Uint8Array || text instanceof Int8Array ||
      text instanceof Uint8ClampedArray;
    if (bytes && text.length > maxTextBytes) return text.subarray(0, n);
    if (text instanceof ArrayBuffer && text.byteLength > maxTextBytes) return text.slice(0, n);
    return text;
  };

  // The paths of the core's messages: `a.b`, `a["not a word"]`, `a[2]`.
  const keyPath = (parent, key) => /^[A-Za-z_$][A-Za-z0-9_$]*$/.test(key) ?
    (parent ? `${parent}.${key}` : key) : `${parent}[${JSON.stringify(key)}]`;

  // JSON.stringify writes NaN and the infinities as null, which the core would report as
  // "got null"; they are named here instead, in the core's words. A trajectory's mapping inside
  // the options is a document of its own, with paths starting "mapping".
  const nonFinite = (value, path, found, mapping, depth = 0) => {
    if (typeof value === 'number') {
      if (!Number.isFinite(value)) found.push(`${path}: must be a finite number (got ${value})`);
    } else if (Array.isArray(value)) {
      if (depth < 64) {
        value.forEach((v, i) => nonFinite(v, `${path}[${i}]`, found, false, depth + 1));
      }
    } else if (value !== null && typeof value === 'object' && typeof value.toJSON !== 'function') {
      if (depth < 64) {
        for (const [key, v] of Object.entries(value)) {
          const inMapping = mapping && depth === 0 && key === 'mapping';
          nonFinite(v, inMapping ? 'mapping' : keyPath(path, key), found, false, depth + 1);
        }
      }
    }
    return found;
  };

  // Options as JSON text, an object (stringified here) or omitted (the defaults).
  const optionsText = (name, options) => {
    if (options === undefined || options === null) return '';
    if (typeof options === 'object') {
      const found = nonFinite(options, 'options', [], name !== 'plan');
      if (found.length > 0) throw new Error(found.join('\n'));
      return JSON.stringify(options);
    }
    if (typeof options !== 'string') {
      throw new TypeError(`${name}: options must be JSON text or an object`);
    }
    return options;
  };

  const unusableError = () => {
    const error = new Error(`dualarm: the module cannot be used any more: ${unusable}; ` +
      'create a new one (await createDualarm())');
    error.unusable = true;
    return error;
  };

  // Runs one binding. What it throws rather than returns either is embind refusing an argument
  // (a BindingError, before any C++ runs) or comes from a failure inside the module (an abort, a
  // trap, an exception that escaped C++), after which its memory cannot be trusted.
  const enter = (name, run) => {
    if (unusable !== null) throw unusableError();
    if (running !== null) {
      throw new Error(`dualarm: ${name}() called while ${running}() is running (from a progress ` +
        'callback); call it after the first returns');
    }
    running = name;
    let result;
    try {
      result = run();
    } catch (error) {
      if (error instanceof BindingError) throw error;
      const what = typeof error === 'number' ? `a C++ exception (${error}) escaped` :
        (error instanceof Error ? `${error.name}: ${error.message}` : String(error));
      unusable = `${name}() failed inside it (${what})`;
      throw unusableError();
    } finally {
      running = null;
    }
    return result;
  };
  const returned = (result) => {
    if (result instanceof Error) throw result;
    return result;
  };

  const names = ['validateScene', 'describeScene', 'checkPlan', 'renderSvg', 'planDigest',
    'encodeLink', 'readPlanOptions', 'planOptionSchema', 'version', 'buildInfo'];
  for (const name of names) {
    const binding = Module[name];
    Module[name] = (...args) => returned(enter(name, () => binding(...args.map(cut))));
  }

  // encodeLink(sceneText, settingsText, base) carries the base as given, so a base cut short would
  // make a wrong link: a longer one is refused here, in the words of the link's other limits.
  const encodeLink = Module.encodeLink;
  Module.encodeLink = (sceneText, settingsText, base) => {
    if (typeof base === 'string' && base.length > maxTextBytes) {
      throw new Error(
        `link: the base is longer than ${maxTextBytes} characters (got ${base.length})`);
    }
    return encodeLink(sceneText, settingsText, base);
  };

  // exportTrajectory(sceneText, planText, options), trajectorySvg(...) and trajectoryFiles(...):
  // options as for plan (JSON text, an object, or omitted), a `mapping` inside it as an object.
  for (const name of ['exportTrajectory', 'trajectorySvg', 'trajectoryFiles']) {
    const binding = Module[name];
    Module[name] = (sceneText, planText, options) => {
      const args = [sceneText, planText, optionsText(name, options)].map(cut);
      return returned(enter(name, () => binding(...args)));
    };
  }

  // plan(sceneText, options, onProgress): options is JSON text, an object (stringified here) or
  // omitted; onProgress(fraction, phase) must return a truthy value to go on. What onProgress
  // throws cancels the run and is thrown again once the core has unwound.
  const planBinding = Module.plan;
  Module.plan = (sceneText, options, onProgress) => {
    const text = cut(optionsText('plan', options));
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
    const result = enter('plan', () => planBinding(cut(sceneText), text, progress));
    if (thrown !== null) throw thrown;
    return returned(result);
  };
});
