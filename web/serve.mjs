// The page's static server (Node only, no dependencies): web/ at /, the bundled scenes at /scenes/
// with /scenes/index.json listing them, and the built module at /wasm/dualarm.mjs. Every answer
// carries a strict Content-Security-Policy and the headers of cross-origin isolation.
//
//   node web/serve.mjs [--port N] [--wasm PATH] [--scenes DIR]    (PATH also from DUALARM_WASM)

import { readFile, readdir, stat } from 'node:fs/promises';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const repoRoot = path.resolve(here, '..');

export const defaults = Object.freeze({
  host: '127.0.0.1',
  port: 8080,
  webDir: here,
  scenesDir: path.join(repoRoot, 'scenes'),
  wasmPath: path.join(repoRoot, 'build-wasm', 'wasm', 'dualarm.mjs'),
});

const mimeTypes = {
  '.html': 'text/html; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.txt': 'text/plain; charset=utf-8',
};

// The module carries its wasm as a data: URI; 3.1.6 first tries fetch() on it (connect-src) and
// compiles it with WebAssembly (wasm-unsafe-eval). The trajectory's plot is an <img> of a Blob URL
// (blob: images: an SVG in an <img> runs no script). Nothing else is needed: no eval, no inline code.
const contentSecurityPolicy = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "connect-src 'self' data:",
  "img-src 'self' data: blob:",
  "style-src 'self'",
  "worker-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "frame-ancestors 'none'",
].join('; ');

// Cross-origin isolation, so that the page may share a SharedArrayBuffer with the planner's
// worker: its cancel flag, which the core's progress callback reads while the worker is busy.
export const isolationHeaders = Object.freeze({
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
});

/** Splits a request path into decoded segments; null when it is malformed or climbs with '..'. */
export function safeSegments(urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (!decoded.startsWith('/') || /[\\\0]/.test(decoded)) return null;
  const segments = decoded.split('/').filter((s) => s !== '' && s !== '.');
  if (segments.includes('..')) return null;
  return segments;
}

/** Resolves segments under a folder, or null when the result would leave it. */
function inside(dir, segments) {
  const full = path.resolve(dir, ...segments);
  const root = path.resolve(dir);
  return full === root || full.startsWith(root + path.sep) ? full : null;
}

/** The listing of scenes/*.json, read at request time so new scenes appear without a restart. */
export async function sceneIndex(scenesDir) {
  let names = [];
  try {
    names = (await readdir(scenesDir)).filter((n) => n.endsWith('.json') && n !== 'index.json');
  } catch (error) {
    if (error.code !== 'ENOENT') throw error;
  }
  names.sort();
  const scenes = [];
  for (const file of names) {
    const entry = { file, name: file.slice(0, -'.json'.length), description: '' };
    try {
      const doc = JSON.parse(await readFile(path.join(scenesDir, file), 'utf8'));
      if (typeof doc?.name === 'string') entry.name = doc.name;
      if (typeof doc?.description === 'string') entry.description = doc.description;
    } catch {
      // Listed anyway: the page validates it and shows the reader's message.
    }
    scenes.push(entry);
  }
  return { scenes };
}

function send(res, status, type, body, head) {
  res.writeHead(status, {
    'Content-Type': type,
    'Content-Length': Buffer.byteLength(body),
    'Cache-Control': 'no-store',
    'Content-Security-Policy': contentSecurityPolicy,
    'X-Content-Type-Options': 'nosniff',
    'Referrer-Policy': 'no-referrer',
    ...isolationHeaders,
  });
  res.end(head ? undefined : body);
}

function sendText(res, status, text, head) {
  send(res, status, 'text/plain; charset=utf-8', `${text}\n`, head);
}

