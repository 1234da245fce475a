// The task templates a teacher builds a task from in the lesson editor: five kinds of
// question, each drawing its fresh numbers from ranges the teacher sets, and each checked
// with the math module (never with text the app shows). A template makes ordinary
// Challenges (../types.ts), so a teacher's lesson runs in the same session, judge, hints,
// second try and worked solution as the built-in lessons.
import {
  conjugate, fromAxisAngle, lockedCombination, multiply, quat, rotate, toEuler, toMatrix, vec3,
  EULER_ORDERS, type EulerOrder, type Quat, type Vec3,
} from '../../math';
import { deg, rad } from '../format';
import type { Random } from '../random';
import { math, p, type Challenge, type Mistake, type NumberField } from '../types';
import type { WithheldFact } from '../../model/lessonSession';

/** A range the teacher sets for one fresh number: drawn in steps of `step` from [min, max]. */
export interface RangeSpec {
  readonly id: string;
  readonly label: string;
  readonly unit: string;
  /** The defaults the editor starts from. */
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The widest range that still makes a fair question. */
  readonly lowest: number;
  readonly highest: number;
}

export interface VariantSpec {
  readonly id: string;
  readonly label: string;
  readonly choices: readonly { readonly value: string; readonly label: string }[];
}

export type Ranges = Readonly<Record<string, readonly [number, number]>>;

export interface TaskTemplate {
  readonly id: TemplateId;
  readonly title: string;
  /** One line for the template picker. */
  readonly description: string;
  readonly prompt: string;
  readonly ranges: readonly RangeSpec[];
  readonly variant?: VariantSpec;
  readonly withhold: readonly WithheldFact[];
  make(random: Random, ranges: Ranges, variant: string, order: EulerOrder): Challenge;
}

export const TEMPLATE_IDS = ['euler-at-time', 'lock-survivor', 'quaternion-product', 'slerp-at-u', 'which-order-locks'] as const;
export type TemplateId = (typeof TEMPLATE_IDS)[number];

/** A number from `range` in steps of `step` (both ends included). */
function draw(random: Random, [min, max]: readonly [number, number], step: number): number {
  const count = Math.max(0, Math.floor((max - min) / step + 1e-9));
  return Number((min + step * random.int(0, count)).toFixed(6));
}

const angleField = (id: string, label: string): NumberField => ({ kind: 'number', id, label, unit: '°', tolerance: 0.5, period: 360 });
const numberField = (id: string, label: string, tolerance = 0.005): NumberField => ({ kind: 'number', id, label, tolerance });
const n = (value: number, digits = 3): string => String(Number(value.toFixed(digits))).replace('-', '−');
const AXIS_NAMES = ['x', 'y', 'z'] as const;
const UNIT_AXES: readonly Vec3[] = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)];

/** Range lookup with the template's default when the teacher set none. */
function rangeOf(template: TaskTemplate, ranges: Ranges, id: string): readonly [number, number] {
  const spec = template.ranges.find((r) => r.id === id)!;
  return ranges[id] ?? [spec.min, spec.max];
}

const stepOf = (template: TaskTemplate, id: string) => template.ranges.find((r) => r.id === id)!.step;

