// The whole scene in the URL hash, so a link restores exactly what its sender saw.
//
//   #v=1&order=XYZ&frame=intrinsic&compare=euler,slerp&path=shortest&time=1.5&lesson=gimbal-lock
//    &seed=7&keys=0:0,0,0:1,0,0,0;2:90,60,0:0.65,0.27,0.66,-0.25
//
// Each key is `time:euler:q`: its time (s), its Euler angles in degrees as entered (in the
// scene's order and frame) and its quaternion w,x,y,z, sign included. `seed` seeds the
// lessons' questions (optional: a link without it keeps the current seed). Numbers are written in
// JavaScript's shortest round-trip form, so they read back as the same doubles. Decoding
// never throws: text that is not a scene comes back as an error message, and the scene
// itself is validated by applySceneInput, the one place outside input is checked. Pure: the
// page's address bar is kept in step by src/app/urlSync.ts.
import { exactNumber as num } from './exactNumber';
import { t, type MessageKey, type MessageValues } from '../i18n';
import { errorText, inputError, problemOf } from './inputProblem';
import { LANG_TAG } from './langTag';
export { langFromHash, withLang } from './langTag';
import { defaultScene, toRadians, type Scene } from './scene';
import { angleBetween, fromEuler } from '../math';
import { applySceneInput, checkDegrees3, checkFrame, checkOrder, checkQuat, SAME_ROTATION_RAD, type SceneInput, type SessionInput } from './sceneInput';

export const HASH_VERSION = 1;
/** Longer hashes are not ours: MAX_KEYS (256) keys with full-precision numbers need about 32 000 characters. */
export const MAX_HASH_LENGTH = 64_000;

const FIELDS = ['v', 'order', 'frame', 'compare', 'path', 'time', 'lesson', 'seed', 'keys', 'lang'] as const;
type Field = (typeof FIELDS)[number];
const NUMBER = /^-?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/;

/** The lesson session's part of a link: the open lesson and its question seed. */
export interface LinkSession {
  readonly lesson: string;
  readonly seed: number;
}

export function encodeScene(scene: Scene, time: number, session: LinkSession = { lesson: '', seed: 0 }, lang = ''): string {
  const keys = scene.keyframes
    .map((k) => `${num(k.time)}:${k.euler.map(num).join(',')}:${[k.q.w, k.q.x, k.q.y, k.q.z].map(num).join(',')}`)
    .join(';');
  const parts: [Field, string][] = [
    ['v', String(HASH_VERSION)],
    ['order', scene.order],
    ['frame', scene.frame],
    ['compare', scene.compare.join(',')],
    ['path', scene.slerpPath],
    ['time', num(time)],
    ['lesson', session.lesson],
    ['seed', String(session.seed)],
    ['keys', keys],
  ];
  if (lang !== '') parts.push(['lang', lang]);
  return parts.map(([name, value]) => `${name}=${value}`).join('&');
}

/** The hash of the whole state a link carries: the scene, the playhead, the open lesson and its question's seed, and the language (`lang`). */
export function stateHash(
  state: { readonly scene: Scene; readonly time: number; readonly session: { readonly lesson: string; readonly linkSeed: number } },
  lang = '',
): string {
  return encodeScene(state.scene, state.time, { lesson: state.session.lesson, seed: state.session.linkSeed }, lang);
}

export type HashResult = { ok: true; input: SceneInput } | { ok: false; error: string };

/** A link that cannot be read: a RangeError with its problem (./inputProblem.ts), said in the page's language. */
const hashError = (key: MessageKey, values: MessageValues = {}) => inputError(RangeError, key, values);

function parseNumber(text: string, what: string): number {
  if (!NUMBER.test(text)) throw hashError('problem.link.number', { subject: what, text: text.slice(0, 30) });
  return Number(text);
}

function parseList(text: string, count: number, what: string): number[] {
  const parts = text.split(',');
  if (parts.length !== count) throw hashError('problem.link.count', { subject: what, count, got: parts.length });
  return parts.map((p, i) => parseNumber(p, `${what}[${i}]`));
}

