// The sorting task: each example's kind of error, and what each kind changes
// in J a = τ − B v + d. Feedback after a check says, for every example, what
// it changes; the kinds are named in the page's select lists.
export const KINDS = {
  parameter: { name: 'parameter uncertainty', changes: 'changes a coefficient, J or B, of J a = τ − B v + d' },
  disturbance: { name: 'physical disturbance', changes: 'adds a real torque on the joint: the d of J a = τ − B v + d' },
  measurement: { name: 'measurement noise', changes: 'changes the v the controller reads (and so the τ it sends), not the joint' },
  missing: { name: 'missing physics', changes: 'needs a term or a state that J a = τ − B v + d does not have' },
};

export const EXAMPLES = {
  push: { kind: 'disturbance', why: 'A push is a torque from outside that really acts on the joint.' },
  sensor: { kind: 'measurement', why: 'The joint moves as before; only the reported speed is off.' },
  belt: { kind: 'missing', why: 'A stretching belt stores energy and adds a state a single rigid inertia cannot show.' },
  inertia: { kind: 'parameter', why: 'J is in the equation; only its value is off.' },
  friction: { kind: 'missing', why: 'Holding still until a threshold is not viscous damping: it needs a friction rule the equation lacks.' },
  grease: { kind: 'parameter', why: 'The damping is still viscous, −B v; its coefficient B changes.' },
};

// answers: { example: kind or '' }. Returns { errors } if any is unsorted,
// else { correct, items: { example: { right, text } } }.
export function gradeSorting(answers) {
  const unsorted = Object.keys(EXAMPLES).filter((name) => !KINDS[answers[name]]);
  if (unsorted.length > 0) return { errors: Object.fromEntries(unsorted.map((name) => [name, 'Choose a kind.'])) };
  const items = Object.fromEntries(Object.entries(EXAMPLES).map(([name, { kind, why }]) => {
    const chosen = KINDS[answers[name]];
    const right = answers[name] === kind;
    const verdict = right ? `Right: ${chosen.name}.` : `Not ${chosen.name} (which ${chosen.changes}): this is ${KINDS[kind].name}.`;
    return [name, { right, text: `${verdict} ${why} This kind ${KINDS[kind].changes}.` }];
  }));
  return { correct: Object.values(items).every((item) => item.right), items };
}
