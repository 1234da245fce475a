// Where a JSON text stops being JSON, and what is wrong there, in the app's own words: the
// engine's JSON.parse messages differ from browser to browser, are English only and do not
// always name a position, so the text is scanned again, iteratively (no recursion, whatever
// the nesting), up to the first character that cannot continue it. The scan says which rule
// of JSON is broken (a comma missing, a comma before a closing bracket, a string not closed,
// a number JSON does not write…) as a problem (a code and values, src/text/importProblem.ts)
// with its line and column; what it quotes is the file's own text.
import { problem, type ImportProblem } from './importProblem';

const WHITE = new Set([' ', '\t', '\n', '\r']);
const NUMBER = /-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?/y;
/** What a reader takes for a number: a sign, digits, points and exponents, letters run on (1.5e, 01, +2, .5, 0x1F, NaN is a word). */
const NUMBERISH = /[-+]?[0-9.][0-9A-Za-z.+-]*|[-+][A-Za-z]*/y;
/** A word where a value stands: true, false and null are JSON's; NaN, undefined, a bare key are not. */
const WORD = /[A-Za-z_$][\w$]*/y;
const BOM = '\uFEFF';

type Why =
  | { readonly code: 'end'; readonly open: '[' | '{' | null; readonly openAt: number }
  | { readonly code: 'empty' }
  | { readonly code: 'unclosedString' }
  | { readonly code: 'controlInString'; readonly char: number }
  | { readonly code: 'badEscape'; readonly escape: string }
  | { readonly code: 'badNumber'; readonly text: string }
  | { readonly code: 'missingComma' }
  | { readonly code: 'trailingComma'; readonly close: string }
  | { readonly code: 'missingColon' }
  | { readonly code: 'keyExpected' }
  | { readonly code: 'valueExpected' }
  | { readonly code: 'closeMismatch'; readonly open: '[' | '{'; readonly openAt: number }
  | { readonly code: 'afterEnd' }
  | { readonly code: 'bom' };

interface Stop {
  /** Where the token that cannot continue the text starts (text.length when it ends too soon). */
  readonly offset: number;
  /** The character the problem is about (a bad escape's backslash, a string's line break); the offset otherwise. */
  readonly at: number;
  readonly why: Why;
}

/** Where a string that starts at `i` (its opening quote) goes wrong, or its end (just after its closing quote). */
function scanString(text: string, i: number): { end: number } | Stop {
  for (let j = i + 1; j < text.length; j++) {
    const c = text.charCodeAt(j);
    if (c === 0x22) return { end: j + 1 };
    if (c < 0x20) return { offset: i, at: j, why: { code: 'controlInString', char: c } };
    if (c === 0x5c) {
      const e = text[j + 1];
      if (e === undefined) break;
      if ('"\\/bfnrt'.includes(e)) j++;
      else if (e === 'u' && /^[0-9a-fA-F]{4}$/.test(text.slice(j + 2, j + 6))) j += 5;
      else return { offset: i, at: j, why: { code: 'badEscape', escape: text.slice(j, e === 'u' ? Math.min(text.length, j + 6) : j + 2) } };
    }
  }
  return { offset: i, at: i, why: { code: 'unclosedString' } };
}

/** The first place `text` stops being JSON, and why; null when it is JSON. */
function scan(text: string): Stop | null {
  const n = text.length;
  // A byte-order mark at the very start is no part of the text (a decoder drops it from a file's bytes).
  let i = text.startsWith(BOM) ? 1 : 0;
  const skip = () => {
    while (i < n && WHITE.has(text[i]!)) i++;
  };
  const stop = (why: Why, at = i): Stop => ({ offset: i, at, why });
  // The open containers, with where each opened.
  const stack: { readonly open: '[' | '{'; readonly at: number }[] = [];
  let expect: 'value' | 'key-or-close' | 'value-or-close' | 'after' | ':' | 'key' = 'value';
  /** A value that starts at i: its end, or why it cannot be one. */
  const value = (c: string): Stop | null => {
    if (c === '"') {
      const s = scanString(text, i);
      if ('why' in s) return s;
      i = s.end;
      return null;
    }
    if (c === '-' || c === '+' || c === '.' || (c >= '0' && c <= '9')) {
      NUMBER.lastIndex = i;
      NUMBERISH.lastIndex = i;
      const good = NUMBER.exec(text)?.[0] ?? '';
      const read = NUMBERISH.exec(text)?.[0] ?? c;
      if (good !== '' && good.length >= read.length) {
        i += good.length;
        return null;
      }
      return stop({ code: 'badNumber', text: read.slice(0, 24) });
    }
    for (const word of ['true', 'false', 'null']) {
      if (text.startsWith(word, i) && !/[\w$]/.test(text[i + word.length] ?? '')) {
        i += word.length;
        return null;
      }
    }
    if (c === BOM) return stop({ code: 'bom' });
    return stop({ code: 'valueExpected' });
  };
  for (;;) {
    skip();
    const top = stack[stack.length - 1];
    if (i >= n) {
      if (stack.length === 0 && expect === 'after') return null;
      if (stack.length === 0 && text.slice(text.startsWith(BOM) ? 1 : 0).trim() === '') return stop({ code: 'empty' });
      return stop({ code: 'end', open: top?.open ?? null, openAt: top?.at ?? 0 });
    }
    const c = text[i]!;
    if (c === BOM) return stop({ code: 'bom' });
    if (expect === 'value' || expect === 'value-or-close') {
      if (c === ']' || c === '}') {
        if (expect === 'value-or-close' && c === ']') {
          i++;
          stack.pop();
          expect = 'after';
          continue;
        }
        // After a comma (or a colon) a closing bracket: a value was left out.
        const afterComma = expect === 'value' && top !== undefined && text.slice(0, i).trimEnd().endsWith(',');
        return stop(afterComma ? { code: 'trailingComma', close: c } : { code: 'valueExpected' });
      }
      if (c === '{' || c === '[') {
        stack.push({ open: c, at: i });
        i++;
        expect = c === '{' ? 'key-or-close' : 'value-or-close';
        continue;
      }
      const bad = value(c);
      if (bad) return bad;
      expect = 'after';
    } else if (expect === 'key-or-close' || expect === 'key') {
      if (c === '}') {
        if (expect === 'key-or-close') {
          i++;
          stack.pop();
          expect = 'after';
          continue;
        }
        return stop({ code: 'trailingComma', close: c });
      }
      if (c !== '"') return stop({ code: 'keyExpected' });
      const s = scanString(text, i);
      if ('why' in s) return s;
      i = s.end;
      expect = ':';
    } else if (expect === ':') {
      if (c !== ':') return stop({ code: 'missingColon' });
      i++;
      expect = 'value';
    } else {
      if (top === undefined) return stop({ code: 'afterEnd' });
      if (c === ',') {
        i++;
        expect = top.open === '[' ? 'value' : 'key';
      } else if ((c === ']' && top.open === '[') || (c === '}' && top.open === '{')) {
        i++;
        stack.pop();
        expect = 'after';
      } else if (c === ']' || c === '}') {
        return stop({ code: 'closeMismatch', open: top.open, openAt: top.at });
      } else if (c === '"' || c === '{' || c === '[' || c === '-' || (c >= '0' && c <= '9') || /[tfn]/.test(c)) {
        // What could start another value or key: the comma between them is missing.
        return stop({ code: 'missingComma' });
      } else {
        return stop({ code: 'valueExpected' });
      }
    }
  }
}