const eulerAtTime: TaskTemplate = {
  id: 'euler-at-time',
  title: 'Euler angles at a time',
  description: 'Two keys given as Euler angles; the student predicts the angles the Euler method shows at a time between them.',
  prompt: 'Predict the Euler angles the Euler method shows between two keys.',
  ranges: [
    { id: 'angle', label: 'Key angles', unit: '°', min: -90, max: 90, step: 5, lowest: -180, highest: 180 },
    { id: 'time', label: 'Time of the question', unit: 's', min: 0.5, max: 3.5, step: 0.5, lowest: 0.1, highest: 3.9 },
  ],
  withhold: ['euler-angles', 'interpolation'],
  make(random, ranges, _variant, order) {
    const angles = rangeOf(this, ranges, 'angle');
    const a = [0, 1, 2].map(() => draw(random, angles, stepOf(this, 'angle')));
    const b = [0, 1, 2].map(() => draw(random, angles, stepOf(this, 'angle')));
    const t = draw(random, rangeOf(this, ranges, 'time'), stepOf(this, 'time'));
    const u = t / 4;
    const names = [...order].map((axis, i) => `angle ${i + 1} (about ${axis})`);
    const fields = names.map((label, i) => angleField(`a${i}`, label));
    const at = a.map((v, i) => v + (b[i]! - v) * u);
    const solution = Object.fromEntries(at.map((v, i) => [`a${i}`, v]));
    const mistakes: Mistake[] = [
      { answer: Object.fromEntries(a.map((v, i) => [`a${i}`, v + (b[i]! - v) * (1 - u)])), feedback: 'That is the time counted from the second key: at u = t/4 the first key weighs 1 − u.' },
      { answer: Object.fromEntries(a.map((v, i) => [`a${i}`, v + (b[i]! - v) * t])), feedback: 'That uses the time in seconds as the fraction: the keys are 4 s apart, so the fraction is u = t / 4.' },
    ];
    const triple = (v: number[]) => v.map((x) => `${n(x)}°`).join(', ');
    return {
      question: [
        p(`Key 1 at 0 s has the Euler angles (${triple(a)}), key 2 at 4 s has (${triple(b)}), both in the order ${order}. The Euler method interpolates each angle on its own.`),
        p(`Which three angles does it show at t = ${n(t)} s?`),
      ],
      fields,
      solutions: [solution],
      mistakes,
      explanation: 'The Euler method blends each angle linearly: angle = a₁ + (a₂ − a₁) u with u = t / 4, every angle with the same u.',
      hints: ['Work out the fraction of the way from key 1 to key 2 first: the keys are 4 s apart.', 'Then move each angle that fraction of the way: a₁ + (a₂ − a₁) u.'],
      working: [math(`u = ${n(t)} / 4 = ${n(u)}`), p(`Each angle: a₁ + (a₂ − a₁) · ${n(u)}.`)],
      situation: { order, keyframes: [{ time: 0, euler: [a[0]!, a[1]!, a[2]!] }, { time: 4, euler: [b[0]!, b[1]!, b[2]!] }], compare: ['euler', 'slerp'], time: 0 },
      reveal: { order, keyframes: [{ time: 0, euler: [a[0]!, a[1]!, a[2]!] }, { time: 4, euler: [b[0]!, b[1]!, b[2]!] }], compare: ['euler', 'slerp'], time: t },
    };
  },
};

const TAIT_BRYAN = EULER_ORDERS.filter((o) => new Set(o).size === 3);

