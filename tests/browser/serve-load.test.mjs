// The static server under clients that misbehave, run as its own process so
// that its file descriptors can be counted (/proc/PID/fd): downloads
// abandoned after one chunk, clients that send their request a byte at a
// time or never read, and a descriptor limit too small for them all. The
// server must close what each client leaves, cut the slow ones off by its
// timeouts (short here, by SERVE_TIMEOUT_MS) and never exit.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { connect } from 'node:net';
import { after, test } from 'node:test';
import { setTimeout as sleep } from 'node:timers/promises';
import { fileURLToPath } from 'node:url';

const SERVE = fileURLToPath(new URL('../../scripts/serve.mjs', import.meta.url));
const TIMEOUT_MS = 400;
const servers = [];
after(() => servers.forEach(({ child }) => child.kill()));

// scripts/serve.mjs as it runs for npm start, on a free port, optionally
// under `ulimit -n`.
// timeoutMs: every timeout; the default's 10 s leaves a loaded machine time to answer.
async function startServe({ openFiles, timeoutMs = 10_000 } = {}) {
  const command = openFiles ? ['bash', ['-c', `ulimit -n ${openFiles} && exec node "$0"`, SERVE]] : ['node', [SERVE]];
  const child = spawn(...command, { env: { ...process.env, PORT: '0', SERVE_TIMEOUT_MS: String(timeoutMs) } });
  const server = { child, exited: null, stderr: '' };
  servers.push(server);
  child.on('exit', (code, signal) => { server.exited = { code, signal }; });
  child.stderr.on('data', (chunk) => { server.stderr += chunk; });
  const url = await new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const found = /Lab running at (\S+)/.exec(out);
      if (found) resolve(found[1]);
    });
    child.on('exit', () => reject(new Error(`serve exited: ${server.stderr}`)));
  });
  return Object.assign(server, { url, port: Number(new URL(url).port), descriptors: () => readdirSync(`/proc/${child.pid}/fd`).length });
}

// A request written by hand, so that it can be cut short or dribbled.
function request(port, path) {
  return `GET ${path} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\n\r\n`;
}

// Reads the first chunk of path, then hangs up. Resolves to that chunk's head.
function abortedDownload(port, path) {
  return new Promise((resolve, reject) => {
    const socket = connect(port, '127.0.0.1', () => socket.write(request(port, path)));
    socket.once('data', (chunk) => {
      socket.destroy();
      resolve(chunk.toString('latin1', 0, 12));
    });
    socket.on('error', reject);
  });
}

// The status of a plain GET, or the error's code.
function statusOf(port, path) {
  return new Promise((resolve) => {
    const socket = connect(port, '127.0.0.1', () => socket.write(request(port, path)));
    socket.once('data', (chunk) => {
      socket.destroy();
      resolve(Number(chunk.toString('latin1', 9, 12)));
    });
    socket.on('error', (error) => resolve(error.code));
    socket.on('close', () => resolve('closed'));
  });
}

async function settles(measure, expected, what) {
  for (let i = 0; i < 100 && measure() > expected; ++i) await sleep(50);
  assert.ok(measure() <= expected, `${what}: ${measure()} > ${expected}`);
}

test('10^4 abandoned downloads of a large file leave the descriptor count flat', { timeout: 120_000 }, async () => {
  const server = await startServe();
  assert.equal(await statusOf(server.port, '/'), 200);
  const baseline = server.descriptors();
  const counts = [];
  for (let round = 0; round < 100; ++round) {
    const heads = await Promise.all(Array.from({ length: 100 }, () => abortedDownload(server.port, '/lab.js.map')));
    assert.ok(heads.every((head) => head === 'HTTP/1.1 200'), heads[0]);
    if (round % 25 === 24) counts.push(server.descriptors());
  }
  await settles(server.descriptors, baseline, 'descriptors after the aborts');
  // Never more than the 100 clients of one round, and their files, at a time.
  assert.ok(counts.every((count) => count < baseline + 2 * 100 + 10), `${counts} from ${baseline}`);
  assert.equal(await statusOf(server.port, '/lab.js.map'), 200);
  assert.equal(server.exited, null);
});

