// A lesson in a frame tells its host each checked attempt, so a course page
// can record completion. The message, posted to the parent after each check:
//   { type: 'accel-lab:attempt', version: 1, step | exercise, correct, answers }
// (answers: what the student entered, by data-answer key, as text; practice
// adds its seed). With events=1 the same attempt also comes as the lab's
// versioned event (host-events.js), so one listener hears both:
//   { type: 'accel-lab:event', version: 1, name: 'attempt', state, detail }
// detail being the attempt above without type and version, state the
// lesson's lab's getState() (null where the task has no lab). Nothing else
// leaves the page. targetOrigin is '*': the lesson cannot know its host, and
// an attempt is the student's own input.
import { EVENT_MESSAGE } from '../../lab/entry/host-events.js';

export function postAttempt(attempt, { events = false, state = null } = {}) {
  const host = window.parent;
  if (host === window) return;
  host.postMessage({ type: 'accel-lab:attempt', version: 1, ...attempt }, '*');
  if (events) host.postMessage({ ...EVENT_MESSAGE, name: 'attempt', state, detail: attempt }, '*');
}
