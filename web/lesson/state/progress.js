// What the student has done, kept in localStorage per page (its path, so the
// served lesson and the single file keep separate records): each task's
// answers as typed, whether it was checked and whether it was right, and the
// practice seed. Storage may be missing (private mode), full or refuse
// access; then progress lasts as long as the page and nothing fails.
const VERSION = 1;

export function createProgress(storageKey) {
  let storage = null;
  try {
    storage = window.localStorage;
  } catch {
    // Access denied (a sandboxed frame, cookies blocked): keep it in memory.
  }

  function read() {
    try {
      const saved = JSON.parse(storage?.getItem(storageKey) ?? 'null');
      if (saved?.version === VERSION && saved.tasks && typeof saved.tasks === 'object') return saved;
    } catch {
      // Unreadable or not ours: start afresh.
    }
    return { version: VERSION, tasks: {} };
  }

  let record = read();
  function write() {
    try {
      storage?.setItem(storageKey, JSON.stringify(record));
    } catch {
      // Full or refused: the record stays in memory.
    }
  }

  return {
    // A task's record, { answers, checked, correct, ... }, or an empty one.
    task: (name) => ({ answers: {}, checked: false, correct: false, ...record.tasks[name] }),
    update(name, changes) {
      record.tasks[name] = { ...this.task(name), ...changes };
      write();
    },
    all: () => record.tasks,
    clear() {
      record = { version: VERSION, tasks: {} };
      try {
        storage?.removeItem(storageKey);
      } catch {
        // As for write.
      }
    },
  };
}

// One key per page: the lesson's path, and its single-file mode by its own file's.
export const storageKeyFor = (location) => `accel-lab:lesson:${location.pathname}`;
