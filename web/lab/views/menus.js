// The lab's menus, one per choice of the option schema (the sampled models'
// distribution, the plot's axis): a <select> in the part named after its key,
// setting the state and read back from it, so a link, the reset or setState
// moves the menu too.
import { optionsOfRole } from '../state/option-schema.js';

const CHOICE_KEYS = optionsOfRole('state').filter(({ type }) => type === 'choice').map(({ name }) => name);

// partOf(name): the part named name (the menu's label), or null.
export function createMenus(partOf, state) {
  const menus = CHOICE_KEYS.map((key) => [key, partOf(key)?.querySelector('select')]).filter(([, menu]) => menu);
  for (const [key, menu] of menus) menu.addEventListener('change', () => state.set({ [key]: menu.value }));
  return {
    sync(current) {
      for (const [key, menu] of menus) menu.value = current[key];
    },
  };
}
