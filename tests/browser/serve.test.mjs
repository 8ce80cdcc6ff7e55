// The project's static server: the types the browser needs (application/wasm
// for streaming compilation), the security headers, 404s and no way out of
// its folder (.., encoded separators, dotfiles, a symbolic link leading out),
// and the precompressed siblings build-site.mjs writes, where accepted.
// serve-load.test.mjs runs it against clients that misbehave.
import assert from 'node:assert/strict';
import { mkdir, mkdtemp, readFile, rm, symlink, utimes, writeFile } from 'node:fs/promises';
import { request } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { brotliDecompressSync, gunzipSync, gzipSync } from 'node:zlib';
import { CONTENT_SECURITY_POLICY, SITE_DIR, accepts, startServer } from '../../scripts/serve.mjs';

let server;
before(async () => { server = await startServer({ port: 0 }); });
after(async () => { await server?.close(); });

// A raw request, so that paths reach the server exactly as written.
// bytes: the body as it came, still encoded.
function get(path, { method = 'GET', to = server, headers = {} } = {}) {
  const { hostname, port } = new URL(to.url);
  return new Promise((resolve, reject) => {
    request({ hostname, port, path, method, headers }, (response) => {
      const chunks = [];
      response.on('data', (chunk) => { chunks.push(chunk); });
      response.on('end', () => {
        const bytes = Buffer.concat(chunks);
        resolve({ status: response.statusCode, headers: response.headers, bytes, body: bytes.toString() });
      });
    }).on('error', reject).end();
  });
}

test('listens on 127.0.0.1 at the port it reports', () => {
  assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
});

test('serves the page, the bundle and the core with their types', async () => {
  for (const [path, type] of [['/', 'text/html'], ['/lab.js', 'text/javascript'], ['/lab.css', 'text/css'],
    ['/accel_core.wasm', 'application/wasm'], ['/favicon.svg', 'image/svg+xml']]) {
    const response = await get(path);
    assert.equal(response.status, 200, path);
    assert.ok(response.headers['content-type'].startsWith(type), `${path}: ${response.headers['content-type']}`);
    assert.equal(response.headers['content-security-policy'], CONTENT_SECURITY_POLICY, path);
    assert.equal(response.headers['x-content-type-options'], 'nosniff', path);
  }
});

test('sends the brotli or gzip sibling where accepted, which decodes to the very file, and the file itself otherwise', async () => {
  const decode = { br: brotliDecompressSync, gzip: gunzipSync, none: (bytes) => bytes };
  for (const [path, file, type] of [['/', 'index.html', 'text/html'], ['/lab.js', 'lab.js', 'text/javascript'],
    ['/lab.css', 'lab.css', 'text/css'], ['/accel_core.wasm', 'accel_core.wasm', 'application/wasm']]) {
    const plain = await readFile(join(SITE_DIR, file));
    for (const [acceptEncoding, encoding] of [['gzip, deflate, br', 'br'], ['br', 'br'], ['gzip, deflate', 'gzip'],
      ['br;q=0, gzip;q=0.5', 'gzip'], ['*', 'br'], ['identity', 'none'], ['*;q=0', 'none'], [undefined, 'none']]) {
      const what = `${path} with Accept-Encoding ${acceptEncoding}`;
      const response = await get(path, { headers: acceptEncoding === undefined ? {} : { 'Accept-Encoding': acceptEncoding } });
      assert.equal(response.status, 200, what);
      assert.equal(response.headers['content-encoding'], encoding === 'none' ? undefined : encoding, what);
      assert.equal(response.headers.vary, 'Accept-Encoding', what);
      assert.ok(response.headers['content-type'].startsWith(type), what);
      assert.equal(response.headers['content-security-policy'], CONTENT_SECURITY_POLICY, what);
      assert.equal(Number(response.headers['content-length']), response.bytes.length, what);
      assert.ok(decode[encoding](response.bytes).equals(plain), what);
      if (encoding !== 'none') assert.ok(response.bytes.length < plain.length, `${what}: ${response.bytes.length} of ${plain.length} bytes`);
    }
  }
  const head = await get('/lab.js', { method: 'HEAD', headers: { 'Accept-Encoding': 'br' } });
  assert.deepEqual([head.headers['content-encoding'], head.bytes.length], ['br', 0]);
  assert.deepEqual(['br', 'gzip', 'x'].map((encoding) => accepts('gzip;q=0.001, BR ; q=1', encoding)), [true, true, false]);
});

