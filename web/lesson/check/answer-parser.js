// A student's answer as a number: a decimal (-0.8333), a fraction (-5/6) or
// an expression of numbers with + - * / and parentheses (-1 + 0.2*(-2)).
// Nothing else: no names, no exponents, no other operators. A parser of its
// own, never eval, so typed text can only ever be arithmetic. It never
// throws: the result is { value } or { error }, the error a short sentence
// for the student with what they typed quoted, in t's words. Where the
// language writes a decimal comma (decimal-comma.js), "0,5" is 0.5 too; a
// number with both marks is refused rather than read as grouped digits.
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

import { translator } from '../../lab/state/i18n.js';
import { usesDecimalComma } from '../../lab/state/decimal-comma.js';

const ENGLISH = translator('en');

// A refusal: its message key and the values it quotes.
class AnswerError extends Error {
  constructor(key, params = {}) {
    super(key);
    Object.assign(this, { key, params });
  }
}
const fail = (key, params) => { throw new AnswerError(key, params); };

const APPLY = {
  '+': (a, b) => a + b,
  '-': (a, b) => a - b,
  '*': (a, b) => a * b,
  '/': (a, b) => (b === 0 ? fail('lessonMsg.answer.divisionByZero') : a / b),
};

function tokenize(text, decimalComma) {
  const tokens = [];
  let i = 0;
  while (i < text.length) {
    const char = SAME_AS[text[i]] ?? text[i];
    if (/\s/.test(char)) {
      i += 1;
    } else if (OPERATORS.includes(char)) {
      tokens.push({ kind: char, text: text[i] });
      i += 1;
    } else if (/[\d.]/.test(char) || (decimalComma && char === ',')) {
      const start = i;
      while (i < text.length && /[\d.,]/.test(text[i])) i += 1;
      const written = text.slice(start, i);
      const marks = written.match(/[.,]/g) ?? [];
      if (written.includes(',') && !decimalComma) fail('lessonMsg.answer.commaHere', { written });
      const decimal = marks.length === 1 ? written.replace(',', '.') : written;
      if (!/^(?:\d+\.?\d*|\.\d+)$/.test(decimal)) fail('lessonMsg.answer.notANumber', { written });
      tokens.push({ kind: 'number', text: written, value: Number(decimal) });
    } else if (char === ',') {
      fail(decimalComma ? 'lessonMsg.answer.notANumber' : 'lessonMsg.answer.comma', { written: char });
    } else {
      // A whole surrogate pair, so an emoji is quoted as itself.
      const shown = String.fromCodePoint(text.codePointAt(i));
      fail('lessonMsg.answer.notAllowed', { shown });
    }
  }
  return tokens;
}

function parseTokens(tokens, t) {
  let at = 0;
  const peek = () => tokens[at];
  const describe = (token) => (token ? `“${token.text}”` : t('lessonMsg.answer.theEnd'));

  function primary(depth) {
    const token = peek();
    if (!token) fail(tokens.length ? 'lessonMsg.answer.endsAfter' : 'lessonMsg.answer.enter', { last: tokens.at(-1)?.text });
    if (token.kind === 'number') {
      at += 1;
      return token.value;
    }
    if (token.kind === '(') {
      if (depth >= MAX_DEPTH) fail('lessonMsg.answer.tooDeep', { depth: MAX_DEPTH });
      at += 1;
      const value = sum(depth + 1);
      if (peek()?.kind !== ')') fail('lessonMsg.answer.notClosed');
      at += 1;
      return value;
    }
    return fail('lessonMsg.answer.numberMissing', { before: describe(token) });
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
    fail(rest.kind === ')' ? 'lessonMsg.answer.notOpened' : 'lessonMsg.answer.operatorMissing', { before: describe(rest) });
  }
  return value;
}

/** text → { value } (a finite number) or { error } (a sentence in t's language). */
export function parseAnswer(text, t = ENGLISH, lang = 'en') {
  if (typeof text !== 'string' || text.trim() === '') return { error: t('lessonMsg.answer.enter') };
  if (text.length > MAX_ANSWER_LENGTH) return { error: t('lessonMsg.answer.tooLong', { most: MAX_ANSWER_LENGTH }) };
  try {
    // Always finite: a division by zero is refused, and in 100 characters
    // no product or quotient reaches 1e308 (digits only add up).
    const value = parseTokens(tokenize(text, usesDecimalComma(lang)), t);
    // -0 (as in "-0" or "0*-1") is zero.
    return { value: value === 0 ? 0 : value };
  } catch (error) {
    if (error instanceof AnswerError) return { error: t(error.key, error.params) };
    throw error;
  }
}
