// What the lessons share: the quaternion on show, small vector helpers, answer fields, and
// numbers written the way questions write them (plain text, so a screen reader and a test
// read the same digits).
import { angleBetween, fromAxisAngle, fromEuler, quat, rotate, vec3, type Method, type Quat, type Vec3 } from '../math';
import { orientationAtPlayhead } from '../model/sampling';
import type { AppState } from '../model/store';
import { decimalMark } from '../i18n';
import { fmt, textList } from '../text/format';
import type { Answer, ChoiceField, NumberField, Preset } from './types';

export const DEGREE = Math.PI / 180;
export const deg = (radians: number): number => radians / DEGREE;
export const rad = (degrees: number): number => degrees * DEGREE;

/** The quaternion method on show: the first compared method that is not Euler angles, else SLERP. */
export function quaternionMethod(state: AppState): Exclude<Method, 'euler'> {
  const method = state.scene.compare.find((m): m is Exclude<Method, 'euler'> => m !== 'euler');
  return method ?? 'slerp';
}

export function currentQuat(state: AppState): Quat {
  return orientationAtPlayhead(state.scene, quaternionMethod(state), state.time);
}

export const X = vec3(1, 0, 0);
export const Y = vec3(0, 1, 0);
export const Z = vec3(0, 0, 1);
export const AXES: readonly Vec3[] = [X, Y, Z];
export const AXIS_LETTERS = ['x', 'y', 'z'] as const;

export const cross = (a: Vec3, b: Vec3): Vec3 => vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
export const dot3 = (a: Vec3, b: Vec3): number => a.x * b.x + a.y * b.y + a.z * b.z;
export const scale = (v: Vec3, s: number): Vec3 => vec3(v.x * s, v.y * s, v.z * s);
export const add = (...vs: Vec3[]): Vec3 => vs.reduce((s, v) => vec3(s.x + v.x, s.y + v.y, s.z + v.z), vec3(0, 0, 0));
export const sub = (a: Vec3, b: Vec3): Vec3 => vec3(a.x - b.x, a.y - b.y, a.z - b.z);
export const length = (v: Vec3): number => Math.hypot(v.x, v.y, v.z);

/** A turn by `degrees` about a coordinate axis (0 = x, 1 = y, 2 = z). */
export function axisTurn(axis: 0 | 1 | 2, degrees: number): Quat {
  return fromAxisAngle(AXES[axis]!, rad(degrees));
}

/** Which signed coordinate axis a vector points along ("+x", "−z"), for axis-aligned images. */
export function signedAxis(v: Vec3): string {
  const c = [v.x, v.y, v.z];
  const i = c.reduce((best, value, k) => (Math.abs(value) > Math.abs(c[best]!) ? k : best), 0);
  return `${c[i]! < 0 ? '−' : '+'}${AXIS_LETTERS[i]}`;
}

/** Where a body axis points after q, as a signed world axis. */
export const bodyAxisAfter = (q: Quat, axis: Vec3): string => signedAxis(rotate(q, axis));

export const SIGNED_AXES = ['+x', '−x', '+y', '−y', '+z', '−z'] as const;

export function numberField(id: string, label: string, tolerance: number, unit?: string, period?: number): NumberField {
  return { kind: 'number', id, label, tolerance, ...(unit !== undefined ? { unit } : {}), ...(period !== undefined ? { period } : {}) };
}

/** An angle in degrees: equal modulo 360°. */
export const angleField = (id: string, label: string, tolerance = 0.5): NumberField => numberField(id, label, tolerance, '°', 360);

export function choiceField(id: string, label: string, options: readonly (readonly [string, string])[]): ChoiceField {
  return { kind: 'choice', id, label, options: options.map(([value, text]) => ({ value, label: text })) };
}

/** Answer fields for a vector's three components, ids `${id}x`, `${id}y`, `${id}z`. */
export function vectorFields(id: string, name: string, tolerance: number): NumberField[] {
  return AXIS_LETTERS.map((c) => numberField(`${id}${c}`, `${name} ${c}`, tolerance));
}

export function vectorAnswer(id: string, v: Vec3): Answer {
  return { [`${id}x`]: v.x, [`${id}y`]: v.y, [`${id}z`]: v.z };
}

export function quatFields(id: string, name: string, tolerance: number): NumberField[] {
  return (['w', 'x', 'y', 'z'] as const).map((c) => numberField(`${id}${c}`, `${name} ${c}`, tolerance));
}

export function quatAnswer(id: string, q: Quat): Answer {
  return { [`${id}w`]: q.w, [`${id}x`]: q.x, [`${id}y`]: q.y, [`${id}z`]: q.z };
}

export const readVec = (answer: Answer, id: string): Vec3 =>
  vec3(Number(answer[`${id}x`]), Number(answer[`${id}y`]), Number(answer[`${id}z`]));

export const readQuat = (answer: Answer, id: string): Quat => ({
  w: Number(answer[`${id}w`]), x: Number(answer[`${id}x`]), y: Number(answer[`${id}y`]), z: Number(answer[`${id}z`]),
});

/** A number as questions print it: up to `digits` decimals, trailing zeros dropped, a true minus. */
export function num(value: number, digits = 3): string {
  const text = fmt(value, digits);
  const mark = decimalMark();
  return text.includes(mark) ? text.replace(mark === ',' ? /,?0+$/ : /\.?0+$/, '') : text;
}

/** A vector or a quaternion in prose: "(0.5, 0, −1)", in Spanish "(0,5; 0; −1)". */
export const vecText = (v: Vec3, digits = 3): string => `(${textList([v.x, v.y, v.z].map((c) => num(c, digits)))})`;
export const quatText = (q: Quat, digits = 3): string => `(${textList([q.w, q.x, q.y, q.z].map((c) => num(c, digits)))})`;
/** Degrees in prose: "35°", "−90°". */
export const degText = (degrees: number, digits = 1): string => `${num(degrees, digits)}°`;

/**
 * For answers that describe a rotation in several equivalent ways (Euler angles ±360°, an
 * axis and angle or their negatives): the first candidate whose rotation is within
 * `toleranceRad` of the answer's stands in for it, so it is judged as that candidate; an
 * answer near none of them is returned as it is.
 */
export function snapByRotation(answer: Answer, candidates: readonly Answer[], toQuat: (a: Answer) => Quat | null, toleranceRad: number): Answer {
  const q = toQuat(answer);
  if (!q) return answer;
  for (const candidate of candidates) {
    const c = toQuat(candidate);
    if (c && angleBetween(q, c) <= toleranceRad) return candidate;
  }
  return answer;
}

/** A lesson's keys as quaternions (keys given as Euler angles read in the preset's order and frame). */
export function presetQuats(preset: Preset): Quat[] {
  return preset.keyframes.map((k) =>
    k.q ? quat(k.q.w, k.q.x, k.q.y, k.q.z) : fromEuler([rad(k.euler![0]), rad(k.euler![1]), rad(k.euler![2])], preset.order, preset.frame),
  );
}

/** True when q is (to a degree) one of `shown`: a question about it would be answered by what is on screen. */
export function alreadyShown(q: Quat, shown: readonly Quat[]): boolean {
  return shown.some((s) => angleBetween(q, s) < rad(1));
}
