// Static file server for the putar web demo: Node's standard library only.
//
//   node web/server.mjs [--port N] [--host 127.0.0.1]
//
// Serves the files of web/ (index.html, main.js, render.js, pkg/putar_wasm.wasm) and prints the
// URL. Only GET/HEAD of files inside web/ are answered; everything else is 404/405.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = resolve(fileURLToPath(new URL('.', import.meta.url)));

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.json': 'application/json',
  '.ico': 'image/x-icon',
};

/** Map a request path to a file under `root`, or null when it would leave `root`. */
export function resolveRequest(root, urlPath) {
  let path;
  try {
    path = decodeURIComponent(urlPath.split('?')[0].split('#')[0]);
  } catch {
    return null;
  }
  if (path.includes('\0')) return null;
  if (path.endsWith('/')) path += 'index.html';
  const full = normalize(join(root, path));
  if (full !== root && !full.startsWith(root + sep)) return null;
  // Never serve the test harness's node_modules or dotfiles.
  const rel = full.slice(root.length + 1);
  if (rel.split(sep).some((part) => part.startsWith('.') || part === 'node_modules')) return null;
  return full;
}

/** Start the server; resolves to `{ server, url }` once it listens. Port 0 picks a free port. */
export function startServer({ port = 8080, host = '127.0.0.1', root = HERE } = {}) {
  const base = resolve(root);
  const server = createServer(async (req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD' }).end('method not allowed\n');
      return;
    }
    const file = resolveRequest(base, req.url ?? '/');
    if (!file) {
      res.writeHead(404).end('not found\n');
      return;
    }
    try {
      const info = await stat(file);
      if (!info.isFile()) throw new Error('not a file');
      const body = await readFile(file);
      res.writeHead(200, {
        'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
        'Content-Length': body.length,
        'Cache-Control': 'no-store',
      });
      res.end(req.method === 'HEAD' ? undefined : body);
    } catch {
      res.writeHead(404).end('not found\n');
    }
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, host, () => {
      const addr = server.address();
      ok({ server, url: `http://${host}:${addr.port}/` });
    });
  });
}

function parseArgs(argv) {
  let port = process.env.PORT ?? '8080';
  const opts = { host: '127.0.0.1' };
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--port') port = argv[++i];
    else if (argv[i] === '--host') opts.host = argv[++i];
    else throw new Error(`unknown argument ${argv[i]} (expected --port N or --host ADDR)`);
  }
  opts.port = /^\d+$/.test(String(port)) ? Number(port) : NaN;
  if (!Number.isInteger(opts.port) || opts.port > 65535) {
    throw new Error(`--port must be an integer in 0..65535, got ${JSON.stringify(port)}`);
  }
  return opts;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  try {
    const opts = parseArgs(process.argv.slice(2));
    const { url } = await startServer(opts);
    console.log(`putar demo: serving ${HERE} at ${url}  (Ctrl-C to stop)`);
  } catch (err) {
    const hint = err.code === 'EADDRINUSE' ? ' (port in use: try `make demo WEB_PORT=8081`)' : '';
    console.error(`putar demo: ${err.message}${hint}`);
    process.exit(1);
  }
}
