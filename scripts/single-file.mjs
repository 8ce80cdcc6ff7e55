// The single file: the lab's page (public/index.html) as one HTML file with
// everything inside it — the bundle (page modules, Chart.js, the JS API and
// the core's bytes), the stylesheets and the icon — so that, opened straight
// from disk, it loads nothing. The lesson (public/lesson.html) rides along
// as a second mode: its body in a <template>, shown by ?page=lesson
// (web/lab/entry/single-file.js), its styles inline beside the lab's. Its Content-Security-Policy meta tag allows
// exactly its inline script and styles by their sha256 hashes: the same strict
// policy as the served page, with no 'unsafe-inline' and no 'unsafe-eval'.
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import { dirname } from 'node:path';

export const BUNDLE_OPTIONS = {
  bundle: true,
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
  minify: true,
  logLevel: 'warning',
};

const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

// Text that would end or confuse the element it is inlined in; esbuild
// leaves it alone, so the build refuses rather than ship a broken page.
function checkInlinable(text, tag) {
  const found = [`</${tag}`, '<!--', '<script'].find((bad) => text.toLowerCase().includes(bad));
  if (found) throw new Error(`single-file: the inlined ${tag} contains "${found}"`);
  return text;
}

const fail = (message) => { throw new Error(`single-file: ${message}`); };

// Replaces every match of pattern (at least one) with what make returns.
// A function, because the minified code is full of "$&"-like sequences a
// replacement string would expand.
function replaceTags(html, pattern, make) {
  if (!pattern.test(html)) throw new Error(`single-file: public/index.html has no ${pattern}`);
  return html.replace(new RegExp(pattern, 'g'), make);
}

// The lesson's body and title in a template at the end of the lab's body,
// its stylesheet linked beside the lab's (and so inlined with them), and the
// links between the two pages pointed at the file's two modes.
function withLesson(html, lesson) {
  const [, title] = lesson.match(/<title>([^<]*)<\/title>/) ?? fail('lesson.html has no <title>');
  const [, body] = lesson.match(/<body>([\s\S]*)<\/body>/) ?? fail('lesson.html has no <body>');
  const template = `<template id="lesson-page" data-title="${title}">${body}</template>\n`;
  let out = replaceTags(html, /<\/body>/, (tag) => `${template}${tag}`);
  out = replaceTags(out, /<link rel="stylesheet" href="lab\.css">/, (tag) => `${tag}\n  <link rel="stylesheet" href="lesson.css">`);
  out = replaceTags(out, /href="lesson\.html"/, () => 'href="?page=lesson"');
  return replaceTags(out, /href="index\.html"/, () => 'href="?"');
}

export async function buildSingleFile(root, outFile) {
  const publicFile = (name) => readFile(`${root}public/${name}`, 'utf8');
  const bundled = await build({
    ...BUNDLE_OPTIONS,
    entryPoints: [`${root}web/lab/entry/single-file.js`],
    loader: { '.wasm': 'binary' },
    write: false,
  });
  const script = checkInlinable(bundled.outputFiles[0].text, 'script');
  const styles = [];
  let html = await publicFile('index.html');

  html = withLesson(html, await publicFile('lesson.html'));
  html = replaceTags(html, /<link rel="stylesheet" href="([\w.-]+)">/, (_tag, name) => {
    styles.push(name);
    return `<style data-file="${name}"></style>`;
  });
  const styleText = Object.fromEntries(await Promise.all(styles.map(async (name) => [name, checkInlinable(await publicFile(name), 'style')])));
  html = html.replace(/<style data-file="([\w.-]+)"><\/style>/g, (_tag, name) => `<style>${styleText[name]}</style>`);

  // The core's bytes are in the script: nothing to preload.
  html = replaceTags(html, /\n *<link rel="preload" href="accel_core\.wasm"[^>]*>/, () => '');
  html = replaceTags(html, /<script type="module" src="lab\.js"><\/script>/, () => `<script type="module">${script}</script>`);
  const icon = Buffer.from(await publicFile('favicon.svg')).toString('base64');
  html = replaceTags(html, /<link rel="icon" href="favicon\.svg"/, () => `<link rel="icon" href="data:image/svg+xml;base64,${icon}"`);

  const policy = [
    "default-src 'none'",
    `script-src ${sha256(script)} 'wasm-unsafe-eval'`,
    `style-src ${Object.values(styleText).map(sha256).join(' ')}`,
    'img-src data:',
    // The Share and embed dialog's preview: this file, framed.
    "frame-src 'self' file:",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
  html = replaceTags(html, /<meta charset="utf-8">/, (tag) => `${tag}\n  <meta http-equiv="Content-Security-Policy" content="${policy}">`);

  await mkdir(dirname(outFile), { recursive: true });
  await writeFile(outFile, html);
}
