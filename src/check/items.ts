// The concept check's items: sixteen conceptual predictions in two parallel forms,
// A and B. The item in slot n of form A and the one in slot n of form B test the same concept
// with other numbers or another picture, so the after-check is not the before-check again.
// Each wrong option is a known misconception (./concepts.ts). Where the key can be computed,
// `verify` picks the option the math agrees with (tests/unit/check/items.test.ts checks it).
// Pure data and math: the pictures are descriptions drawn by src/ui/check/pictures.ts.
import type { ConceptId, MisconceptionId } from './concepts';
import {
  DEG, X, Y, Z, angleBetween, eulerDeg, eulerPathAngle, interpolate, matrixColumn, multiply, negate, normalisedSum,
  nlerpProgress, outerAndInnerAlign, reverseSandwich, rotate, rotateAlike, sameQuat, sameRotation, sameVec, toMatrix,
  turn, velocityJump,
} from './verify';
import { fromMatrix, singularMiddleAngles, toAxisAngle, conjugate, type EulerOrder, type Quat, type Vec3 } from '../math';

export type Form = 'A' | 'B';
export const FORMS: readonly Form[] = ['A', 'B'];

export interface CheckOption {
  /** Unique within its item; the record stores it. */
  readonly id: string;
  readonly text: string;
  /** Every wrong option names the misconception it stands for; the key has none. */
  readonly misconception?: MisconceptionId;
}

/** A small diagram (drawn as inline SVG by the UI). None shows which option is right. */
export type Picture =
  | { readonly kind: 'turns'; readonly rows: readonly (readonly string[])[]; readonly alt: string }
  | { readonly kind: 'gimbal'; readonly order: string; readonly middleDeg: number; readonly alt: string }
  | { readonly kind: 'circle'; readonly points: readonly { readonly label: string; readonly angleDeg: number }[]; readonly alt: string }
  | { readonly kind: 'keys'; readonly labels: readonly string[]; readonly alt: string };

export interface CheckItem {
  /** Form and slot, e.g. 'A03'. */
  readonly id: string;
  readonly form: Form;
  /** 0-based position; the twin in the other form has the same slot and concept. */
  readonly slot: number;
  readonly concept: ConceptId;
  readonly prompt: string;
  readonly picture?: Picture;
  /** A few lines of a file the item is about (shown as code). */
  readonly code?: string;
  /** In canonical order; each attempt shows them shuffled. */
  readonly options: readonly CheckOption[];
  /** The id of the right option. */
  readonly key: string;
  /** Shown after the check only. */
  readonly explanation: string;
  /** Lessons (by id) to revisit when the item is missed. */
  readonly lessons: readonly string[];
  /** The option id the math picks, where the key can be computed. */
  readonly verify?: () => string;
}

type ItemSpec = Omit<CheckItem, 'id' | 'form' | 'slot' | 'concept'>;
interface Twin { readonly concept: ConceptId; readonly a: ItemSpec; readonly b: ItemSpec }

const opt = (id: string, text: string, misconception?: MisconceptionId): CheckOption =>
  misconception === undefined ? { id, text } : { id, text, misconception };

/** The first option id whose condition holds, or 'none'. */
function firstTrue(cases: readonly (readonly [string, () => boolean])[]): string {
  return cases.find(([, holds]) => holds())?.[0] ?? 'none';
}

const AXIS: Record<string, Vec3> = { X, Y, Z };

/** Slot 0: two world-axis turns in either order. */
function orderOfTurns(first: [string, number], second: [string, number]): ItemSpec {
  const [a, da] = first, [b, db] = second;
  return {
    prompt: `Box 1 is turned ${da}° about the world ${a} axis, then ${db}° about the world ${b} axis. Box 2 gets the same two turns in the other order: ${b} first, then ${a}. How do the boxes end up?`,
    picture: { kind: 'turns', rows: [['Box 1', `${a} ${da}°`, `${b} ${db}°`], ['Box 2', `${b} ${db}°`, `${a} ${da}°`]], alt: `Box 1 turns about ${a} then ${b}; box 2 turns about ${b} then ${a}.` },
    options: [
      opt('differ', 'In different orientations.'),
      opt('same', 'In the same orientation: the order of two turns never matters.', 'rotations-commute'),
      opt('same-path', 'In the same orientation, reached along different paths.', 'rotations-commute'),
      da === db
        ? opt('same-size', 'In the same orientation, because the two turns are equally large.', 'rotations-commute')
        : opt('differ-angles', 'In different orientations only because the two angles differ; equal angles would agree.', 'rotations-commute'),
    ],
    key: 'differ',
    explanation: `Rotations about different axes do not commute: ${b}·${a} and ${a}·${b} are different rotations (for world axes the later turn multiplies on the left). This is why an Euler order has to be named.`,
    lessons: ['euler-order', 'composition'],
    verify: () => {
      const p = turn(AXIS[a]!, da), q = turn(AXIS[b]!, db);
      return sameRotation(multiply(q, p), multiply(p, q)) ? 'same' : 'differ';
    },
  };
}