/** Offset of the first character that cannot continue a JSON text (text.length if it ends too soon; -1 if it is JSON). */
export function jsonErrorOffset(text: string): number {
  return scan(text)?.offset ?? -1;
}

/** Line and column (both 1-based; the column counts characters, not UTF-16 units) of an offset. */
export function lineAndColumn(text: string, offset: number): { line: number; column: number } {
  let line = 1;
  let start = 0;
  for (let i = text.indexOf('\n'); i >= 0 && i < offset; i = text.indexOf('\n', i + 1)) {
    line++;
    start = i + 1;
  }
  return { line, column: [...text.slice(start, offset)].length + 1 };
}

/** What stands at `at`, to quote: a string (without its quotes), else the rest of its word or token; at most 12 characters, one line. */
function quoted(text: string, at: number): ImportProblem {
  const rest = text.slice(at, at + 40);
  const string = /^"([^"\n]{0,12})/.exec(rest);
  if (string) return problem('json.token', { string: 'yes', text: [...string[1]!].slice(0, 12).join('') });
  const token = /^(?:[\w$.+-]{1,12}|\S)/u.exec(rest)?.[0] ?? rest.slice(0, 1);
  return problem('json.token', { string: 'no', text: [...token].slice(0, 12).join('') });
}

/** A character's name: a line break, a tab, or its code (U+0001). */
function controlName(code: number): ImportProblem {
  return code === 0x0a || code === 0x0d ? problem('json.char.lineBreak') : code === 0x09 ? problem('json.char.tab') : problem('json.char.control', { code: `U+${code.toString(16).toUpperCase().padStart(4, '0')}` });
}

export interface JsonSyntaxError {
  /** Where the problem is: line and column (1-based) in the text, and the offset. */
  readonly line: number;
  readonly column: number;
  readonly offset: number;
  /** What is wrong, in the catalogue's words (json.*): no engine's text. */
  readonly problem: ImportProblem;
}

/** Why `text` is not JSON and where, in the app's words; null when it is JSON. */
export function jsonSyntaxError(text: string): JsonSyntaxError | null {
  const found = scan(text);
  if (!found) return null;
  const { at, why } = found;
  const { line, column } = lineAndColumn(text, at);
  const opened = (offset: number) => lineAndColumn(text, offset);
  const got = () => quoted(text, at);
  const p = ((): ImportProblem => {
    switch (why.code) {
      case 'empty': return problem('json.empty');
      case 'end': return why.open === null ? problem('json.endValue') : problem('json.end', { open: why.open, close: why.open === '[' ? ']' : '}', ...lineOf(opened(why.openAt)) });
      case 'unclosedString': return problem('json.unclosedString');
      case 'controlInString': return problem('json.controlInString', {}, { char: controlName(why.char) });
      case 'badEscape': return problem('json.badEscape', { escape: why.escape });
      case 'badNumber': return problem('json.badNumber', { number: why.text });
      case 'missingComma': return problem('json.missingComma', {}, { got: got() });
      case 'trailingComma': return problem('json.trailingComma', { close: why.close });
      case 'missingColon': return problem('json.missingColon', {}, { got: got() });
      case 'keyExpected': return problem('json.keyExpected', {}, { got: got() });
      case 'valueExpected': return problem('json.valueExpected', {}, { got: got() });
      case 'closeMismatch': return problem('json.closeMismatch', { open: why.open, close: why.open === '[' ? ']' : '}', ...lineOf(opened(why.openAt)) }, { got: got() });
      case 'afterEnd': return problem('json.afterEnd', {}, { got: got() });
      case 'bom': return problem('json.bom');
    }
  })();
  return { line, column, offset: at, problem: p };
}

const lineOf = ({ line, column }: { line: number; column: number }) => ({ openLine: line, openColumn: column });