async function sendFile(res, file, head) {
  let info;
  try {
    info = await stat(file);
  } catch {
    info = null;
  }
  if (!info?.isFile()) {
    sendText(res, 404, 'not found', head);
    return;
  }
  const type = mimeTypes[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
  send(res, 200, type, await readFile(file), head);
}

/** Answers one request; `options` holds webDir, scenesDir and wasmPath. */
async function route(options, req, res) {
  const head = req.method === 'HEAD';
  if (req.method !== 'GET' && !head) {
    res.setHeader('Allow', 'GET, HEAD');
    sendText(res, 405, 'method not allowed', head);
    return;
  }
  const urlPath = (req.url ?? '/').split('?')[0].split('#')[0];
  const segments = safeSegments(urlPath);
  if (segments === null) {
    sendText(res, 400, 'bad path: malformed or contains ".."', head);
    return;
  }
  if (segments[0] === 'wasm') {
    if (segments.length === 2 && segments[1] === path.basename(options.wasmPath)) {
      await sendFile(res, options.wasmPath, head);
    } else {
      sendText(res, 404, 'not found', head);
    }
    return;
  }
  if (segments[0] === 'scenes') {
    if (segments.length === 2 && segments[1] === 'index.json') {
      const body = JSON.stringify(await sceneIndex(options.scenesDir), null, 2);
      send(res, 200, mimeTypes['.json'], `${body}\n`, head);
    } else if (segments.length === 2 && segments[1].endsWith('.json')) {
      await sendFile(res, path.join(options.scenesDir, segments[1]), head);
    } else {
      sendText(res, 404, 'not found', head);
    }
    return;
  }
  const file = inside(options.webDir, segments.length === 0 ? ['index.html'] : segments);
  if (file === null) {
    sendText(res, 400, 'bad path', head);
    return;
  }
  await sendFile(res, file, head);
}

/** An http.Server for the page, not yet listening. */
export function createDualarmServer(options = {}) {
  const settings = { ...defaults, ...options };
  return http.createServer((req, res) => {
    route(settings, req, res).catch((error) => {
      if (!res.headersSent) sendText(res, 500, `server error: ${error.message}`, false);
      else res.destroy();
    });
  });
}

function parseArguments(argv, env) {
  const options = {
    port: defaults.port,
    wasmPath: env.DUALARM_WASM || defaults.wasmPath,
    scenesDir: defaults.scenesDir,
  };
  for (let i = 0; i < argv.length; ++i) {
    const arg = argv[i];
    const value = () => {
      if (i + 1 >= argv.length) throw new Error(`${arg} needs a value`);
      return argv[++i];
    };
    if (arg === '--port') {
      const text = value();
      const port = Number(text);
      if (!/^\d+$/.test(text) || port > 65535) {
        throw new Error(`--port must be an integer from 0 to 65535 (0: any free port), got '${text}'`);
      }
      options.port = port;
    } else if (arg === '--wasm') {
      options.wasmPath = path.resolve(value());
    } else if (arg === '--scenes') {
      options.scenesDir = path.resolve(value());
    } else if (arg === '--help' || arg === '-h') {
      options.help = true;
    } else {
      throw new Error(`unknown argument '${arg}' (expected --port N, --wasm PATH, --scenes DIR)`);
    }
  }
  return options;
}

async function main() {
  let options;
  try {
    options = parseArguments(process.argv.slice(2), process.env);
  } catch (error) {
    console.error(`serve.mjs: ${error.message}`);
    process.exit(2);
  }
  if (options.help) {
    console.log('usage: node web/serve.mjs [--port N] [--wasm PATH/dualarm.mjs] [--scenes DIR]');
    return;
  }
  try {
    await stat(options.wasmPath);
  } catch {
    console.error(`serve.mjs: warning: ${options.wasmPath} does not exist; build the wasm module`);
  }
  const server = createDualarmServer({ wasmPath: options.wasmPath, scenesDir: options.scenesDir });
  server.on('error', (error) => {
    console.error(`serve.mjs: cannot listen on ${defaults.host}:${options.port}: ${error.message}`);
    process.exit(1);
  });
  server.listen(options.port, defaults.host, () => {
    console.log(`serving http://${defaults.host}:${server.address().port}/`);
  });
  for (const signal of ['SIGINT', 'SIGTERM']) {
    process.on(signal, () => {
      server.close(() => process.exit(0));
      server.closeAllConnections();
    });
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(path.resolve(process.argv[1])).href) {
  await main();
}
