// A small static server for build/site on localhost. Run directly it serves
// on PORT (default 8080) and prints the URL; tests import startServer() and
// ask for port 0 to get a free one. It binds to 127.0.0.1 only, answers GET
// and HEAD, and serves only the files inside its folder: no "..", no encoded
// separators, no dotfiles, no symbolic link leading out.
import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname, join, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const SITE_DIR = fileURLToPath(new URL('../build/site', import.meta.url));

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.md': 'text/markdown; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

// The page runs under this policy so that a stray inline script, an eval or
// a CDN dependency fails here first: nothing is allowed unless named, scripts
// and styles come from the lab's own files only, and 'wasm-unsafe-eval' (not
// 'unsafe-eval') lets it compile the core. No frame-ancestors and no
// X-Frame-Options: any course page may frame the lab (embed=1); the lab
// accepts no message from its host.
export const CONTENT_SECURITY_POLICY = [
  "default-src 'none'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self' data:",
  "connect-src 'self'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');
const SECURITY_HEADERS = {
  'Content-Security-Policy': CONTENT_SECURITY_POLICY,
  'X-Content-Type-Options': 'nosniff',
};

function send(response, status, text) {
  response.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', ...SECURITY_HEADERS });
  response.end(`${text}\n`);
}

// The file a request names inside root, or null when it names anything
// outside it (.., an encoded slash, a NUL byte) or a dotfile.
function fileFor(root, url) {
  let path;
  try {
    path = decodeURIComponent(new URL(url, 'http://localhost').pathname);
  } catch {
    return null;
  }
  if (path.includes('\0') || path.split(/[\\/]/).some((part) => part.startsWith('.'))) return null;
  if (path.endsWith('/')) path += 'index.html';
  const file = resolve(join(root, path));
  return file.startsWith(root + sep) ? file : null;
}

// Where the file really is must be inside root too: a link out is refused.
async function servable(root, file) {
  const real = await realpath(file).catch(() => null);
  if (!real?.startsWith(root + sep)) return null;
  const info = await stat(real);
  return info.isFile() ? { file: real, info } : null;
}

async function handle(root, request, response) {
  if (request.method !== 'GET' && request.method !== 'HEAD') {
    send(response, 405, 'method not allowed');
    return;
  }
  const file = fileFor(root, request.url);
  if (!file) {
    send(response, 403, 'forbidden');
    return;
  }
  const found = await servable(root, file);
  if (!found) {
    send(response, 404, 'not found');
    return;
  }
  const { info } = found;
  response.writeHead(200, {
    'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
    'Content-Length': info.size,
    'Cache-Control': 'no-cache',
    ...SECURITY_HEADERS,
  });
  if (request.method === 'HEAD') response.end();
  else createReadStream(found.file).pipe(response);
}

// Resolves once listening, with the URL and a close() that stops the server.
export async function startServer({ port = 8080, host = '127.0.0.1', root = SITE_DIR } = {}) {
  // The real path, so that files are compared with what realpath gives them.
  const base = await realpath(resolve(root));
  const server = createServer((request, response) => {
    handle(base, request, response).catch((error) => {
      if (!response.headersSent) send(response, 500, 'internal error');
      else response.destroy(error);
    });
  });
  return new Promise((resolveStart, rejectStart) => {
    server.once('error', rejectStart);
    server.listen(port, host, () => {
      const { port: actual } = server.address();
      resolveStart({
        server,
        url: `http://${host}:${actual}/`,
        close: () => new Promise((done) => server.close(done)),
      });
    });
  });
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const info = await stat(join(SITE_DIR, 'index.html')).catch(() => null);
  if (!info) {
    console.error(`serve: ${SITE_DIR} has no index.html; build it first: bash scripts/build.sh`);
    process.exit(1);
  }
  const port = process.env.PORT === undefined ? 8080 : Number(process.env.PORT);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`serve: PORT must be an integer in [0, 65535], got "${process.env.PORT}"`);
    process.exit(1);
  }
  const { url } = await startServer({ port }).catch((error) => {
    console.error(`serve: cannot listen on 127.0.0.1:${port}: ${error.message}`);
    process.exit(1);
  });
  console.log(`Lab running at ${url} (Ctrl+C to stop)`);
}