const lockSurvivor: TaskTemplate = {
  id: 'lock-survivor',
  title: 'What survives a lock',
  description: 'A pose at gimbal lock; the student says which combination of the outer angles survives and its value.',
  prompt: 'At gimbal lock, say which combination of the first and third angles still counts, and its value.',
  ranges: [{ id: 'angle', label: 'First and third angles', unit: '°', min: -60, max: 60, step: 5, lowest: -170, highest: 170 }],
  withhold: ['lock-combination', 'euler-angles'],
  make(random, ranges) {
    const order = random.pick(TAIT_BRYAN);
    const middle = random.pick([90, -90]);
    const range = rangeOf(this, ranges, 'angle');
    let a: number, c: number;
    do {
      a = draw(random, range, stepOf(this, 'angle'));
      c = draw(random, range, stepOf(this, 'angle'));
    } while (a === c || a === -c);
    const survivor = lockedCombination(order, rad(middle), 'intrinsic')!;
    const value = survivor === 'a+c' ? a + c : a - c;
    const other = survivor === 'a+c' ? 'a-c' : 'a+c';
    const label = (s: string) => (s === 'a+c' ? 'a + c' : 'a − c');
    return {
      question: [
        p(`The rig is in the order ${order} (intrinsic) with the angles a = ${n(a)}°, b = ${n(middle)}°, c = ${n(c)}°: the middle angle is at ${n(middle)}°, so the first and third rings turn about the same axis.`),
        p('Which combination of a and c still changes the orientation, and what is its value?'),
      ],
      fields: [
        { kind: 'choice', id: 'which', label: 'The combination that survives', options: [{ value: 'a+c', label: 'a + c' }, { value: 'a-c', label: 'a − c' }] },
        angleField('value', 'Its value'),
      ],
      solutions: [{ which: survivor, value }],
      mistakes: [{ answer: { which: other, value: other === 'a+c' ? a + c : a - c }, feedback: `The two rings turn about the same axis, but in ${order} at b = ${n(middle)}° one of them turns the other way.` }],
      explanation: `In ${order} at b = ${n(middle)}° the first and third axes line up ${survivor === 'a+c' ? 'the same way' : 'opposite ways'}, so only ${label(survivor)} changes the orientation.`,
      hints: ['Write the rotation as R₁(a) R₂(b) R₃(c) and put the middle angle at its lock value.', 'Check whether the third axis, carried by the middle turn, ends up along the first axis or against it.'],
      working: [p(`With b = ${n(middle)}° the third axis lies ${survivor === 'a+c' ? 'along' : 'against'} the first, so the turn is one turn by ${label(survivor)} = ${n(value)}°.`)],
      situation: { order, frame: 'intrinsic', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [a, middle, c] }], compare: ['euler', 'slerp'], time: 2 },
    };
  },
};

const pure = (v: Vec3): Quat => quat(0, v.x, v.y, v.z);

function productChallenge(template: TaskTemplate, random: Random, ranges: Ranges): Challenge {
  const range = rangeOf(template, ranges, 'component');
  const pick = () => draw(random, range, 1);
  const a = quat(pick(), pick(), pick(), pick());
  const b = quat(pick(), pick(), pick(), pick());
  const ab = multiply(a, b);
  const ba = multiply(b, a);
  const q = (x: Quat) => `(${n(x.w)}, ${n(x.x)}, ${n(x.y)}, ${n(x.z)})`;
  const fields = ['w', 'x', 'y', 'z'].map((c) => numberField(c, `${c} of the product`));
  const as = (x: Quat) => ({ w: x.w, x: x.x, y: x.y, z: x.z });
  return {
    question: [p(`Let a = ${q(a)} and b = ${q(b)}, written (w, x, y, z). What is the Hamilton product a b?`)],
    fields,
    solutions: [as(ab)],
    mistakes: [{ answer: as(ba), feedback: 'That is b a: the product of quaternions depends on the order, and the cross product changes sign.' }],
    explanation: 'a b = [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂], and the cross product makes the order matter.',
    hints: ['Split each quaternion into its scalar w and its vector (x, y, z).', 'Use a b = [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂].'],
    working: [math('ab = [w_1w_2 - \\mathbf v_1\\cdot\\mathbf v_2,\\; w_1\\mathbf v_2 + w_2\\mathbf v_1 + \\mathbf v_1\\times\\mathbf v_2]')],
  };
}

function turnQuestion(template: TaskTemplate, random: Random, ranges: Ranges) {
  const axis = random.int(0, 2);
  const angle = draw(random, rangeOf(template, ranges, 'angle'), stepOf(template, 'angle'));
  return { axis, angle, q: fromAxisAngle(UNIT_AXES[axis]!, rad(angle)) };
}

