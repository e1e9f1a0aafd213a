// Placed before the ES module's factory (--extern-pre-js). Under Node the generated loader calls
// require() and reads __dirname, which ES modules do not have; browsers never evaluate the imports.
const dualarmOnNode = typeof process === 'object' && typeof process.versions === 'object' &&
    typeof process.versions.node === 'string';
const require = dualarmOnNode ?
    (await import('node:module')).createRequire(import.meta.url) : undefined;
const __dirname = dualarmOnNode ?
    require('node:path').dirname(require('node:url').fileURLToPath(import.meta.url)) : '';
