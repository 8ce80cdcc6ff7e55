// A student's answer as a number: a decimal (-0.8333), a fraction (-5/6) or
// an expression of numbers with + - * / and parentheses (-1 + 0.2*(-2)).
// Nothing else: no names, no exponents, no other operators. A parser of its
// own, never eval, so typed text can only ever be arithmetic. It never
// throws: the result is { value } or { error }, the error a short sentence
// for the student with what they typed quoted.
//
// Grammar (spaces anywhere between tokens):
//   sum     = product { ("+" | "-") product }
//   product = signed { ("*" | "/") signed }
//   signed  = { "+" | "-" } primary
//   primary = number | "(" sum ")"
//   number  = digits [ "." digits ] | "." digits     (also "3." )

// Long enough for any hand-written working, short enough to quote back
// (and to keep every value finite, see parseAnswer).
export const MAX_ANSWER_LENGTH = 100;
// Parentheses nest at most this deep, so no input can exhaust the stack.
const MAX_DEPTH = 20;

// The minus sign students copy from the page (U+2212) and the hyphen are one
// operator; so are × and * and ÷ and /.
const SAME_AS = { '−': '-', '×': '*', '÷': '/' };
const OPERATORS = '+-*/()';

class AnswerError extends Error {}
const fail = (message) => { throw new AnswerError(message); };

const APPLY = {
  '+': (a, b) => a + b,
  '-': (a, b) => a - b,
  '*': (a, b) => a * b,
  '/': (a, b) => (b === 0 ? fail('Division by zero.') : a / b),
};

function tokenize(text) {
  const tokens = [];
  let i = 0;
  while (i < text.length) {
    const char = SAME_AS[text[i]] ?? text[i];
    if (/\s/.test(char)) {
      i += 1;
    } else if (OPERATORS.includes(char)) {
      tokens.push({ kind: char, text: text[i] });
      i += 1;
    } else if (/[\d.]/.test(char)) {
      const start = i;
      while (i < text.length && /[\d.,]/.test(text[i])) i += 1;
      const written = text.slice(start, i);
      if (written.includes(',')) fail(`Write decimals with a point: “${written}” is not a number here.`);
      if (!/^(?:\d+\.?\d*|\.\d+)$/.test(written)) fail(`“${written}” is not a number.`);
      tokens.push({ kind: 'number', text: written, value: Number(written) });
    } else if (char === ',') {
      fail('Write decimals with a point (0.5), not a comma.');
    } else {
      // A whole surrogate pair, so an emoji is quoted as itself.
      const shown = String.fromCodePoint(text.codePointAt(i));
      fail(`Only numbers and + − * / ( ) are allowed; “${shown}” is not.`);
    }
  }
  return tokens;
}

function parseTokens(tokens) {
  let at = 0;
  const peek = () => tokens[at];
  const describe = (token) => (token ? `“${token.text}”` : 'the end');

  function primary(depth) {
    const token = peek();
    if (!token) fail(tokens.length ? `The answer ends after “${tokens.at(-1).text}”: a number is missing.` : 'Enter a number.');
    if (token.kind === 'number') {
      at += 1;
      return token.value;
    }
    if (token.kind === '(') {
      if (depth >= MAX_DEPTH) fail(`Parentheses nest more than ${MAX_DEPTH} deep.`);
      at += 1;
      const value = sum(depth + 1);
      if (peek()?.kind !== ')') fail('A “(” is not closed.');
      at += 1;
      return value;
    }
    return fail(`A number is missing before ${describe(token)}.`);
  }

  function signed(depth) {
    let sign = 1;
    while (peek()?.kind === '+' || peek()?.kind === '-') {
      if (peek().kind === '-') sign = -sign;
      at += 1;
    }
    return sign * primary(depth);
  }

  // One level of left-associative operators over the level below it.
  function chain(operators, next, depth) {
    let value = next(depth);
    while (operators.includes(peek()?.kind)) {
      const operator = peek().kind;
      at += 1;
      value = APPLY[operator](value, next(depth));
    }
    return value;
  }
  const product = (depth) => chain('*/', signed, depth);
  const sum = (depth) => chain('+-', product, depth);

  const value = sum(0);
  const rest = peek();
  if (rest) {
    fail(rest.kind === ')'
      ? 'A “)” has no “(” before it.'
      : `An operator is missing before ${describe(rest)}.`);
  }
  return value;
}

/** text → { value } (a finite number) or { error } (a sentence). */
export function parseAnswer(text) {
  if (typeof text !== 'string' || text.trim() === '') return { error: 'Enter a number.' };
  if (text.length > MAX_ANSWER_LENGTH) return { error: `The answer is too long (at most ${MAX_ANSWER_LENGTH} characters).` };
  try {
    // Always finite: a division by zero is refused, and in 100 characters
    // no product or quotient reaches 1e308 (digits only add up).
    const value = parseTokens(tokenize(text));
    // -0 (as in "-0" or "0*-1") is zero.
    return { value: value === 0 ? 0 : value };
  } catch (error) {
    if (error instanceof AnswerError) return { error: error.message };
    throw error;
  }
}
