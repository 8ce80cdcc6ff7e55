// The single file's entry (build/dist/accel-lab.html): the core's bytes are
// bundled in (esbuild's binary loader), so the page fetches nothing and works
// opened straight from disk. The file holds two pages: the lab, and with
// ?page=lesson the lesson, whose body waits in a <template> until shown.
import wasmBinary from '../../../build/wasm/accel_core.wasm';
import { startLesson } from '../../lesson/entry/lesson-page.js';
import { useWasmBinary } from '../state/core.js';
import { startPage } from './page.js';

function showLesson() {
  const template = document.getElementById('lesson-page');
  document.title = template.dataset.title;
  document.documentElement.classList.add('lesson-page');
  document.body.replaceChildren(template.content.cloneNode(true));
}

useWasmBinary(wasmBinary);
if (new URLSearchParams(location.search).get('page') === 'lesson') {
  showLesson();
  const labPage = new URL(location.href);
  labPage.search = '';
  labPage.hash = '';
  startLesson({ labPage: labPage.href });
} else {
  startPage();
}