test('passes over a missing or stale sibling: a file rebuilt after its .gz is sent as it is', async () => {
  const root = await mkdtemp(join(tmpdir(), 'accel-serve-'));
  try {
    await writeFile(join(root, 'fresh.js'), 'export const fresh = 1;\n');
    await writeFile(join(root, 'fresh.js.gz'), gzipSync('export const fresh = 1;\n'));
    await writeFile(join(root, 'stale.js'), 'export const rebuilt = 2;\n');
    await writeFile(join(root, 'stale.js.gz'), gzipSync('export const before = 1;\n'));
    await utimes(join(root, 'stale.js.gz'), new Date(0), new Date(0));
    const own = await startServer({ port: 0, root });
    try {
      // Connection: close, so that closing the server waits for no kept-alive socket.
      const bothAccepted = { headers: { 'Accept-Encoding': 'gzip, br', Connection: 'close' } };
      const fresh = await get('/fresh.js', { to: own, ...bothAccepted });
      assert.deepEqual([fresh.headers['content-encoding'], gunzipSync(fresh.bytes).toString()], ['gzip', 'export const fresh = 1;\n']);
      const stale = await get('/stale.js', { to: own, ...bothAccepted });
      assert.deepEqual([stale.headers['content-encoding'], stale.body], [undefined, 'export const rebuilt = 2;\n']);
    } finally {
      await own.close();
    }
  } finally {
    await rm(root, { recursive: true, force: true });
  }
});

test('answers GET and HEAD only, and refuses an oversized request', async () => {
  const head = await get('/', { method: 'HEAD' });
  assert.equal(head.status, 200);
  assert.equal(head.body, '');
  for (const method of ['POST', 'PUT', 'DELETE', 'OPTIONS']) {
    const { status, headers } = await get('/', { method });
    assert.deepEqual([status, headers.allow], [405, 'GET, HEAD'], method);
  }
  assert.equal((await get(`/?q=${'x'.repeat(20_000)}`)).status, 431);
});

test('lets other pages frame the lab, for embed mode', async () => {
  const { headers } = await get('/?embed=1');
  assert.equal(headers['x-frame-options'], undefined);
  assert.doesNotMatch(headers['content-security-policy'], /frame-ancestors/);
});

test('serves the mount API\'s bundle and the demo', async () => {
  for (const path of ['/accel-lab.js', '/demo.html', '/demo.js', '/lesson.html', '/lesson.js', '/lesson.css']) assert.equal((await get(path)).status, 200, path);
});

test('answers 404 for a missing file', async () => {
  assert.equal((await get('/nothing-here.js')).status, 404);
});

test('never serves a file outside build/site', async () => {
  for (const path of ['/../../package.json', '/..%2f..%2fpackage.json', '/%2e%2e/%2e%2e/package.json',
    '/..\\..\\package.json', '/%00', '/%2e%2e%5c%2e%2e%5cpackage.json', '//../../package.json',
    'http://127.0.0.1/../../package.json', '/%252e%252e/package.json', '/%E0%A4%A']) {
    const response = await get(path);
    assert.ok([403, 404].includes(response.status), `${path}: ${response.status}`);
    assert.ok(!response.body.includes('"name"'), path);
  }
});

test('refuses an encoded separator anywhere, rather than decode it into a path', async () => {
  for (const path of ['/%2f', '/%2F', '/%5c', '/%2findex.html', '/lab.js%2f', '/%2f%2f', '/.%2f']) {
    const response = await get(path);
    assert.equal(response.status, 403, path);
    assert.ok(!response.body.includes('<html'), path);
  }
});

test('serves no dotfile and follows no symbolic link out of its folder', async () => {
  const root = await mkdtemp(join(tmpdir(), 'accel-serve-'));
  const outside = await mkdtemp(join(tmpdir(), 'accel-outside-'));
  try {
    await writeFile(join(outside, 'secret.txt'), 'secret');
    await writeFile(join(root, 'index.html'), '<!doctype html><title>ok</title>');
    await writeFile(join(root, '.env'), 'TOKEN=secret');
    await mkdir(join(root, '.git'));
    await writeFile(join(root, '.git', 'config'), 'secret');
    await symlink(join(outside, 'secret.txt'), join(root, 'link.txt'));
    await symlink(outside, join(root, 'linked-folder'));
    const own = await startServer({ port: 0, root });
    try {
      assert.equal((await get('/', { to: own })).status, 200);
      for (const path of ['/.env', '/.git/config', '/%2eenv', '/link.txt', '/linked-folder/secret.txt']) {
        const response = await get(path, { to: own });
        assert.ok([403, 404].includes(response.status), `${path}: ${response.status}`);
        assert.ok(!response.body.includes('secret'), path);
      }
    } finally {
      await own.close();
    }
  } finally {
    await rm(root, { recursive: true, force: true });
    await rm(outside, { recursive: true, force: true });
  }
});