function sandwichChallenge(template: TaskTemplate, random: Random, ranges: Ranges): Challenge {
  const { axis, angle, q } = turnQuestion(template, random, ranges);
  let v: Vec3;
  do v = vec3(random.int(-2, 2), random.int(-2, 2), random.int(-2, 2));
  while ([v.x, v.y, v.z].filter((c, i) => i !== axis && c !== 0).length === 0);
  const right = rotate(q, v);
  const back = rotate(conjugate(q), v);
  const as = (x: Vec3) => ({ x: x.x, y: x.y, z: x.z });
  return {
    question: [p(`q turns by ${n(angle)}° about the ${AXIS_NAMES[axis]} axis. Where does q v q̄ take v = (${n(v.x)}, ${n(v.y)}, ${n(v.z)})?`)],
    fields: ['x', 'y', 'z'].map((c) => numberField(c, `${c} of q v q̄`, 0.01)),
    solutions: [as(right)],
    mistakes: [{ answer: as(back), feedback: 'That is q̄ v q: it turns the other way, by minus the angle.' }],
    explanation: `q v q̄ turns v by the full ${n(angle)}° about the axis (each side contributes half), leaving the part along the axis alone.`,
    hints: ['Keep the part of v along the axis; only the part across it turns.', `Turn the part across the axis by ${n(angle)}°, counter-clockwise seen from the tip of the axis.`],
    working: [math(`q = [\\cos ${n(angle / 2)}^\\circ,\\; \\sin ${n(angle / 2)}^\\circ\\, \\mathbf ${AXIS_NAMES[axis]}]`)],
  };
}

function matrixChallenge(template: TaskTemplate, random: Random, ranges: Ranges): Challenge {
  const { axis, angle, q } = turnQuestion(template, random, ranges);
  const row = random.int(0, 2);
  let col = random.int(0, 2);
  if (row === axis && col === axis) col = (col + 1) % 3;
  const m = toMatrix(q);
  const entry = m[row * 3 + col]!;
  const transposed = m[col * 3 + row]!;
  return {
    question: [p(`q turns by ${n(angle)}° about the ${AXIS_NAMES[axis]} axis. What is the entry in row ${row + 1}, column ${col + 1} of its rotation matrix R (columns are the images of x, y, z)?`)],
    fields: [numberField('entry', `R${row + 1}${col + 1}`, 0.01)],
    solutions: [{ entry }],
    mistakes: row === col || Math.abs(transposed - entry) < 0.01 ? [] : [{ answer: { entry: transposed }, feedback: 'That is the entry of the transposed matrix, the opposite turn: column j of R is where axis j goes.' }],
    explanation: `Column ${col + 1} of R is where the ${AXIS_NAMES[col]} axis goes; the entry is its ${AXIS_NAMES[row]} coordinate.`,
    hints: [`Find where the ${AXIS_NAMES[col]} axis goes under the turn.`, `Then read off its ${AXIS_NAMES[row]} coordinate.`],
    working: [p(`The ${AXIS_NAMES[col]} axis goes to a point whose ${AXIS_NAMES[row]} coordinate is R${row + 1}${col + 1}.`)],
  };
}

const quaternionProduct: TaskTemplate = {
  id: 'quaternion-product',
  title: 'A product, q v q̄ or a matrix entry',
  description: 'Quaternion algebra: the Hamilton product of two quaternions, a vector turned by q v q̄, or one entry of the rotation matrix.',
  prompt: 'Work out the quaternion algebra by hand.',
  ranges: [
    { id: 'component', label: 'Components of the product (whole numbers)', unit: '', min: -2, max: 2, step: 1, lowest: -9, highest: 9 },
    { id: 'angle', label: 'Turn angle (q v q̄, matrix)', unit: '°', min: 30, max: 180, step: 30, lowest: -180, highest: 180 },
  ],
  variant: {
    id: 'kind', label: 'Question',
    choices: [{ value: 'product', label: 'The product a b' }, { value: 'sandwich', label: 'q v q̄' }, { value: 'matrix', label: 'A matrix entry' }],
  },
  withhold: ['quaternion-algebra', 'quaternion', 'matrix'],
  make(random, ranges, variant) {
    if (variant === 'sandwich') return sandwichChallenge(this, random, ranges);
    if (variant === 'matrix') return matrixChallenge(this, random, ranges);
    return productChallenge(this, random, ranges);
  },
};