/** Slot 1: tiny turns nearly commute. */
function tinyTurns(a: string, b: string, degrees: number): ItemSpec {
  return {
    prompt: `Two tiny turns, ${degrees}° about ${a} and ${degrees}° about ${b}, are applied in one order to one body and in the other order to a second body. How far apart do the bodies end?`,
    options: [
      opt('tiny', 'Very close: the difference is far smaller than either turn, and it grows with the product of the two angles.'),
      opt('equal', 'Exactly together: small turns commute exactly.', 'rotations-commute'),
      opt('large', 'As far apart as with 90° turns: order matters by the same amount at every size.', 'order-size-independent'),
      opt('sum', `About ${2 * degrees}° apart, the sum of the two turns.`, 'order-size-independent'),
    ],
    key: 'tiny',
    explanation: 'For small angles the two orders agree to first order; they differ by a turn about the third axis of roughly the product of the two angles (in radians). Order matters more and more as the turns grow, which is why large Euler angles are so sensitive to their order.',
    lessons: ['euler-order', 'composition'],
    verify: () => {
      const p = turn(AXIS[a]!, degrees), q = turn(AXIS[b]!, degrees);
      const apart = angleBetween(multiply(q, p), multiply(p, q));
      if (apart < 1e-12) return 'equal';
      return apart < 0.1 * degrees * DEG ? 'tiny' : 'large';
    },
  };
}

/** Slot 2: intrinsic equals extrinsic in the reverse order. */
function frames(order: EulerOrder, angles: [number, number, number]): ItemSpec {
  const axes = order.split('');
  const [a, b, c] = angles;
  const world = (pairs: [string, number][]) => pairs.map(([axis, d]) => `${String(d).replace('-', '−')}° about world ${axis}`).join(', then ');
  const reverse: [string, number][] = [[axes[2]!, c], [axes[1]!, b], [axes[0]!, a]];
  const same: [string, number][] = [[axes[0]!, a], [axes[1]!, b], [axes[2]!, c]];
  const negated: [string, number][] = same.map(([axis, d]) => [axis, -d]);
  const rev = `${axes[2]}${axes[1]}${axes[0]}` as EulerOrder;
  return {
    prompt: `A body is turned by intrinsic ${order} angles (${a}°, ${b}°, ${c}°): ${a}° about its own ${axes[0]} axis, then ${b}° about its moved ${axes[1]} axis, then ${c}° about its twice-moved ${axes[2]} axis. Which turns about the fixed world axes give the same orientation?`,
    options: [
      opt('reverse', `Turn ${world(reverse)}: the same turns in the reverse order.`),
      opt('same', `Turn ${world(same)}: moved and fixed axes give the same result.`, 'frames-same'),
      opt('negated', `Turn ${world(negated)}.`, 'inverse-confusion'),
      opt('none', 'None: turns about moved axes cannot be written as turns about fixed axes.', 'frames-unrelated'),
    ],
    key: 'reverse',
    explanation: `Intrinsic ${order} (a, b, c) is M = R${axes[0]}(a)·R${axes[1]}(b)·R${axes[2]}(c); read right to left, that is the same turns about the fixed axes in the reverse order — extrinsic ${rev} with (c, b, a).`,
    lessons: ['euler-order'],
    verify: () => {
      const target = eulerDeg(angles, order, 'intrinsic');
      return firstTrue([
        ['reverse', () => sameRotation(target, eulerDeg([c, b, a], rev, 'extrinsic'))],
        ['same', () => sameRotation(target, eulerDeg([a, b, c], order, 'extrinsic'))],
        ['negated', () => sameRotation(target, eulerDeg([-a, -b, -c], order, 'extrinsic'))],
      ]);
    },
  };
}

