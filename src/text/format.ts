// Numbers as the app writes them, in prose, in TeX and in input fields. One place, so a value
// reads the same in a lesson, a readout, a view's label and an aria-label. Numbers follow the
// page's locale (src/i18n): "0.50" in English, "0,50" in Spanish; a list of them is separated by
// a semicolon where the comma is the decimal mark.
import { decimalMark, formatDecimal, listSeparator, numberLocale, t } from '../i18n';
import type { Mat3, Quat, Vec3 } from '../math';

/** For prose and labels: fixed digits in the locale's way, a true minus sign "−", never "−0". */
export function fmt(value: number, digits = 2): string {
  return formatDecimal(value, digits);
}

/** For TeX: fixed digits, an ASCII minus (TeX sets it as a minus), never "-0"; a decimal comma as {,} (no space after it). */
export function texNum(value: number, digits = 3): string {
  const text = value.toFixed(digits);
  const plain = Number(text) === 0 ? (0).toFixed(digits) : text;
  return decimalMark() === ',' ? plain.replace('.', '{,}') : plain;
}

/** For TeX sums: "+ 0.500" or "- 0.500", so terms line up. */
export function texSigned(value: number, digits: number): string {
  const text = texNum(value, digits);
  return text.startsWith('-') ? `- ${text.slice(1)}` : `+ ${text}`;
}

/** For input fields (what a student may edit and type back): ASCII minus, trailing zeros dropped unless `trim` is false. */
export function fieldNumber(value: number, digits: number, trim = true): string {
  const text = value.toFixed(digits);
  const trimmed = trim && text.includes('.') ? text.replace(/\.?0+$/, '') : text;
  const plain = /^-0(\.0*)?$/.test(trimmed) ? trimmed.slice(1) : trimmed;
  return decimalMark() === ',' ? plain.replace('.', ',') : plain;
}

/** Seconds on the timeline: "1.50 s" ("1,50 s" in Spanish). */
export function fmtSeconds(seconds: number): string {
  return t('units.seconds', { value: fmt(seconds, 2) });
}

/** Items that hold numbers, in a row: "a, b" (or "a; b" where the comma is the decimal mark). */
export function textList(items: readonly string[]): string {
  return items.join(`${listSeparator()} `);
}

/**
 * The CLDR plural category of a number as it is written with `digits` decimals (Intl.PluralRules:
 * "1.00 turns" is "other" in English), for a message's select between the forms of a word.
 */
export function pluralCategory(value: number, digits = 0): Intl.LDMLPluralRule {
  return new Intl.PluralRules(numberLocale(), { minimumFractionDigits: digits, maximumFractionDigits: digits }).select(value);
}

/** Between the numbers of a TeX tuple: ",\ " (";\ " where the comma is the decimal mark). */
function texSep(): string {
  return `${listSeparator()}\\ `;
}

export function texQuat(q: Quat, digits = 3): string {
  return `[${texNum(q.w, digits)}${texSep()}(${texNum(q.x, digits)}${texSep()}${texNum(q.y, digits)}${texSep()}${texNum(q.z, digits)})]`;
}

export function texVec(v: Vec3, digits = 3): string {
  return `(${texNum(v.x, digits)}${texSep()}${texNum(v.y, digits)}${texSep()}${texNum(v.z, digits)})`;
}

export function texMatrix(m: Mat3, digits = 3, brackets: 'pmatrix' | 'bmatrix' = 'pmatrix'): string {
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => texNum(m[3 * r + c]!, digits)).join(' & '));
  return `\\begin{${brackets}} ${rows.join(' \\\\ ')} \\end{${brackets}}`;
}

export function textVec(v: Vec3, digits = 2): string {
  const sep = `${listSeparator()} `;
  return `(${fmt(v.x, digits)}${sep}${fmt(v.y, digits)}${sep}${fmt(v.z, digits)})`;
}

export function textQuat(q: Quat, digits = 3): string {
  const sep = `${listSeparator()} `;
  return `(${fmt(q.w, digits)}${sep}${fmt(q.x, digits)}${sep}${fmt(q.y, digits)}${sep}${fmt(q.z, digits)})`;
}
