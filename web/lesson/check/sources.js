// The sorting task: each example's kind of error, and what each kind changes
// in J a = τ − B v + d. Feedback after a check says, for every example, what
// it changes; the kinds are named in the page's select lists. The words are
// the catalogues' (lessonMsg.kind.NAME, .changes; lessonMsg.example.NAME),
// in t's language, English by default.
import { translator } from '../../lab/state/i18n.js';

export const KINDS = ['parameter', 'disturbance', 'measurement', 'missing'];

export const EXAMPLES = { push: 'disturbance', sensor: 'measurement', belt: 'missing', inertia: 'parameter', friction: 'missing', grease: 'parameter' };

// A kind's name, for the select lists too.
export const kindName = (kind, t) => t(`lessonMsg.kind.${kind}`);
const changes = (kind, t) => t(`lessonMsg.kind.${kind}.changes`);

// answers: { example: kind or '' }. Returns { errors } if any is unsorted,
// else { correct, items: { example: { right, text } } }.
export function gradeSorting(answers, t = translator('en')) {
  const unsorted = Object.keys(EXAMPLES).filter((name) => !KINDS.includes(answers[name]));
  if (unsorted.length > 0) return { errors: Object.fromEntries(unsorted.map((name) => [name, t('lessonMsg.chooseKind')])) };
  const items = Object.fromEntries(Object.entries(EXAMPLES).map(([name, kind]) => {
    const chosen = answers[name];
    const right = chosen === kind;
    const verdict = right ? t('lessonMsg.sortRight', { kind: kindName(chosen, t) })
      : t('lessonMsg.sortWrong', { chosen: kindName(chosen, t), changes: changes(chosen, t), kind: kindName(kind, t) });
    return [name, { right, text: t('lessonMsg.sortItem', { verdict, why: t(`lessonMsg.example.${name}`), changes: changes(kind, t) }) }];
  }));
  return { correct: Object.values(items).every((item) => item.right), items };
}