/** Slot 3: what gimbal lock is. */
function whatLockIs(order: EulerOrder, middleDeg: number): ItemSpec {
  const shown = `${middleDeg}°`.replace('-', '−');
  return {
    prompt: `In intrinsic ${order} the middle angle reaches ${shown}, as in the picture. What has happened?`,
    picture: { kind: 'gimbal', order, middleDeg, alt: `A gimbal of three nested rings for order ${order}, its middle ring turned to ${shown}.` },
    options: [
      opt('lost', 'The outer and inner rings now turn the body about the same axis: one direction of turning is lost here. Nothing is damaged, and every orientation can still be reached.'),
      opt('jam', 'Two rings have jammed against each other: the device is damaged until they are freed.', 'lock-mechanical'),
      opt('unreachable', 'Some orientations can no longer be reached by any choice of the three angles.', 'lock-unreachable'),
      opt('nothing', 'Nothing special: three angles always give three independent directions of turning.', 'no-singularity'),
    ],
    key: 'lost',
    explanation: 'Gimbal lock is a property of the parametrisation, not a fault: at the singular middle angle the first and third angles act about the same axis, so only their sum (or difference) matters and a turn about the missing axis needs the angles to jump. Other angle values still reach every orientation.',
    lessons: ['gimbal-lock', 'lock-everywhere'],
    verify: () => (outerAndInnerAlign(order, middleDeg) ? 'lost' : 'nothing'),
  };
}

/** Slot 4: no order escapes the lock. */
function lockEverywhere(from: EulerOrder, to: EulerOrder): ItemSpec {
  const proper = to[0] === to[2];
  const lockText = proper ? 'at a middle angle of 0° or 180°' : 'when its middle angle is ±90°';
  const wrongText = proper ? 'at the same middle angles as before, ±90°' : 'when its middle angle is 0°';
  return {
    prompt: `To get rid of the gimbal lock of ${from}, a designer switches the app to the order ${to}. What happens?`,
    options: [
      opt('locks-too', `${to} locks too, ${lockText}: every sequence of three angles has a lock somewhere.`),
      opt('escapes', `${to} has no lock: choosing the right order removes it.`, 'order-escapes-lock'),
      opt('elsewhere', `${to} locks, but ${wrongText}.`, 'lock-fixed-angle'),
      opt('build', 'It depends on how well the gimbal is built, not on the order.', 'lock-mechanical'),
    ],
    key: 'locks-too',
    explanation: `Three angles cannot cover all orientations without a singular point somewhere (a topological fact). Tait–Bryan orders lock at a middle angle of ±90°, proper Euler orders such as ZXZ at 0° and 180°; switching order only moves the lock. Quaternions avoid it.`,
    lessons: ['lock-everywhere', 'gimbal-lock'],
    verify: () => {
      const [lo, hi] = singularMiddleAngles(to).map((r) => r / DEG);
      const locksAt = (d: number) => outerAndInnerAlign(to, d);
      if (!locksAt(lo!) || !locksAt(hi!)) return 'escapes';
      const expected = proper ? [0, 180] : [-90, 90];
      return Math.abs(lo! - expected[0]!) < 1e-9 && Math.abs(hi! - expected[1]!) < 1e-9 ? 'locks-too' : 'elsewhere';
    },
  };
}

/** Slot 5: q and −q. */
function minusQ(q: Quat): ItemSpec {
  const show = (p: Quat) => `[${[p.w, p.x, p.y, p.z].map((v) => (v === 0 ? '0' : String(v).replace('-', '−'))).join(', ')}]`;
  return {
    prompt: `The unit quaternion q = ${show(q)} and its negative −q = ${show(negate(q))} are each used to rotate vectors by v′ = q v q̄. What do they do?`,
    picture: { kind: 'circle', points: [{ label: 'q', angleDeg: 35 }, { label: '−q', angleDeg: 215 }], alt: 'Unit quaternions drawn as a circle, with q and −q at the two ends of a diameter.' },
    options: [
      opt('same', 'They turn every vector to the same place: q and −q are one orientation.'),
      opt('inverse', '−q undoes what q does: they are opposite turns.', 'q-minus-q-differ'),
      opt('opposite-axis', '−q turns by the same angle about the opposite axis, ending in a different orientation.', 'q-minus-q-differ'),
      opt('not-unit', '−q is not a rotation, since negating breaks the unit length.', 'sign-breaks-unit'),
    ],
    key: 'same',
    explanation: 'In q v q̄ the quaternion appears twice, so a sign change cancels: (−q) v (−q̄) = q v q̄. Every orientation has exactly two unit quaternions, q and −q, at opposite points of the 4D sphere (the double cover).',
    lessons: ['double-cover', 'quaternion-rotation'],
    verify: () => (rotateAlike(q, negate(q)) ? 'same' : 'opposite-axis'),
  };
}

