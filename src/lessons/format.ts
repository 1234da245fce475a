// Small helpers the lessons share: number formatting for text and TeX, DOM building, a
// formula slot that re-typesets only when its TeX changes, and the quaternion on show.
import type { Mat3, Method, Quat, Vec3 } from '../math';
import { orientationAt } from '../model/sampling';
import type { AppState } from '../model/store';
import { renderTex } from './text';

/** A number for prose: fixed digits, "−" for minus, no "−0". */
export function fmt(value: number, digits = 2): string {
  const text = value.toFixed(digits);
  const zero = Number(text) === 0;
  return zero ? (0).toFixed(digits) : text.replace('-', '−');
}

/** A number for TeX: fixed digits, no "-0". */
export function texNum(value: number, digits = 3): string {
  const text = value.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text;
}

export function texQuat(q: Quat, digits = 3): string {
  return `[${texNum(q.w, digits)},\\ (${texNum(q.x, digits)},\\ ${texNum(q.y, digits)},\\ ${texNum(q.z, digits)})]`;
}

export function texVec(v: Vec3, digits = 3): string {
  return `(${texNum(v.x, digits)},\\ ${texNum(v.y, digits)},\\ ${texNum(v.z, digits)})`;
}

export function texMatrix(m: Mat3, digits = 3): string {
  const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => texNum(m[3 * r + c]!, digits)).join(' & '));
  return `\\begin{pmatrix} ${rows.join(' \\\\ ')} \\end{pmatrix}`;
}

export function textVec(v: Vec3, digits = 2): string {
  return `(${fmt(v.x, digits)}, ${fmt(v.y, digits)}, ${fmt(v.z, digits)})`;
}

export function textQuat(q: Quat, digits = 3): string {
  return `(${fmt(q.w, digits)}, ${fmt(q.x, digits)}, ${fmt(q.y, digits)}, ${fmt(q.z, digits)})`;
}

export function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  if (className) element.className = className;
  if (text !== undefined) element.textContent = text;
  return element;
}

/** A place for one formula that is re-typeset only when its TeX source changes. */
export class TexSlot {
  readonly element: HTMLElement;
  private tex = '';

  constructor(
    private readonly display = true,
    className = 'lesson-math',
  ) {
    this.element = el(display ? 'div' : 'span', className);
    // A wide formula scrolls sideways; a scrolling region must be reachable by keyboard.
    if (display) this.element.tabIndex = 0;
  }

  set(tex: string): void {
    if (tex === this.tex) return;
    this.tex = tex;
    renderTex(this.element, tex, this.display);
  }
}

/** Sets textContent only when it changed (keeps live regions quiet). */
export function setText(element: HTMLElement, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}

/** The quaternion method on show: the first compared method that is not Euler angles, else SLERP. */
export function quaternionMethod(state: AppState): Exclude<Method, 'euler'> {
  const method = state.scene.compare.find((m): m is Exclude<Method, 'euler'> => m !== 'euler');
  return method ?? 'slerp';
}

export function currentQuat(state: AppState): Quat {
  return orientationAt(state.scene, quaternionMethod(state), state.time);
}

export function near(a: number, b: number, tolerance: number): boolean {
  return Math.abs(a - b) <= tolerance;
}

export function vecNear(a: Vec3, b: Vec3, tolerance: number): boolean {
  return near(a.x, b.x, tolerance) && near(a.y, b.y, tolerance) && near(a.z, b.z, tolerance);
}

export const DEGREE = Math.PI / 180;
