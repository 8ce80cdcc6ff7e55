// The served page's entry, bundled to build/site/lab.js: the core's .wasm is
// fetched from beside the bundle.
import { startPage } from './page.js';

startPage();