/** Slot 6: a 360° turn gives −q. */
function fullTurn(axisName: string, start: Quat): ItemSpec {
  return {
    prompt: `A body starts at orientation q₀ and turns steadily through a full 360° about the ${axisName} axis; its quaternion changes continuously all the way. The body ends where it began. Where has the quaternion ended?`,
    options: [
      opt('minus', 'At −q₀: a 360° turn goes only half way round the sphere of unit quaternions; 720° would bring it back to q₀.'),
      opt('back', 'At q₀: the body is back where it started, so its quaternion is too.', 'full-turn-identity'),
      opt('zero', 'At the zero quaternion: the full turn cancels out.', 'full-turn-zero'),
      opt('conjugate', 'At q̄₀, the conjugate of the start.', 'full-turn-conjugate'),
    ],
    key: 'minus',
    explanation: 'The quaternion of a turn by θ is [cos θ/2, n sin θ/2]; at θ = 360° that is [−1, 0] = −1, so the end is −q₀ — the same orientation with the other sign. The quaternion only returns to q₀ after 720° (the belt or plate trick).',
    lessons: ['double-cover', 'sphere'],
    verify: () => {
      const end = multiply(turn(AXIS[axisName]!, 360), start);
      return firstTrue([
        ['minus', () => sameQuat(end, negate(start))],
        ['back', () => sameQuat(end, start)],
        ['conjugate', () => sameQuat(end, conjugate(start))],
      ]);
    },
  };
}

/** Slot 7: q̄ v q turns the other way. */
function otherSandwich(axisName: string, from: string, to: string): ItemSpec {
  const v = AXIS[from]!, q = turn(AXIS[axisName]!, 90);
  return {
    prompt: `With v′ = q v q̄ and q the quaternion of a 90° turn about ${axisName}, the ${from} axis goes to the ${to} axis. A textbook writes v′ = q̄ v q with the same q. Where does that send the ${from} axis?`,
    options: [
      opt('reverse', `To −${to}: q̄ v q turns the other way, by −90°.`),
      opt('same', `To ${to} as well: the two formulas are the same rotation.`, 'sandwich-same'),
      opt('double', `To −${from}: swapping the factors doubles the turn.`, 'sandwich-doubles'),
      opt('stays', `It stays at ${from}: q̄ v q is not a rotation.`, 'sandwich-invalid'),
    ],
    key: 'reverse',
    explanation: 'q̄ v q is q̄ v (q̄)‾: the rotation of the conjugate, which turns by the same angle the opposite way. The lecture writes q̄ v q; this app uses q v q̄ (active rotation). Both are consistent, but mixing them reverses every turn.',
    lessons: ['quaternion-rotation'],
    verify: () => {
      const image = reverseSandwich(q, v);
      const target = AXIS[to]!;
      const minus = (w: Vec3) => ({ x: -w.x, y: -w.y, z: -w.z });
      return firstTrue([
        ['reverse', () => sameVec(image, minus(target))],
        ['same', () => sameVec(image, target)],
        ['double', () => sameVec(image, minus(v))],
        ['stays', () => sameVec(image, v)],
      ]);
    },
  };
}

/** Slot 8: composition order. */
function compose(first: [string, string], second: [string, string]): ItemSpec {
  const [p, pa] = first, [q, qa] = second;
  const P = turn(AXIS[pa]!, 90), Q = turn(AXIS[qa]!, 90);
  return {
    prompt: `${p} is the quaternion of 90° about ${pa}, ${q} that of 90° about ${qa}. A body is turned first by ${p}, then by ${q} (both about the world axes, v′ = q v q̄). Which single quaternion turns it the same way?`,
    options: [
      opt('later-left', `${q}${p}: the later turn multiplies on the left.`),
      opt('reading', `${p}${q}: the first turn is written first.`, 'composition-reading-order'),
      opt('either', `Either ${q}${p} or ${p}${q}: quaternion products commute.`, 'rotations-commute'),
      opt('sum', `(${p} + ${q}) normalised.`, 'composition-sum'),
    ],
    key: 'later-left',
    explanation: `Rotating by ${p} and then by ${q} gives ${q}(${p} v ${p}̄)${q}̄ = (${q}${p}) v (${q}${p})‾, so the product is ${q}${p}. Quaternion products do not commute, just as rotations do not.`,
    lessons: ['composition', 'quaternion-rotation'],
    verify: () => {
      const both = (v: Vec3) => rotate(Q, rotate(P, v));
      const does = (r: Quat) => [X, Y, Z].every((v) => sameVec(rotate(r, v), both(v)));
      if (does(multiply(Q, P)) && does(multiply(P, Q))) return 'either';
      return firstTrue([
        ['later-left', () => does(multiply(Q, P))],
        ['reading', () => does(multiply(P, Q))],
        ['sum', () => does(normalisedSum(P, Q))],
      ]);
    },
  };
}