const slerpAtU: TaskTemplate = {
  id: 'slerp-at-u',
  title: 'SLERP weights or the angle turned',
  description: 'From the identity to a turn about an axis: the angle SLERP has turned at u, or its two weights.',
  prompt: 'Predict SLERP between two keys at a fraction u of the way.',
  ranges: [
    { id: 'angle', label: 'Turn between the keys', unit: '°', min: 40, max: 160, step: 10, lowest: 10, highest: 179 },
    { id: 'u', label: 'Fraction u', unit: '', min: 0.1, max: 0.9, step: 0.1, lowest: 0.05, highest: 0.95 },
  ],
  variant: { id: 'kind', label: 'Question', choices: [{ value: 'angle', label: 'The angle turned at u' }, { value: 'weights', label: 'The two SLERP weights' }] },
  withhold: ['interpolation', 'path-measures'],
  make(random, ranges, variant) {
    const axis = random.int(0, 2);
    const angle = draw(random, rangeOf(this, ranges, 'angle'), stepOf(this, 'angle'));
    const u = draw(random, rangeOf(this, ranges, 'u'), stepOf(this, 'u'));
    const q1 = fromAxisAngle(UNIT_AXES[axis]!, rad(angle));
    const omega = rad(angle) / 2;
    const w0 = Math.sin((1 - u) * omega) / Math.sin(omega);
    const w1 = Math.sin(u * omega) / Math.sin(omega);
    const keys = { keyframes: [{ time: 0, q: { w: 1, x: 0, y: 0, z: 0 } }, { time: 4, q: { w: q1.w, x: q1.x, y: q1.y, z: q1.z } }], compare: ['slerp', 'euler'] as ['slerp', 'euler'] };
    const lead = p(`Key 1 is the identity; key 2 turns by ${n(angle)}° about the ${AXIS_NAMES[axis]} axis. SLERP runs from key 1 (u = 0) to key 2 (u = 1).`);
    const common = { situation: { ...keys, time: 0 }, reveal: { ...keys, time: 4 * u } };
    if (variant === 'weights') {
      return {
        ...common,
        question: [lead, p(`At u = ${n(u)}, SLERP is w₀ q₀ + w₁ q₁. What are the weights w₀ and w₁?`)],
        fields: [numberField('w0', 'w₀', 0.01), numberField('w1', 'w₁', 0.01)],
        solutions: [{ w0, w1 }],
        mistakes: [{ answer: { w0: 1 - u, w1: u }, feedback: 'Those are the weights of a straight line (LERP): SLERP weighs by sines of angles on the sphere, and its weights add up to more than 1.' }],
        explanation: 'The weights are sin((1 − u)Ω)/sin Ω and sin(uΩ)/sin Ω, where Ω is the angle between the quaternions on S³: half the turn.',
        hints: ['Ω is the angle between q₀ and q₁ as unit vectors in 4-D: half the turn between the keys.', 'w₀ = sin((1 − u)Ω)/sin Ω, w₁ = sin(uΩ)/sin Ω.'],
        working: [math(`\\Omega = ${n(angle / 2)}^\\circ,\\quad w_0 = \\frac{\\sin(${n(1 - u)}\\,\\Omega)}{\\sin\\Omega},\\quad w_1 = \\frac{\\sin(${n(u)}\\,\\Omega)}{\\sin\\Omega}`)],
      };
    }
    return {
      ...common,
      question: [lead, p(`How far has the body turned at u = ${n(u)}?`)],
      fields: [{ ...angleField('turned', 'Angle turned'), period: undefined }],
      solutions: [{ turned: u * angle }],
      mistakes: [{ answer: { turned: u * angle / 2 }, feedback: 'That is the angle on S³, half the turn: the body turns twice the angle its quaternion moves.' }],
      explanation: 'SLERP moves at a constant speed along the great circle, so the body turns the fraction u of the whole turn.',
      hints: ['SLERP runs at a constant angular speed.', 'So the angle turned is the fraction u of the whole turn between the keys.'],
      working: [math(`${n(u)} \\times ${n(angle)}^\\circ`)],
    };
  },
};

