// Placed inside the module factory (--post-js). The bindings return a JS Error instead of throwing
// it (see bindings.cpp); once embind has registered them, wrap each so that callers get a throw.
addOnPostRun(() => {
  for (const name of ['validateScene', 'describeScene', 'checkPlan', 'renderSvg', 'version']) {
    const binding = Module[name];
    Module[name] = (...args) => {
      const result = binding(...args);
      if (result instanceof Error) throw result;
      return result;
    };
  }
});
