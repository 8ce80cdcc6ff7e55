// A lesson in a frame tells its host each checked attempt, so a course page
// can record completion. The message, posted to the parent after each check:
//   { type: 'accel-lab:attempt', version: 1, step | exercise, correct, answers }
// (answers: what the student entered, by data-answer key, as text; practice
// adds its seed). Nothing else leaves the page. targetOrigin is '*': the
// lesson cannot know its host, and an attempt is the student's own input.
export function postAttempt(attempt) {
  const host = window.parent;
  if (host === window) return;
  host.postMessage({ type: 'accel-lab:attempt', version: 1, ...attempt }, '*');
}
