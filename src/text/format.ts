// Numbers as the app writes them, in prose, in TeX and in input fields. One place, so a value
// reads the same in a lesson, a readout, a view's label and an aria-label.
import type { Mat3, Quat, Vec3 } from '../math';

/** For prose and labels: fixed digits, a true minus sign "−", never "−0". */
export function fmt(value: number, digits = 2): string {
  const text = value.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text.replace('-', '−');
}

/** For TeX: fixed digits, an ASCII minus (TeX sets it as a minus), never "-0". */
export function texNum(value: number, digits = 3): string {
  const text = value.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text;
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
  return /^-0(\.0*)?$/.test(trimmed) ? trimmed.slice(1) : trimmed;
}

/** Seconds on the timeline: "1.50 s". */
export function fmtSeconds(seconds: number): string {
  return `${seconds.toFixed(2)} s`;
}

export function texQuat(q: Quat, digits = 3): string {
  return `[${texNum(q.w, digits)},\\ (${texNum(q.x, digits)},\\ ${texNum(q.y, digits)},\\ ${texNum(q.z, digits)})]`;
}

export function texVec(v: Vec3, digits = 3): string {
  return `(${texNum(v.x, digits)},\\ ${texNum(v.y, digits)},\\ ${texNum(v.z, digits)})`;
}

export function texMatrix(m: Mat3, digits = 3, brackets: 'pmatrix' | 'bmatrix' = 'pmatrix'): string {
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => texNum(m[3 * r + c]!, digits)).join(' & '));
  return `\\begin{${brackets}} ${rows.join(' \\\\ ')} \\end{${brackets}}`;
}

export function textVec(v: Vec3, digits = 2): string {
  return `(${fmt(v.x, digits)}, ${fmt(v.y, digits)}, ${fmt(v.z, digits)})`;
}

export function textQuat(q: Quat, digits = 3): string {
  return `(${fmt(q.w, digits)}, ${fmt(q.x, digits)}, ${fmt(q.y, digits)}, ${fmt(q.z, digits)})`;
}