/** Reads a hash (with or without '#') into scene input; does not validate the scene itself. */
export function decodeHash(hash: string): HashResult {
  try {
    if (typeof hash !== 'string') throw hashError('problem.link.noText');
    const raw = hash.startsWith('#') ? hash.slice(1) : hash;
    if (raw.length > MAX_HASH_LENGTH) throw hashError('problem.link.long', { length: String(raw.length) });
    let text: string;
    try {
      text = decodeURIComponent(raw);
    } catch {
      throw hashError('problem.link.escapes');
    }
    const values = new Map<Field, string>();
    for (const part of text.split('&')) {
      const eq = part.indexOf('=');
      const name = eq < 0 ? part : part.slice(0, eq);
      if (!(FIELDS as readonly string[]).includes(name)) throw hashError('problem.link.field', { name: name.slice(0, 30) });
      if (values.has(name as Field)) throw hashError('problem.link.twice', { name });
      values.set(name as Field, eq < 0 ? '' : part.slice(eq + 1));
    }
    if (values.get('v') !== String(HASH_VERSION)) throw hashError('problem.link.version', { version: HASH_VERSION });
    const input: Record<string, unknown> = {};
    const order = values.get('order');
    if (order !== undefined) input.order = order;
    const frame = values.get('frame');
    if (frame !== undefined) input.frame = frame;
    const compare = values.get('compare');
    if (compare !== undefined) input.compare = compare.split(',');
    const path = values.get('path');
    if (path !== undefined) input.slerpPath = path;
    const time = values.get('time');
    if (time !== undefined) input.time = parseNumber(time, 'time');
    const lesson = values.get('lesson');
    if (lesson !== undefined) input.lesson = lesson;
    const seed = values.get('seed');
    if (seed !== undefined) {
      if (!/^\d{1,10}$/.test(seed)) throw hashError('problem.link.seed', { text: seed.slice(0, 30) });
      input.seed = Number(seed);
    }
    const lang = values.get('lang');
    if (lang !== undefined && !LANG_TAG.test(lang)) throw hashError('problem.link.lang', { text: lang.slice(0, 30) });
    const keys = values.get('keys');
    if (keys === undefined) throw hashError('problem.link.noKeys');
    input.keyframes = keys.split(';').map((key, i) => {
      const fields = key.split(':');
      if (fields.length !== 3) throw hashError('problem.link.keyParts', { n: i + 1 });
      const [w, x, y, z] = parseList(fields[2]!, 4, `keyframe ${i + 1} quaternion`);
      return {
        time: parseNumber(fields[0]!, `keyframe ${i + 1} time`),
        euler: parseList(fields[1]!, 3, `keyframe ${i + 1} Euler angles`),
        q: { w, x, y, z },
      };
    });
    return { ok: true, input: input as SceneInput };
  } catch (error) {
    return { ok: false, error: problemOf(error) ? errorText(error) : t('problem.link.unreadable', { error: String(error) }) };
  }
}

/** The scene and playhead a hash describes, validated; never throws. */
/**
 * The scene and playhead a hash describes, validated; never throws. A hand-edited link is
 * read the way a teacher means it: where a key's Euler angles no longer match its quaternion,
 * the angles win (they are what one edits), and `warnings` says so in plain words. (Whether
 * its lesson id names one of the lessons is for the lesson panel to say.)
 */
export function sceneFromHash(
  hash: string,
): { ok: true; scene: Scene; time: number; session: SessionInput; warnings: string[] } | { ok: false; error: string } {
  const decoded = decodeHash(hash);
  if (!decoded.ok) return decoded;
  const input = decoded.input;
  const warnings: string[] = [];
  try {
    const order = input.order === undefined ? defaultScene().order : checkOrder(input.order);
    const frame = input.frame === undefined ? defaultScene().frame : checkFrame(input.frame);
    const keyframes = input.keyframes?.map((key, i) => {
      if (!key.euler || !key.q) return key;
      const q = checkQuat(key.q, `keyframe ${i + 1} quaternion`);
      const fromAngles = fromEuler(toRadians(checkDegrees3(key.euler, `keyframe ${i + 1} Euler angles`)), order, frame);
      if (angleBetween(q, fromAngles) <= SAME_ROTATION_RAD) return key;
      warnings.push(t('problem.link.keyDiffers', { n: i + 1 }));
      return { time: key.time, euler: key.euler };
    });
    const fixed: SceneInput = { ...input, ...(keyframes ? { keyframes } : {}) };
    return { ok: true, ...applySceneInput(fixed, defaultScene(), 0), warnings };
  } catch (error) {
    return { ok: false, error: errorText(error) };
  }
}
