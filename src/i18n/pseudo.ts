// The pseudo-locale en-XA, made from the English catalogue: every letter accented and every
// word about 40 % longer, inside [brackets], so a test (or a look) shows at once which text
// is not translated, what is cut off and what the longer words push out of place. Only the
// literal text of a message changes: placeholders, plural and select syntax stay intact.
import { parse, TYPE, type MessageFormatElement } from '@formatjs/icu-messageformat-parser';
import { printAST } from '@formatjs/icu-messageformat-parser/printer.js';

const ACCENTED: Readonly<Record<string, string>> = {
  a: 'á', b: 'ƀ', c: 'ç', d: 'ð', e: 'é', f: 'ƒ', g: 'ĝ', h: 'ĥ', i: 'í', j: 'ĵ', k: 'ķ', l: 'ļ', m: 'ɱ',
  n: 'ñ', o: 'ö', p: 'þ', q: 'ǫ', r: 'ŕ', s: 'š', t: 'ţ', u: 'û', v: 'ṽ', w: 'ŵ', x: 'ẋ', y: 'ý', z: 'ž',
  A: 'Å', B: 'Ɓ', C: 'Ç', D: 'Ð', E: 'É', F: 'Ƒ', G: 'Ĝ', H: 'Ĥ', I: 'Í', J: 'Ĵ', K: 'Ķ', L: 'Ļ', M: 'Ṁ',
  N: 'Ñ', O: 'Ö', P: 'Þ', Q: 'Ǫ', R: 'Ŕ', S: 'Š', T: 'Ţ', U: 'Û', V: 'Ṽ', W: 'Ŵ', X: 'Ẋ', Y: 'Ý', Z: 'Ž',
};

/** How much longer each word becomes. */
export const PSEUDO_GROWTH = 0.4;

function accent(text: string): string {
  return [...text].map((ch) => ACCENTED[ch] ?? ch).join('');
}

/** One run of literal text: accented, each word grown by about PSEUDO_GROWTH of its letters. */
export function pseudoText(text: string): string {
  return text.replace(/[A-Za-z]+/g, (word) => {
    const extra = Math.ceil(word.length * PSEUDO_GROWTH);
    const tail = word.toLowerCase().repeat(Math.ceil(extra / word.length) + 1).slice(0, extra);
    return accent(word) + accent(tail);
  });
}

function transform(elements: MessageFormatElement[]): MessageFormatElement[] {
  return elements.map((element) => {
    if (element.type === TYPE.literal) return { ...element, value: pseudoText(element.value) };
    if (element.type === TYPE.plural || element.type === TYPE.select) {
      const options = Object.fromEntries(Object.entries(element.options).map(([key, option]) => [key, { ...option, value: transform(option.value) }]));
      return { ...element, options };
    }
    if (element.type === TYPE.tag) return { ...element, children: transform(element.children) };
    return element;
  });
}

/** Whether a message's own text holds a word (two letters or more), not only symbols and units ("K{n}", "{value} s"). */
function hasWords(elements: MessageFormatElement[]): boolean {
  return elements.some((element) => {
    if (element.type === TYPE.literal) return /[A-Za-z]{2}/.test(element.value);
    if (element.type === TYPE.plural || element.type === TYPE.select) return Object.values(element.options).some((o) => hasWords(o.value));
    if (element.type === TYPE.tag) return hasWords(element.children);
    return false;
  });
}

/**
 * The en-XA form of one ICU message: same arguments and syntax, pseudo text. Symbols and units
 * ("K{n}", "{value} s", "{speed, number}×") are the same in every language and stay as they are.
 */
export function pseudoMessage(message: string): string {
  const ast = parse(message);
  return hasWords(ast) ? `[${printAST(transform(ast))}]` : message;
}

export function pseudoCatalogue(source: Readonly<Record<string, string>>): Record<string, string> {
  return Object.fromEntries(Object.entries(source).map(([key, message]) => [key, pseudoMessage(message)]));
}