const PROPER = EULER_ORDERS.filter((o) => new Set(o).size === 2);

const whichOrderLocks: TaskTemplate = {
  id: 'which-order-locks',
  title: 'Which order locks for a pose',
  description: 'A single turn about an axis; the student picks the Euler order that is at gimbal lock in that pose.',
  prompt: 'Find the Euler order that is at gimbal lock for the pose.',
  ranges: [{ id: 'angle', label: 'Turn angle (for orders like XYX)', unit: '°', min: 20, max: 160, step: 10, lowest: 5, highest: 175 }],
  withhold: ['lock-combination', 'euler-angles'],
  make(random, ranges) {
    const properLock = random.next() < 0.5;
    const locked = random.pick(properLock ? PROPER : TAIT_BRYAN);
    const axisLetter = properLock ? locked[0]! : locked[1]!;
    const axis = 'XYZ'.indexOf(axisLetter);
    const angle = properLock ? draw(random, rangeOf(this, ranges, 'angle'), stepOf(this, 'angle')) * random.sign() : random.pick([90, -90]);
    const pose = fromAxisAngle(UNIT_AXES[axis]!, rad(angle));
    const free = random.shuffle(EULER_ORDERS.filter((o) => o !== locked && !toEuler(pose, o).gimbalLock)).slice(0, 3);
    const options = random.shuffle([locked, ...free]).map((o) => ({ value: o, label: o }));
    return {
      question: [
        p(`The body is turned by ${n(angle)}° about the ${axisLetter} axis, and by nothing else. Which of these Euler orders (intrinsic) is at gimbal lock in this pose?`),
      ],
      fields: [{ kind: 'choice', id: 'order', label: 'The order at lock', options }],
      solutions: [{ order: locked }],
      mistakes: [],
      explanation: properLock
        ? `In ${locked} the first and last axes are both ${axisLetter}: a turn about ${axisLetter} alone leaves the middle angle at 0°, where an order like ${locked} locks.`
        : `In ${locked} the middle axis is ${axisLetter}: its angle is ${n(angle)}°, where an order with three different axes locks.`,
      hints: ['An order with three different axes locks when its middle angle is ±90°; one like XYX locks at 0° or 180°.', `Find the middle angle of each order for a turn about ${axisLetter} alone.`],
      working: [p(`Expressed in ${locked}, the pose has the middle angle ${n(deg(Math.abs(toEuler(pose, locked).angles[1])))}°.`)],
      situation: { order: 'XYZ', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w: pose.w, x: pose.x, y: pose.y, z: pose.z } }], compare: ['slerp', 'euler'], time: 2 },
    };
  },
};

export const TASK_TEMPLATES: readonly TaskTemplate[] = Object.freeze([eulerAtTime, lockSurvivor, quaternionProduct, slerpAtU, whichOrderLocks]);

export function templateById(id: string): TaskTemplate | undefined {
  return TASK_TEMPLATES.find((t) => t.id === id);
}

/** Why a range the teacher typed cannot make fair questions, or null when it can. */
export function rangeProblem(spec: RangeSpec, range: readonly [number, number]): string | null {
  const [min, max] = range;
  if (!Number.isFinite(min) || !Number.isFinite(max)) return 'Both ends must be numbers.';
  if (min < spec.lowest || max > spec.highest) return `Keep it within ${n(spec.lowest)} … ${n(spec.highest)}${spec.unit}.`;
  if (min > max) return 'The lowest value is above the highest.';
  if (max - min < spec.step) return `Leave room for fresh numbers: at least ${n(spec.step)}${spec.unit} between the ends.`;
  return null;
}