/** Slot 9: the half angle. */
function halfAngle(halfDeg: number, axisName: string): ItemSpec {
  const axis = AXIS[axisName]!;
  const q = { w: Math.cos(halfDeg * DEG), x: axis.x * Math.sin(halfDeg * DEG), y: axis.y * Math.sin(halfDeg * DEG), z: axis.z * Math.sin(halfDeg * DEG) };
  const unit = axisName === 'X' ? '(1, 0, 0)' : axisName === 'Y' ? '(0, 1, 0)' : '(0, 0, 1)';
  return {
    prompt: `The unit quaternion q = [cos ${halfDeg}°, sin ${halfDeg}° · ${unit}] rotates vectors by v′ = q v q̄. By how much does it turn them about ${axisName}?`,
    options: [
      opt(String(2 * halfDeg), `${2 * halfDeg}°.`),
      opt(String(halfDeg), `${halfDeg}°: the angle in the cosine and sine is the turn.`, 'whole-angle'),
      opt(String(halfDeg / 2), `${halfDeg / 2}°: the angle is halved again when q is applied.`, 'half-again'),
      opt(String(4 * halfDeg), `${4 * halfDeg}°: each of the two factors q and q̄ doubles it.`, 'half-again'),
    ],
    key: String(2 * halfDeg),
    explanation: 'A turn by θ about n is [cos θ/2, n sin θ/2]: the quaternion holds half the angle, because q v q̄ applies it twice (once from each side). So the angle inside is doubled.',
    lessons: ['axis-angle', 'quaternion-rotation'],
    verify: () => String(Math.round(toAxisAngle(q).angle / DEG)),
  };
}

/** Slot 10, form A: q and −q give one matrix. */
const matrixSign: ItemSpec = {
  prompt: 'The unit quaternions q and −q are each converted into a 3×3 rotation matrix. How do the two matrices compare?',
  options: [
    opt('same', 'They are the same matrix.'),
    opt('negated', 'They are opposite, M and −M.', 'q-minus-q-differ'),
    opt('transposed', 'They are transposes, M and Mᵀ: −q is the inverse turn.', 'q-minus-q-differ'),
    opt('none', 'Only q has a matrix; −q has none.', 'sign-breaks-unit'),
  ],
  key: 'same',
  explanation: 'Every entry of the rotation matrix is a product of two of the quaternion’s components (such as 1 − 2(y² + z²) or 2(xy − wz)), so negating all four leaves the matrix unchanged. The matrix forgets the sign; converting back gives q or −q.',
  lessons: ['quaternion-matrix', 'double-cover'],
  verify: () => {
    const q = eulerDeg([20, -35, 70], 'XYZ');
    const m = toMatrix(q), n = toMatrix(negate(q));
    return m.every((v, i) => Math.abs(v - n[i]!) < 1e-12) ? 'same' : 'negated';
  },
};

/** Slot 10, form B: a matrix has two quaternions. */
const matrixPreimages: ItemSpec = {
  prompt: 'A 3×3 rotation matrix M (not the identity) is converted into a unit quaternion. How many unit quaternions have exactly this matrix?',
  options: [
    opt('two', 'Two: q and −q.'),
    opt('one', 'Exactly one: each rotation has its own quaternion.', 'q-minus-q-differ'),
    opt('four', 'Four: ±q and ±q̄.', 'conjugate-same'),
    opt('many', 'Infinitely many: any multiple of q.', 'scale-same'),
  ],
  key: 'two',
  explanation: 'The matrix entries are products of pairs of components, so q and −q give the same M, and no other unit quaternion does (q̄ gives Mᵀ, the inverse turn; other multiples are not unit). The conversion must choose one sign.',
  lessons: ['quaternion-matrix', 'double-cover'],
  verify: () => {
    const q = eulerDeg([-50, 15, 110], 'ZYX');
    const m = toMatrix(q);
    const same = (p: Quat) => toMatrix(p).every((v, i) => Math.abs(v - m[i]!) < 1e-12);
    const back = fromMatrix(m);
    if (same(conjugate(q))) return 'four';
    return same(q) && same(negate(q)) && (sameQuat(back, q) || sameQuat(back, negate(q))) ? 'two' : 'one';
  },
};

