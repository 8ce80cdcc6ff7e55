// Locked values (locks.js) as the student sees them: the control read-only,
// marked aria-disabled, with a note saying it is locked for the task; the
// Certified switch likewise; and each preset or named position that would
// change a locked value unavailable. The state refuses such changes anyway
// (mount-lab.js); this makes it visible and stops the click before it acts.
import { conflictsWithLocks } from '../state/locks.js';
import { POSITIONS, findPreset, presetParameters } from '../state/presets.js';

// Capture-phase, before the button's or radio's own listener.
function stopIfUnavailable(event) {
  const target = event.target.closest('[aria-disabled="true"]');
  if (!target) return;
  event.preventDefault();
  event.stopImmediatePropagation();
}

export function createLockView(root, idFor) {
  root.addEventListener('click', stopIfUnavailable, true);
  root.addEventListener('keydown', (event) => {
    if (event.target.matches?.('input[type="range"][aria-disabled="true"]') && !event.key.startsWith('Tab')) event.preventDefault();
  }, true);
  const mark = (element, locked) => {
    if (locked) element.setAttribute('aria-disabled', 'true');
    else element.removeAttribute('aria-disabled');
  };

  function lockControl(control, locked, note) {
    control.classList.toggle('is-locked', locked);
    const inputs = [...control.querySelectorAll('input')];
    inputs.forEach((input) => mark(input, locked));
    const box = control.querySelector('input.number-box');
    if (box) box.readOnly = locked;
    const id = idFor(`${control.dataset.key ?? control.dataset.part}-lock`);
    let noteElement = root.querySelector(`[id="${id}"]`);
    if (locked && !noteElement) {
      noteElement = Object.assign(document.createElement('p'), { className: 'lock-note', id });
      (control.querySelector('.control-head') ?? control).after(noteElement);
      for (const input of inputs) input.setAttribute('aria-describedby', `${noteElement.id} ${input.getAttribute('aria-describedby') ?? ''}`.trim());
    }
    if (!locked && noteElement) {
      for (const input of inputs) input.setAttribute('aria-describedby', input.getAttribute('aria-describedby').replace(noteElement.id, '').trim());
      noteElement.remove();
    }
    if (noteElement) noteElement.textContent = note;
  }

  return {
    render(state, t) {
      const note = t('lock.note');
      for (const control of root.querySelectorAll('.control[data-key]')) lockControl(control, state.lock.includes(control.dataset.key), note);
      const certified = root.querySelector('[data-part="certified"]');
      if (certified) lockControl(certified, state.lock.includes('certified'), note);
      const yLock = root.querySelector('[data-part="yLock"]');
      if (yLock) lockControl(yLock, state.lock.includes('yLock'), note);
      // A menu cannot be held by aria-disabled: a locked one is disabled.
      for (const menu of root.querySelectorAll('label.menu[data-part]')) {
        const locked = state.lock.includes(menu.dataset.part);
        lockControl(menu, locked, note);
        menu.querySelector('select').disabled = locked;
      }
      for (const name of ['pin', 'clear-pins']) {
        const button = root.querySelector(`[data-part="${name}"]`);
        if (button) mark(button, state.lock.includes('pin'));
      }
      const more = root.querySelector('[data-part="more-samples"]');
      if (more) mark(more, state.lock.includes('samples'));
      for (const button of root.querySelectorAll('button[data-preset]')) {
        mark(button, conflictsWithLocks(state, presetParameters(findPreset(button.dataset.preset))));
      }
      for (const radio of root.querySelectorAll('label.position > input')) {
        mark(radio, conflictsWithLocks(state, POSITIONS[Number(radio.value)].at));
      }
    },
  };
}
