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
import { formatDecimal, formatNumber, listSeparator, t } from '../i18n';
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

/** A number in prose, the locale's way ("0.25", "0,25"; a true minus). */
const num = (value: number): string => formatNumber(value);
/** A list of numbers in prose: "0.6, 0.8" ("0,6; 0,8" where the comma is the decimal mark). */
const numbers = (values: readonly string[]): string => values.join(`${listSeparator()} `);

/** Slot 0: two world-axis turns in either order. */
function orderOfTurns(first: [string, number], second: [string, number]): ItemSpec {
  const [a, da] = first, [b, db] = second;
  return {
    prompt: t('item.order.prompt', { a, da: num(da), b, db: num(db) }),
    picture: {
      kind: 'turns',
      rows: [[t('item.order.box', { n: 1 }), `${a} ${num(da)}°`, `${b} ${num(db)}°`], [t('item.order.box', { n: 2 }), `${b} ${num(db)}°`, `${a} ${num(da)}°`]],
      alt: t('item.order.alt', { a, b }),
    },
    options: [
      opt('differ', t('item.order.differ')),
      opt('same', t('item.order.same'), 'rotations-commute'),
      opt('same-path', t('item.order.samePath'), 'rotations-commute'),
      da === db
        ? opt('same-size', t('item.order.sameSize'), 'rotations-commute')
        : opt('differ-angles', t('item.order.differAngles'), 'rotations-commute'),
    ],
    key: 'differ',
    explanation: t('item.order.explanation', { a, b }),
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
    prompt: t('item.tiny.prompt', { degrees: num(degrees), a, b }),
    options: [
      opt('tiny', t('item.tiny.tiny')),
      opt('equal', t('item.tiny.equal'), 'rotations-commute'),
      opt('large', t('item.tiny.large'), 'order-size-independent'),
      opt('sum', t('item.tiny.sum', { sum: num(2 * degrees) }), 'order-size-independent'),
    ],
    key: 'tiny',
    explanation: t('item.tiny.explanation'),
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
  const world = (pairs: [string, number][]) => pairs.map(([axis, d]) => t('item.frames.turn', { degrees: num(d), axis })).join(t('item.frames.then'));
  const reverse: [string, number][] = [[axes[2]!, c], [axes[1]!, b], [axes[0]!, a]];
  const same: [string, number][] = [[axes[0]!, a], [axes[1]!, b], [axes[2]!, c]];
  const negated: [string, number][] = same.map(([axis, d]) => [axis, -d]);
  const rev = `${axes[2]}${axes[1]}${axes[0]}` as EulerOrder;
  return {
    prompt: t('item.frames.prompt', { order, a: num(a), b: num(b), c: num(c), p: axes[0]!, q: axes[1]!, r: axes[2]! }),
    options: [
      opt('reverse', t('item.frames.reverse', { turns: world(reverse) })),
      opt('same', t('item.frames.same', { turns: world(same) }), 'frames-same'),
      opt('negated', t('item.frames.negated', { turns: world(negated) }), 'inverse-confusion'),
      opt('none', t('item.frames.none'), 'frames-unrelated'),
    ],
    key: 'reverse',
    explanation: t('item.frames.explanation', { order, p: axes[0]!, q: axes[1]!, r: axes[2]!, reversed: rev }),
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
  const shown = `${num(middleDeg)}°`;
  return {
    prompt: t('item.lock.prompt', { order, middle: shown }),
    picture: { kind: 'gimbal', order, middleDeg, alt: t('item.lock.alt', { order, middle: shown }) },
    options: [
      opt('lost', t('item.lock.lost')),
      opt('jam', t('item.lock.jam'), 'lock-mechanical'),
      opt('unreachable', t('item.lock.unreachable'), 'lock-unreachable'),
      opt('nothing', t('item.lock.nothing'), 'no-singularity'),
    ],
    key: 'lost',
    explanation: t('item.lock.explanation'),
    lessons: ['gimbal-lock', 'lock-everywhere'],
    verify: () => (outerAndInnerAlign(order, middleDeg) ? 'lost' : 'nothing'),
  };
}

/** Slot 4: no order escapes the lock. */
function lockEverywhere(from: EulerOrder, to: EulerOrder): ItemSpec {
  const proper = to[0] === to[2];
  const kind = proper ? 'yes' : 'no';
  return {
    prompt: t('item.everywhere.prompt', { from, to }),
    options: [
      opt('locks-too', t('item.everywhere.locksToo', { to, proper: kind })),
      opt('escapes', t('item.everywhere.escapes', { to }), 'order-escapes-lock'),
      opt('elsewhere', t('item.everywhere.elsewhere', { to, proper: kind }), 'lock-fixed-angle'),
      opt('build', t('item.everywhere.build'), 'lock-mechanical'),
    ],
    key: 'locks-too',
    explanation: t('item.everywhere.explanation'),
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
  const show = (p: Quat) => `[${numbers([p.w, p.x, p.y, p.z].map((v) => (v === 0 ? '0' : num(v))))}]`;
  return {
    prompt: t('item.minusQ.prompt', { q: show(q), minus: show(negate(q)) }),
    picture: { kind: 'circle', points: [{ label: 'q', angleDeg: 35 }, { label: '−q', angleDeg: 215 }], alt: t('item.minusQ.alt') },
    options: [
      opt('same', t('item.minusQ.same')),
      opt('inverse', t('item.minusQ.inverse'), 'q-minus-q-differ'),
      opt('opposite-axis', t('item.minusQ.oppositeAxis'), 'q-minus-q-differ'),
      opt('not-unit', t('item.minusQ.notUnit'), 'sign-breaks-unit'),
    ],
    key: 'same',
    explanation: t('item.minusQ.explanation'),
    lessons: ['double-cover', 'quaternion-rotation'],
    verify: () => (rotateAlike(q, negate(q)) ? 'same' : 'opposite-axis'),
  };
}

/** Slot 6: a 360° turn gives −q. */
function fullTurn(axisName: string, start: Quat): ItemSpec {
  return {
    prompt: t('item.fullTurn.prompt', { axis: axisName }),
    options: [
      opt('minus', t('item.fullTurn.minus')),
      opt('back', t('item.fullTurn.back'), 'full-turn-identity'),
      opt('zero', t('item.fullTurn.zero'), 'full-turn-zero'),
      opt('conjugate', t('item.fullTurn.conjugate'), 'full-turn-conjugate'),
    ],
    key: 'minus',
    explanation: t('item.fullTurn.explanation'),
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
    prompt: t('item.sandwich.prompt', { axis: axisName, from, to }),
    options: [
      opt('reverse', t('item.sandwich.reverse', { to })),
      opt('same', t('item.sandwich.same', { to }), 'sandwich-same'),
      opt('double', t('item.sandwich.double', { from }), 'sandwich-doubles'),
      opt('stays', t('item.sandwich.stays', { from }), 'sandwich-invalid'),
    ],
    key: 'reverse',
    explanation: t('item.sandwich.explanation'),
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
    prompt: t('item.compose.prompt', { p, pa, q, qa }),
    options: [
      opt('later-left', t('item.compose.laterLeft', { p, q })),
      opt('reading', t('item.compose.reading', { p, q }), 'composition-reading-order'),
      opt('either', t('item.compose.either', { p, q }), 'rotations-commute'),
      opt('sum', t('item.compose.sum', { p, q }), 'composition-sum'),
    ],
    key: 'later-left',
    explanation: t('item.compose.explanation', { p, q }),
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
  const unit = `(${numbers(axisName === 'X' ? ['1', '0', '0'] : axisName === 'Y' ? ['0', '1', '0'] : ['0', '0', '1'])})`;
  return {
    prompt: t('item.half.prompt', { half: num(halfDeg), unit, axis: axisName }),
    options: [
      opt(String(2 * halfDeg), t('item.half.double', { angle: num(2 * halfDeg) })),
      opt(String(halfDeg), t('item.half.whole', { angle: num(halfDeg) }), 'whole-angle'),
      opt(String(halfDeg / 2), t('item.half.halved', { angle: num(halfDeg / 2) }), 'half-again'),
      opt(String(4 * halfDeg), t('item.half.quadruple', { angle: num(4 * halfDeg) }), 'half-again'),
    ],
    key: String(2 * halfDeg),
    explanation: t('item.half.explanation'),
    lessons: ['axis-angle', 'quaternion-rotation'],
    verify: () => String(Math.round(toAxisAngle(q).angle / DEG)),
  };
}

/** Slot 10, form A: q and −q give one matrix. */
const matrixSign = (): ItemSpec => ({
  prompt: t('item.matrixSign.prompt'),
  options: [
    opt('same', t('item.matrixSign.same')),
    opt('negated', t('item.matrixSign.negated'), 'q-minus-q-differ'),
    opt('transposed', t('item.matrixSign.transposed'), 'q-minus-q-differ'),
    opt('none', t('item.matrixSign.none'), 'sign-breaks-unit'),
  ],
  key: 'same',
  explanation: t('item.matrixSign.explanation'),
  lessons: ['quaternion-matrix', 'double-cover'],
  verify: () => {
    const q = eulerDeg([20, -35, 70], 'XYZ');
    const m = toMatrix(q), n = toMatrix(negate(q));
    return m.every((v, i) => Math.abs(v - n[i]!) < 1e-12) ? 'same' : 'negated';
  },
});

/** Slot 10, form B: a matrix has two quaternions. */
const matrixPreimages = (): ItemSpec => ({
  prompt: t('item.preimages.prompt'),
  options: [
    opt('two', t('item.preimages.two')),
    opt('one', t('item.preimages.one'), 'q-minus-q-differ'),
    opt('four', t('item.preimages.four'), 'conjugate-same'),
    opt('many', t('item.preimages.many'), 'scale-same'),
  ],
  key: 'two',
  explanation: t('item.preimages.explanation'),
  lessons: ['quaternion-matrix', 'double-cover'],
  verify: () => {
    const q = eulerDeg([-50, 15, 110], 'ZYX');
    const m = toMatrix(q);
    const same = (p: Quat) => toMatrix(p).every((v, i) => Math.abs(v - m[i]!) < 1e-12);
    const back = fromMatrix(m);
    if (same(conjugate(q))) return 'four';
    return same(q) && same(negate(q)) && (sameQuat(back, q) || sameQuat(back, negate(q))) ? 'two' : 'one';
  },
});

/** Slot 11: matrix columns are the images of the axes. */
function matrixColumnItem(axisName: string, column: 0 | 1 | 2): ItemSpec {
  const q = turn(AXIS[axisName]!, 90);
  const image = matrixColumn(q, column);
  const show = (v: Vec3) => `(${numbers([v.x, v.y, v.z].map((c) => (Math.abs(c) < 1e-12 ? '0' : num(Math.round(c)))))})`;
  const minus = { x: -image.x, y: -image.y, z: -image.z };
  const unmoved = [X, Y, Z][column]!;
  return {
    prompt: t('item.column.prompt', { axis: axisName, column: String(column) }),
    options: [
      opt('image', t('item.column.image', { v: show(image) })),
      opt('transposed', t('item.column.transposed', { v: show(minus) }), 'matrix-rows'),
      opt('unmoved', t('item.column.unmoved', { v: show(unmoved) }), 'matrix-unmoved'),
      opt('components', t('item.column.components', { v: `(${numbers([q.x, q.y, q.z].map((c) => (Math.abs(c) < 1e-12 ? '0' : formatDecimal(c, 3))))})` }), 'matrix-components'),
    ],
    key: 'image',
    explanation: t('item.column.explanation'),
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
    prompt: t('item.detour.prompt', { angles: to.map((d) => `${num(d)}°`).join(', ') }),
    options: [
      opt('slerp', t('item.detour.slerp')),
      opt('euler', t('item.detour.euler'), 'euler-shortest'),
      opt('same', t('item.detour.same'), 'euler-same-path'),
      opt('equal', t('item.detour.equal'), 'path-independent'),
    ],
    key: 'slerp',
    explanation: t('item.detour.explanation'),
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
const nlerpPath = (): ItemSpec => ({
  prompt: t('item.nlerpPath.prompt'),
  options: [
    opt('speed', t('item.nlerpPath.speed')),
    opt('chord', t('item.nlerpPath.chord'), 'nlerp-path-differs'),
    opt('both', t('item.nlerpPath.both'), 'nlerp-path-differs'),
    opt('identical', t('item.nlerpPath.identical'), 'nlerp-same-speed'),
  ],
  key: 'speed',
  explanation: t('item.nlerpPath.explanation'),
  lessons: ['nlerp', 'sphere'],
  verify: () => {
    const q0 = eulerDeg([10, 20, 30], 'XYZ'), q1 = multiply(turn({ x: 1, y: 2, z: 2 }, 120), q0);
    const samples = [0.1, 0.25, 0.5, 0.75, 0.9].map((u) => nlerpProgress(q0, q1, u));
    if (!samples.every((s) => s.onArc)) return 'chord';
    const startSpeed = nlerpProgress(q0, q1, 0.05).angle / 0.05;
    const middleSpeed = (nlerpProgress(q0, q1, 0.55).angle - nlerpProgress(q0, q1, 0.45).angle) / 0.1;
    return middleSpeed > startSpeed * 1.01 ? 'speed' : 'identical';
  },
});

/** Slot 13, form B: where NLERP is at a quarter of the time. */
const nlerpQuarter = (): ItemSpec => ({
  prompt: t('item.nlerpQuarter.prompt'),
  options: [
    opt('behind', t('item.nlerpQuarter.behind')),
    opt('chord', t('item.nlerpQuarter.chord'), 'nlerp-path-differs'),
    opt('ahead', t('item.nlerpQuarter.ahead'), 'nlerp-speed-reversed'),
    opt('together', t('item.nlerpQuarter.together'), 'nlerp-same-speed'),
  ],
  key: 'behind',
  explanation: t('item.nlerpQuarter.explanation'),
  lessons: ['nlerp', 'sphere'],
  verify: () => {
    const q0 = eulerDeg([-20, 40, 5], 'XYZ'), q1 = multiply(turn({ x: 2, y: -1, z: 2 }, 150), q0);
    const at = nlerpProgress(q0, q1, 0.25);
    if (!at.onArc) return 'chord';
    const slerpAngle = 0.25 * angleBetween(q0, q1);
    if (Math.abs(at.angle - slerpAngle) < 1e-9) return 'together';
    return at.angle < slerpAngle ? 'behind' : 'ahead';
  },
});

const threeKeys = (): { time: number; q: Quat }[] => [
  { time: 0, q: eulerDeg([0, 0, 0], 'XYZ') }, { time: 1, q: eulerDeg([90, 0, 0], 'XYZ') }, { time: 2, q: eulerDeg([90, 80, 0], 'XYZ') },
  { time: 3, q: eulerDeg([30, 60, 90], 'XYZ') },
];
/** Angular velocity jumps below this (rad/s) count as none: numerical noise only. */
const NO_JUMP = 1e-3;

/** The labels of n keys in a picture: "key 1", "key 2", … */
const keyLabels = (n: number): string[] => Array.from({ length: n }, (_, i) => t('item.keyLabel', { n: i + 1 }));

/** Slot 14, form A: piecewise SLERP kinks at keys. */
const slerpKinks = (): ItemSpec => ({
  prompt: t('item.kinks.prompt'),
  picture: { kind: 'keys', labels: keyLabels(3), alt: t('item.keysAlt', { count: 3 }) },
  options: [
    opt('jumps', t('item.kinks.jumps')),
    opt('smooth', t('item.kinks.smooth'), 'slerp-smooth'),
    opt('stops', t('item.kinks.stops'), 'stops-at-keys'),
    opt('any', t('item.kinks.any'), 'squad-kinks'),
  ],
  key: 'jumps',
  explanation: t('item.kinks.explanation'),
  lessons: ['several-keys'],
  verify: () => {
    const keys = threeKeys().slice(0, 3);
    if (velocityJump(keys, 1, 'slerp') < NO_JUMP) return 'smooth';
    return velocityJump(keys, 1, 'squad') < NO_JUMP ? 'jumps' : 'any';
  },
});

/** Slot 14, form B: SQUAD passes keys smoothly. */
const squadSmooth = (): ItemSpec => ({
  prompt: t('item.squad.prompt'),
  picture: { kind: 'keys', labels: keyLabels(4), alt: t('item.keysAlt', { count: 4 }) },
  options: [
    opt('smooth', t('item.squad.smooth')),
    opt('kink', t('item.squad.kink'), 'squad-kinks'),
    opt('misses', t('item.squad.misses'), 'squad-approximates'),
    opt('stops', t('item.squad.stops'), 'stops-at-keys'),
  ],
  key: 'smooth',
  explanation: t('item.squad.explanation'),
  lessons: ['several-keys'],
  verify: () => {
    const keys = threeKeys();
    if (!sameRotation(interpolate(keys, 1, 'squad'), keys[1]!.q)) return 'misses';
    if (velocityJump(keys, 1, 'squad') >= NO_JUMP) return 'kink';
    return 'smooth';
  },
});

/** Slot 15: a VRML key is a fraction of the cycle. */
function vrmlKeys(cycle: number, fraction: number): ItemSpec {
  return {
    prompt: t('item.vrml.prompt', { cycle: num(cycle), keys: `[${numbers(['0', num(fraction), '1'])}]` }),
    // The file is VRML: its numbers keep VRML's syntax in every language.
    code: `DEF Clock TimeSensor { cycleInterval ${cycle} loop TRUE }\nDEF Turn OrientationInterpolator {\n  key [ 0, ${fraction}, 1 ]\n  keyValue [ ${t('item.vrml.code')} ]\n}\nROUTE Clock.fraction_changed TO Turn.set_fraction`,
    options: [
      opt('fraction', t('item.vrml.fraction', { seconds: num(fraction * cycle) })),
      opt('seconds', t('item.vrml.seconds', { fraction: num(fraction) }), 'keys-seconds'),
      opt('even', t('item.vrml.even', { half: num(cycle / 2) }), 'keys-even'),
      opt('cycles', t('item.vrml.cycles', { cycle: num(cycle) }), 'keys-cycles'),
    ],
    key: 'fraction',
    explanation: t('item.vrml.explanation', { fraction: num(fraction), cycle: num(cycle), seconds: num(fraction * cycle) }),
    lessons: ['tweening'],
    verify: () => (Math.abs(fraction * cycle - cycle / 2) < 1e-12 ? 'even' : 'fraction'),
  };
}

/** The twins, their words in the page's language (built on first use, or again for a test in another language). */
const twins = (): readonly Twin[] => [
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
  { concept: 'quat-matrix', a: matrixSign(), b: matrixPreimages() },
  { concept: 'quat-matrix', a: matrixColumnItem('X', 1), b: matrixColumnItem('Z', 0) },
  { concept: 'interpolation-path', a: eulerDetour([90, 90, 0]), b: eulerDetour([0, 90, 90]) },
  { concept: 'interpolation-path', a: nlerpPath(), b: nlerpQuarter() },
  { concept: 'smoothness', a: slerpKinks(), b: squadSmooth() },
  { concept: 'vrml-keys', a: vrmlKeys(4, 0.25), b: vrmlKeys(10, 0.6) },
];

/** Items per form. */
export const ITEM_COUNT = 16;

function build(form: Form, all: readonly Twin[]): readonly CheckItem[] {
  return Object.freeze(
    all.map((twin, slot) => ({
      ...(form === 'A' ? twin.a : twin.b),
      id: `${form}${String(slot + 1).padStart(2, '0')}`,
      form,
      slot,
      concept: twin.concept,
    })),
  );
}

/** Both forms' items in the current language. */
export function buildItems(): Readonly<Record<Form, readonly CheckItem[]>> {
  const all = twins();
  if (all.length !== ITEM_COUNT) throw new RangeError(`the check has ${all.length} twins, not ${ITEM_COUNT}`);
  return Object.freeze({ A: build('A', all), B: build('B', all) });
}

let built: Readonly<Record<Form, readonly CheckItem[]>> | null = null;
/** Both forms' items, built on first use (start-up needs none of them: the Check tab is not on show). */
export const ITEMS: Readonly<Record<Form, readonly CheckItem[]>> = Object.freeze({
  get A() {
    return (built ??= buildItems()).A;
  },
  get B() {
    return (built ??= buildItems()).B;
  },
});

/** The options of `item` in the order one attempt shows them. */
export function shuffledOptions(item: CheckItem, random: { shuffle<T>(items: readonly T[]): T[] }): CheckOption[] {
  return random.shuffle(item.options);
}

/** Whether `answer` (an option id, or null when skipped) is right. */
export const isCorrect = (item: CheckItem, answer: string | null): boolean => answer === item.key;