/** Slot 11: matrix columns are the images of the axes. */
function matrixColumnItem(axisName: string, column: 0 | 1 | 2): ItemSpec {
  const names = ['first', 'second', 'third'];
  const q = turn(AXIS[axisName]!, 90);
  const image = matrixColumn(q, column);
  const show = (v: Vec3) => `(${[v.x, v.y, v.z].map((c) => (Math.abs(c) < 1e-12 ? '0' : String(Math.round(c)).replace('-', '−'))).join(', ')})`;
  const minus = { x: -image.x, y: -image.y, z: -image.z };
  const unmoved = [X, Y, Z][column]!;
  return {
    prompt: `M is the rotation matrix of a 90° turn about ${axisName}, used on column vectors (v′ = M v). What is its ${names[column]} column?`,
    options: [
      opt('image', `${show(image)}: each column is where the turn sends one axis.`),
      opt('transposed', `${show(minus)}: the matrix as written for row vectors.`, 'matrix-rows'),
      opt('unmoved', `${show(unmoved)}: the columns stay the axes.`, 'matrix-unmoved'),
      opt('components', `(${[q.x, q.y, q.z].map((c) => (Math.abs(c) < 1e-12 ? '0' : c.toFixed(3))).join(', ')}): the vector part of the quaternion.`, 'matrix-components'),
    ],
    key: 'image',
    explanation: 'With v′ = M v, M times the k-th axis is the k-th column, so the columns are the images of x, y and z. A matrix written for row vectors (as the lecture’s slides do) is the transpose, which turns the other way.',
    lessons: ['quaternion-matrix'],
    verify: () => {
      const axis = [X, Y, Z][column]!;
      return sameVec(matrixColumn(q, column), rotate(q, axis)) && !sameVec(rotate(q, axis), unmoved) ? 'image' : 'unmoved';
    },
  };
}

/** Slot 12: Euler interpolation is not the shortest turn. */
function eulerDetour(to: [number, number, number]): ItemSpec {
  return {
    prompt: `Two keys in intrinsic XYZ: (0°, 0°, 0°) and (${to.join('°, ')}°). One body interpolates the three Euler angles linearly; the other uses SLERP between the keys’ quaternions. Which turns the shorter way?`,
    options: [
      opt('slerp', 'SLERP: it follows a great arc, the shortest turn between the keys; the Euler angles make a detour.'),
      opt('euler', 'The Euler angles: each angle goes straight from start to end, so that is the shortest way.', 'euler-shortest'),
      opt('same', 'Neither: both follow the same path, only at different speeds.', 'euler-same-path'),
      opt('equal', 'Both turn equally far: the length depends only on the two keys.', 'path-independent'),
    ],
    key: 'slerp',
    explanation: 'A straight line in angle space is not a straight line in rotation space. SLERP moves along the great arc between q₀ and q₁ on the 4D sphere — the shortest turn, at constant speed; interpolated Euler angles curve away from it (and can sweep near gimbal lock).',
    lessons: ['slerp-vs-euler', 'sphere'],
    verify: () => {
      const euler = eulerPathAngle([0, 0, 0], to, 'XYZ');
      const shortest = angleBetween(eulerDeg([0, 0, 0], 'XYZ'), eulerDeg(to, 'XYZ'));
      if (Math.abs(euler - shortest) < 1e-6) return 'same';
      return euler > shortest ? 'slerp' : 'euler';
    },
  };
}

/** Slot 13, form A: NLERP has SLERP's path and another speed. */
const nlerpPath: ItemSpec = {
  prompt: 'NLERP (blend the two quaternions linearly, then normalise) is compared with SLERP between the same two keys, 120° apart. How do the two motions differ?',
  options: [
    opt('speed', 'Same path, but NLERP moves slower near the keys and faster in the middle.'),
    opt('chord', 'NLERP takes a different, shorter path: straight across, where SLERP goes round the arc.', 'nlerp-path-differs'),
    opt('both', 'Both the path and the speed differ.', 'nlerp-path-differs'),
    opt('identical', 'Not at all: NLERP is SLERP.', 'nlerp-same-speed'),
  ],
  key: 'speed',
  explanation: 'Normalising a point of the straight chord projects it back onto the sphere, onto the same great arc SLERP follows: same path, same ends. But equal steps along the chord are unequal steps along the arc, so NLERP is slower near the keys and faster in the middle.',
  lessons: ['nlerp', 'sphere'],
  verify: () => {
    const q0 = eulerDeg([10, 20, 30], 'XYZ'), q1 = multiply(turn({ x: 1, y: 2, z: 2 }, 120), q0);
    const samples = [0.1, 0.25, 0.5, 0.75, 0.9].map((u) => nlerpProgress(q0, q1, u));
    if (!samples.every((s) => s.onArc)) return 'chord';
    const startSpeed = nlerpProgress(q0, q1, 0.05).angle / 0.05;
    const middleSpeed = (nlerpProgress(q0, q1, 0.55).angle - nlerpProgress(q0, q1, 0.45).angle) / 0.1;
    return middleSpeed > startSpeed * 1.01 ? 'speed' : 'identical';
  },
};

