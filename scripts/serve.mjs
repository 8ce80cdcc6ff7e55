// A small static server for build/site on localhost. Run directly it serves
// on PORT (default 8080) and prints the URL; tests import startServer() and
// ask for port 0 to get a free one. It binds to 127.0.0.1 only, answers GET
// and HEAD, and serves only the files inside its folder: no "..", no encoded
// separators, no dotfiles, no symbolic link leading out.
//
// Where build-site.mjs left a precompressed sibling (lab.js.br, lab.js.gz)
// and the request's Accept-Encoding allows it, that is sent instead, with
// the file's own type and headers: brotli first, then gzip.
//
// It holds up against clients that misbehave: a download the client
// abandons closes its file at once, a client that is slow to send its
// request or goes quiet is cut off by the timeouts, and running out of file
// descriptors answers 503 instead of ending the process.
import { open, realpath, stat } from 'node:fs/promises';
import { createServer } from 'node:http';
import { extname, join, resolve, sep } from 'node:path';
import { pipeline } from 'node:stream';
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
// accepts no message from its host. frame-src 'self': the Share and embed
// dialog previews the embed in a frame of the lab's own.
export const CONTENT_SECURITY_POLICY = [
  "default-src 'none'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "img-src 'self' data:",
  "connect-src 'self'",
  "frame-src 'self'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');
const SECURITY_HEADERS = {
  'Content-Security-Policy': CONTENT_SECURITY_POLICY,
  'X-Content-Type-Options': 'nosniff',
};

function send(response, status, text, headers = {}) {
  response.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', ...SECURITY_HEADERS, ...headers });
  response.end(`${text}\n`);
}

// The file a request names inside root, or null when it names anything
// outside it (.., an encoded slash or backslash, a NUL byte) or a dotfile.
function fileFor(root, url) {
  let path;
  try {
    const { pathname } = new URL(url, 'http://localhost');
    // Decoded, %2f would be a separator the request hid from the check below.
    if (/%2f|%5c/i.test(pathname)) return null;
    path = decodeURIComponent(pathname);
  } catch {
    return null;
  }
  if (path.includes('\0') || path.split(/[\\/]/).some((part) => part.startsWith('.'))) return null;
  if (path.endsWith('/')) path += 'index.html';
  const file = resolve(join(root, path));
  return file.startsWith(root + sep) ? file : null;
}

// The open file a path names, or null for none (or a folder). Where the file
// really is must be inside root too: a link out is refused.
async function openInside(root, file) {
  const real = await realpath(file).catch(() => null);
  if (!real?.startsWith(root + sep)) return null;
  const handle = await open(real, 'r');
  const info = await handle.stat().catch(async (error) => {
    await handle.close();
    throw error;
  });
  if (info.isFile()) return { handle, info };
  await handle.close();
  return null;
}

// Each encoding with its sibling's suffix, best first.
export const PRECOMPRESSED = [['br', '.br'], ['gzip', '.gz']];

// Whether an Accept-Encoding header allows encoding: named, or covered by
// "*", with a weight above 0 ("br;q=0" refuses it).
export function accepts(header, encoding) {
  const weights = new Map();
  for (const part of (header ?? '').split(',')) {
    const [token, ...params] = part.split(';').map((piece) => piece.trim().toLowerCase());
    if (!token) continue;
    const weight = params.find((param) => param.startsWith('q='));
    weights.set(token, weight ? Number(weight.slice(2)) : 1);
  }
  return (weights.get(encoding) ?? weights.get('*') ?? 0) > 0;
}

// The best precompressed form of an open file the request accepts, or the
// file itself ({ encoding: null }). A sibling older than its file is stale
// (the file rebuilt without it) and is passed over.
async function encodedForm(root, path, found, acceptEncoding) {
  for (const [encoding, suffix] of PRECOMPRESSED) {
    if (!accepts(acceptEncoding, encoding)) continue;
    const sibling = await openInside(root, path + suffix).catch(() => null);
    if (!sibling) continue;
    if (sibling.info.mtimeMs >= found.info.mtimeMs) {
      await found.handle.close();
      return { ...sibling, encoding };
    }
    await sibling.handle.close();
  }
  return { ...found, encoding: null };
}

const OUT_OF_DESCRIPTORS = new Set(['EMFILE', 'ENFILE']);

async function handle(root, request, response) {
  if (request.method !== 'GET' && request.method !== 'HEAD') {
    send(response, 405, 'method not allowed', { Allow: 'GET, HEAD' });
    return;
  }
  const path = fileFor(root, request.url);
  if (!path) {
    send(response, 403, 'forbidden');
    return;
  }
  let found;
  try {
    found = await openInside(root, path);
    if (found) found = await encodedForm(root, path, found, request.headers['accept-encoding']);
  } catch (error) {
    // Too many open files passes: the client may try again shortly.
    if (OUT_OF_DESCRIPTORS.has(error.code)) send(response, 503, 'busy, try again', { 'Retry-After': '1' });
    else send(response, 500, 'internal error');
    return;
  }
  if (!found) {
    send(response, 404, 'not found');
    return;
  }
  const { handle: file, info, encoding } = found;
  response.writeHead(200, {
    'Content-Type': TYPES[extname(path)] ?? 'application/octet-stream',
    'Content-Length': info.size,
    ...(encoding && { 'Content-Encoding': encoding }),
    // Every file's answer may depend on the header, so caches keep them apart.
    Vary: 'Accept-Encoding',
    'Cache-Control': 'no-cache',
    ...SECURITY_HEADERS,
  });
  if (request.method === 'HEAD') {
    response.end();
    await file.close();
    return;
  }
  // pipeline destroys the file's stream, and so closes it, however the
  // response ends: finished, failed, or abandoned by the client. A read
  // error after the headers can only cut the response short.
  pipeline(file.createReadStream(), response, () => {});
}

// How long a client may take, in milliseconds: to send its request's
// headers and the whole request, to stay connected between requests, and to
// leave a connection quiet (a download it does not read included).
export const DEFAULT_TIMEOUTS = Object.freeze({ headers: 10_000, request: 30_000, keepAlive: 5_000, idle: 30_000 });

// Resolves once listening, with the URL and a close() that stops the server.
export async function startServer({ port = 8080, host = '127.0.0.1', root = SITE_DIR, timeouts = {} } = {}) {
  const { headers, request, keepAlive, idle } = { ...DEFAULT_TIMEOUTS, ...timeouts };
  // The real path, so that files are compared with what realpath gives them.
  const base = await realpath(resolve(root));
  const server = createServer({
    headersTimeout: headers,
    requestTimeout: request,
    keepAliveTimeout: keepAlive,
    // How often the first two are checked.
    connectionsCheckingInterval: Math.max(10, Math.min(headers, request) / 4),
  }, (incoming, response) => {
    handle(base, incoming, response).catch(() => {
      if (!response.headersSent) send(response, 500, 'internal error');
      else response.destroy();
    });
  });
  // Without a 'timeout' listener a quiet socket is destroyed.
  server.setTimeout(idle);
  return new Promise((resolveStart, rejectStart) => {
    server.once('error', rejectStart);
    server.listen(port, host, () => {
      server.off('error', rejectStart);
      // Once listening, a failed accept (out of descriptors) drops that one
      // connection; it must not end the server.
      server.on('error', (error) => console.error(`serve: ${error.message}`));
      const { port: actual } = server.address();
      resolveStart({
        server,
        url: `http://${host}:${actual}/`,
        close: () => new Promise((done) => server.close(done)),
      });
    });
  });
}

// SERVE_TIMEOUT_MS, if set, sets every timeout to that many milliseconds
// (keep-alive to at most the default), for tests and for trying it out.
function timeoutsFromEnvironment() {
  const text = process.env.SERVE_TIMEOUT_MS;
  if (text === undefined) return {};
  const ms = Number(text);
  if (!Number.isInteger(ms) || ms < 1) {
    console.error(`serve: SERVE_TIMEOUT_MS must be a positive integer, got "${text}"`);
    process.exit(1);
  }
  return { headers: ms, request: ms, keepAlive: Math.min(ms, DEFAULT_TIMEOUTS.keepAlive), idle: ms };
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
  const { url } = await startServer({ port, timeouts: timeoutsFromEnvironment() }).catch((error) => {
    console.error(`serve: cannot listen on 127.0.0.1:${port}: ${error.message}`);
    process.exit(1);
  });
  console.log(`Lab running at ${url} (Ctrl+C to stop)`);
}