test('slow, silent and stalled clients are cut off by the timeouts', { timeout: 60_000 }, async () => {
  const server = await startServe({ timeoutMs: TIMEOUT_MS });
  const baseline = server.descriptors();
  const closedAfter = (socket) => new Promise((resolve) => {
    const start = performance.now();
    socket.on('error', () => {});
    socket.on('close', () => resolve(performance.now() - start));
  });
  const clients = [];
  // Slowloris: a request a byte every 50 ms, never finished.
  for (let i = 0; i < 20; ++i) {
    const socket = connect(server.port, '127.0.0.1');
    const text = request(server.port, '/lab.js.map');
    let at = 0;
    const timer = setInterval(() => { if (at < text.length - 2) socket.write(text[at++]); }, 50);
    socket.on('close', () => clearInterval(timer));
    clients.push(closedAfter(socket));
  }
  // Silent: connected, nothing sent.
  for (let i = 0; i < 20; ++i) clients.push(closedAfter(connect(server.port, '127.0.0.1')));
  const closed = await Promise.all(clients);
  // Each is closed after about one timeout: not before it, and well before ten.
  assert.ok(closed.every((ms) => ms > TIMEOUT_MS * 0.9 && ms < TIMEOUT_MS * 10), closed.map(Math.round).join(' '));
  await settles(server.descriptors, baseline, 'descriptors after the timeouts');

  // Stalled: downloads that are never read. The clients cannot see the close
  // behind the unread data, so the server's count shows it: their sockets
  // and files are closed while the clients still hold their ends.
  const stalled = Array.from({ length: 20 }, () => {
    const socket = connect(server.port, '127.0.0.1', () => socket.write(request(server.port, '/lab.js.map')));
    socket.pause();
    return socket;
  });
  let most = 0;
  for (let i = 0; i < 40 && most < baseline + 20; ++i, await sleep(10)) most = Math.max(most, server.descriptors());
  assert.ok(most >= baseline + 20, `the stalled downloads are open: ${most} from ${baseline}`);
  await settles(server.descriptors, baseline, 'descriptors with the stalled clients still connected');
  stalled.forEach((socket) => socket.destroy());
  assert.equal(await statusOf(server.port, '/'), 200);
  assert.equal(server.exited, null);
});

test('out of descriptors, the server answers 503 or drops the connection, and stays up', { timeout: 60_000 }, async () => {
  const server = await startServe({ openFiles: 40 });
  const baseline = server.descriptors();
  // Sixty stalled downloads need a socket and a file each: far beyond the limit.
  const sockets = [];
  const answers = await Promise.all(Array.from({ length: 60 }, () => new Promise((resolve) => {
    const socket = connect(server.port, '127.0.0.1', () => socket.write(request(server.port, '/lab.js.map')));
    sockets.push(socket);
    socket.once('data', (chunk) => resolve(Number(chunk.toString('latin1', 9, 12))));
    socket.on('error', (error) => resolve(error.code));
    socket.on('close', () => resolve('closed'));
  })));
  const tally = Object.fromEntries([...new Set(answers)].map((answer) => [answer, answers.filter((a) => a === answer).length]));
  // Some are answered (200 while files can still be opened, 503 after); the
  // rest, beyond what the process can accept, are closed at once.
  assert.ok(tally[503] > 0, JSON.stringify(tally));
  assert.ok(Object.keys(tally).every((answer) => ['200', '503', 'closed', 'ECONNRESET'].includes(answer)), JSON.stringify(tally));
  assert.equal(server.exited, null, server.stderr);
  sockets.forEach((socket) => socket.destroy());
  await settles(server.descriptors, baseline, 'descriptors once the clients left');
  assert.equal(await statusOf(server.port, '/lab.js.map'), 200);
  assert.equal(server.exited, null, server.stderr);
});