/** Slot 13, form B: where NLERP is at a quarter of the time. */
const nlerpQuarter: ItemSpec = {
  prompt: 'Between two keys 150° apart, NLERP (blend linearly, then normalise) and SLERP start together. A quarter of the way through the time, where is NLERP compared with SLERP?',
  options: [
    opt('behind', 'On SLERP’s arc, a little behind it.'),
    opt('chord', 'Off SLERP’s arc, on a straight chord inside it.', 'nlerp-path-differs'),
    opt('ahead', 'On SLERP’s arc, a little ahead of it.', 'nlerp-speed-reversed'),
    opt('together', 'At the same point: the two are the same motion.', 'nlerp-same-speed'),
  ],
  key: 'behind',
  explanation: 'NLERP’s normalised chord point lies on the same great arc as SLERP, but equal steps along the chord are short arcs near the ends and long ones in the middle. So a quarter of the way in, NLERP lags SLERP; at half time they meet; then it leads.',
  lessons: ['nlerp', 'sphere'],
  verify: () => {
    const q0 = eulerDeg([-20, 40, 5], 'XYZ'), q1 = multiply(turn({ x: 2, y: -1, z: 2 }, 150), q0);
    const at = nlerpProgress(q0, q1, 0.25);
    if (!at.onArc) return 'chord';
    const slerpAngle = 0.25 * angleBetween(q0, q1);
    if (Math.abs(at.angle - slerpAngle) < 1e-9) return 'together';
    return at.angle < slerpAngle ? 'behind' : 'ahead';
  },
};

const threeKeys = (): { time: number; q: Quat }[] => [
  { time: 0, q: eulerDeg([0, 0, 0], 'XYZ') }, { time: 1, q: eulerDeg([90, 0, 0], 'XYZ') }, { time: 2, q: eulerDeg([90, 80, 0], 'XYZ') },
  { time: 3, q: eulerDeg([30, 60, 90], 'XYZ') },
];
/** Angular velocity jumps below this (rad/s) count as none: numerical noise only. */
const NO_JUMP = 1e-3;

/** Slot 14, form A: piecewise SLERP kinks at keys. */
const slerpKinks: ItemSpec = {
  prompt: 'Three keys that turn about different axes are played with SLERP, segment by segment. What does the angular velocity do as the body passes the middle key?',
  picture: { kind: 'keys', labels: ['key 1', 'key 2', 'key 3'], alt: 'A path through three keys.' },
  options: [
    opt('jumps', 'It jumps: each segment is its own arc at its own constant speed, so the motion kinks at the key.'),
    opt('smooth', 'It changes smoothly: SLERP is smooth everywhere.', 'slerp-smooth'),
    opt('stops', 'It drops to zero: the body stops at the key.', 'stops-at-keys'),
    opt('any', 'It jumps, and every interpolation method must jump there too.', 'squad-kinks'),
  ],
  key: 'jumps',
  explanation: 'Piecewise SLERP is continuous in orientation but its angular velocity changes direction and size at each key — a visible kink. SQUAD adds control points so the velocity is continuous through the keys.',
  lessons: ['several-keys'],
  verify: () => {
    const keys = threeKeys().slice(0, 3);
    if (velocityJump(keys, 1, 'slerp') < NO_JUMP) return 'smooth';
    return velocityJump(keys, 1, 'squad') < NO_JUMP ? 'jumps' : 'any';
  },
};

/** Slot 14, form B: SQUAD passes keys smoothly. */
const squadSmooth: ItemSpec = {
  prompt: 'Four keys that turn about different axes are played with SQUAD. What does the body do at the second key?',
  picture: { kind: 'keys', labels: ['key 1', 'key 2', 'key 3', 'key 4'], alt: 'A path through four keys.' },
  options: [
    opt('smooth', 'It passes exactly through the key, with no jump in angular velocity.'),
    opt('kink', 'It kinks there, just as piecewise SLERP does.', 'squad-kinks'),
    opt('misses', 'It only passes near the key, as a B-spline passes near its control points.', 'squad-approximates'),
    opt('stops', 'It stops for a moment at the key.', 'stops-at-keys'),
  ],
  key: 'smooth',
  explanation: 'SQUAD interpolates: it passes through every key, and its control points are chosen so the angular velocity is continuous there. Piecewise SLERP also passes through the keys but kinks at them.',
  lessons: ['several-keys'],
  verify: () => {
    const keys = threeKeys();
    if (!sameRotation(interpolate(keys, 1, 'squad'), keys[1]!.q)) return 'misses';
    if (velocityJump(keys, 1, 'squad') >= NO_JUMP) return 'kink';
    return 'smooth';
  },
};

