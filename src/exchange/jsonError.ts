// Where a JSON text stops being JSON, as a line: JSON.parse's messages do not always say
// (V8 names a position for some errors only), so the text is scanned again, iteratively (no
// recursion, whatever the nesting), up to the first character that cannot continue it.

const WHITE = new Set([' ', '\t', '\n', '\r']);
const NUMBER = /-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?/y;
const STRING = /"(?:[^"\\\u0000-\u001f]|\\(?:["\\/bfnrt]|u[0-9a-fA-F]{4}))*"/y;

/** Offset of the first character that cannot continue a JSON text (text.length if it ends too soon). */
export function jsonErrorOffset(text: string): number {
  let i = 0;
  const n = text.length;
  const skip = () => {
    while (i < n && WHITE.has(text[i]!)) i++;
  };
  const match = (re: RegExp) => {
    re.lastIndex = i;
    const m = re.exec(text);
    if (!m) return false;
    i += m[0].length;
    return true;
  };
  // What each open container expects next: 'value', 'key', ',]' (array), ',}' (object), ':'.
  const stack: ('[' | '{')[] = [];
  let expect: 'value' | 'key-or-close' | 'value-or-close' | 'after' | ':' | 'key' = 'value';
  for (;;) {
    skip();
    if (i >= n) return stack.length === 0 && expect === 'after' ? -1 : n;
    const c = text[i]!;
    if (expect === 'value' || expect === 'value-or-close') {
      if (expect === 'value-or-close' && c === ']') {
        i++;
        stack.pop();
        expect = 'after';
      } else if (c === '{') {
        i++;
        stack.push('{');
        expect = 'key-or-close';
      } else if (c === '[') {
        i++;
        stack.push('[');
        expect = 'value-or-close';
      } else if (c === '"' ? match(STRING) : c === '-' || (c >= '0' && c <= '9') ? match(NUMBER) : text.startsWith('true', i) ? ((i += 4), true) : text.startsWith('false', i) ? ((i += 5), true) : text.startsWith('null', i) ? ((i += 4), true) : false) {
        expect = 'after';
      } else {
        return i;
      }
    } else if (expect === 'key-or-close' || expect === 'key') {
      if (expect === 'key-or-close' && c === '}') {
        i++;
        stack.pop();
        expect = 'after';
      } else if (c === '"' && match(STRING)) {
        expect = ':';
      } else {
        return i;
      }
    } else if (expect === ':') {
      if (c !== ':') return i;
      i++;
      expect = 'value';
    } else {
      const top = stack[stack.length - 1];
      if (top === undefined) return i;
      if (c === ',') {
        i++;
        expect = top === '[' ? 'value' : 'key';
      } else if ((c === ']' && top === '[') || (c === '}' && top === '{')) {
        i++;
        stack.pop();
        expect = 'after';
      } else {
        return i;
      }
    }
  }
}

/** The line (1-based) of JSON.parse's failure, and its message. */
export function jsonErrorLine(text: string, error: unknown): { line: number; message: string } {
  const message = error instanceof Error ? error.message : String(error);
  const offset = jsonErrorOffset(text);
  const position = offset < 0 ? text.length : offset;
  let line = 1;
  for (let i = text.indexOf('\n'); i >= 0 && i < position; i = text.indexOf('\n', i + 1)) line++;
  const at = offset < 0 || offset >= text.length ? 'the text ends too soon' : `unexpected “${text.slice(position, position + 12)}”`;
  return { line, message: `${at} (${message.replace(/^JSON\.parse: /, '').slice(0, 80)})` };
}
