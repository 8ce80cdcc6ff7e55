// A note element shows its text, or hides when there is none. Text only:
// notes quote links and core messages, which are never markup.
export function showNote(element, text) {
  element.textContent = text;
  element.hidden = !text;
}