/** Slot 15: a VRML key is a fraction of the cycle. */
function vrmlKeys(cycle: number, fraction: number): ItemSpec {
  return {
    prompt: `A VRML TimeSensor with cycleInterval ${cycle} (seconds) drives an OrientationInterpolator whose keys are [0, ${fraction}, 1]. How long after the cycle starts is the second keyValue reached?`,
    code: `DEF Clock TimeSensor { cycleInterval ${cycle} loop TRUE }\nDEF Turn OrientationInterpolator {\n  key [ 0, ${fraction}, 1 ]\n  keyValue [ … three rotations … ]\n}\nROUTE Clock.fraction_changed TO Turn.set_fraction`,
    options: [
      opt('fraction', `${fraction * cycle} s: a key is a fraction of the cycle.`),
      opt('seconds', `${fraction} s: keys are seconds.`, 'keys-seconds'),
      opt('even', `${cycle / 2} s: the three keys share the cycle evenly.`, 'keys-even'),
      opt('cycles', `${cycle} s: each key lasts one cycleInterval.`, 'keys-cycles'),
    ],
    key: 'fraction',
    explanation: `The TimeSensor sends fraction_changed, the time since the cycle began divided by cycleInterval (0 to 1); the interpolator looks that fraction up in its keys. So key ${fraction} is reached at ${fraction} × ${cycle} s = ${fraction * cycle} s.`,
    lessons: ['tweening'],
    verify: () => (Math.abs(fraction * cycle - cycle / 2) < 1e-12 ? 'even' : 'fraction'),
  };
}

const TWINS: readonly Twin[] = [
  { concept: 'euler-order', a: orderOfTurns(['X', 90], ['Y', 90]), b: orderOfTurns(['Z', 60], ['X', 45]) },
  { concept: 'euler-order', a: tinyTurns('X', 'Y', 1), b: tinyTurns('Y', 'Z', 2) },
  { concept: 'frames', a: frames('XYZ', [30, 50, 20]), b: frames('ZXY', [40, 25, 60]) },
  { concept: 'lock', a: whatLockIs('XYZ', 90), b: whatLockIs('ZYX', -90) },
  { concept: 'lock', a: lockEverywhere('XYZ', 'ZXZ'), b: lockEverywhere('XYZ', 'YZX') },
  { concept: 'double-cover', a: minusQ({ w: 0.6, x: 0.8, y: 0, z: 0 }), b: minusQ({ w: 0.8, x: 0, y: 0, z: -0.6 }) },
  { concept: 'double-cover', a: fullTurn('Z', eulerDeg([30, 0, 0], 'XYZ')), b: fullTurn('Y', eulerDeg([0, 0, 45], 'XYZ')) },
  { concept: 'rotation-direction', a: otherSandwich('Z', 'X', 'Y'), b: otherSandwich('X', 'Y', 'Z') },
  { concept: 'rotation-direction', a: compose(['p', 'X'], ['q', 'Y']), b: compose(['a', 'Z'], ['b', 'X']) },
  { concept: 'half-angle', a: halfAngle(30, 'Z'), b: halfAngle(50, 'Y') },
  { concept: 'quat-matrix', a: matrixSign, b: matrixPreimages },
  { concept: 'quat-matrix', a: matrixColumnItem('X', 1), b: matrixColumnItem('Z', 0) },
  { concept: 'interpolation-path', a: eulerDetour([90, 90, 0]), b: eulerDetour([0, 90, 90]) },
  { concept: 'interpolation-path', a: nlerpPath, b: nlerpQuarter },
  { concept: 'smoothness', a: slerpKinks, b: squadSmooth },
  { concept: 'vrml-keys', a: vrmlKeys(4, 0.25), b: vrmlKeys(10, 0.6) },
];

/** Items per form. */
export const ITEM_COUNT = TWINS.length;

function build(form: Form): readonly CheckItem[] {
  return Object.freeze(
    TWINS.map((twin, slot) => ({
      ...(form === 'A' ? twin.a : twin.b),
      id: `${form}${String(slot + 1).padStart(2, '0')}`,
      form,
      slot,
      concept: twin.concept,
    })),
  );
}

export const ITEMS: Readonly<Record<Form, readonly CheckItem[]>> = Object.freeze({ A: build('A'), B: build('B') });

/** The options of `item` in the order one attempt shows them. */
export function shuffledOptions(item: CheckItem, random: { shuffle<T>(items: readonly T[]): T[] }): CheckOption[] {
  return random.shuffle(item.options);
}

/** Whether `answer` (an option id, or null when skipped) is right. */
export const isCorrect = (item: CheckItem, answer: string | null): boolean => answer === item.key;
