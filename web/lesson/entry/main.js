// The served lesson's entry, bundled to build/site/lesson.js: the core's
// .wasm is fetched from beside the bundle, and the lab's own page is
// index.html beside the lesson.
import { startLesson } from './lesson-page.js';

startLesson({ labPage: new URL('index.html', location.href).href });
