// The project's static server: the types the browser needs (application/wasm
// for streaming compilation), the security headers, 404s and no way out of
// build/site.
import assert from 'node:assert/strict';
import { request } from 'node:http';
import { after, before, test } from 'node:test';
import { startServer } from '../../scripts/serve.mjs';

let server;
before(async () => { server = await startServer({ port: 0 }); });
after(async () => { await server?.close(); });

// A raw request, so that paths reach the server exactly as written.
function get(path) {
  const { hostname, port } = new URL(server.url);
  return new Promise((resolve, reject) => {
    request({ hostname, port, path, method: 'GET' }, (response) => {
      let body = '';
      response.on('data', (chunk) => { body += chunk; });
      response.on('end', () => resolve({ status: response.statusCode, headers: response.headers, body }));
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
    assert.match(response.headers['content-security-policy'], /script-src 'self' 'wasm-unsafe-eval'/);
  }
});

test('lets other pages frame the lab, for embed mode', async () => {
  const { headers } = await get('/?embed=1');
  assert.equal(headers['x-frame-options'], undefined);
  assert.doesNotMatch(headers['content-security-policy'], /frame-ancestors/);
});

test('serves the mount API\'s bundle and the demo', async () => {
  for (const path of ['/accel-lab.js', '/demo.html', '/demo.js']) assert.equal((await get(path)).status, 200, path);
});

test('answers 404 for a missing file', async () => {
  assert.equal((await get('/nothing-here.js')).status, 404);
});

test('never serves a file outside build/site', async () => {
  for (const path of ['/../../package.json', '/..%2f..%2fpackage.json', '/%2e%2e/%2e%2e/package.json',
    '/..\\..\\package.json', '/%00']) {
    const response = await get(path);
    assert.ok([403, 404].includes(response.status), `${path}: ${response.status}`);
    assert.ok(!response.body.includes('"name"'), path);
  }
});
