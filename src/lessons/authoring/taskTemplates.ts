// The task templates a teacher builds a task from in the lesson editor: five kinds of
// question, each written as a template of the lesson format (docs/lesson-format.md, "Tasks as
// templates") whose fresh numbers come from ranges the teacher sets. The answers are
// expressions of the lessons' expression language over the drawn numbers, so a teacher's
// lesson is checked by the same math as the built-in ones, and runs in the same session,
// judge, hints, second try and worked solution.
import type { EulerOrder } from '../../math';
import type { DocTask, DocTemplate } from '../doc/document';
import type { WithheldFact } from '../../model/lessonSession';

/** A range the teacher sets for one kind of fresh number: drawn in steps of `step` from [min, max]. */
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
  readonly label: string;
  readonly choices: readonly { readonly value: string; readonly label: string }[];
}

export type Ranges = Readonly<Record<string, readonly [number, number]>>;

/** What the editor keeps of a task built from a template, to edit it again. */
export interface TaskChoice {
  readonly template: TemplateId;
  readonly ranges: Ranges;
  readonly variant: string;
  readonly rounds: number;
}

export interface TaskTemplate {
  readonly id: TemplateId;
  readonly title: string;
  /** One line for the template picker. */
  readonly description: string;
  readonly prompt: string;
  readonly ranges: readonly RangeSpec[];
  readonly variant?: VariantSpec;
  readonly withhold: readonly WithheldFact[];
  /** The template with the teacher's ranges (each checked with rangeProblem first). */
  template(range: (id: string) => Draw, variant: string, order: EulerOrder): DocTemplate;
}

/** A range as expressions: `draw` draws from it in its steps. */
export interface Draw {
  readonly draw: string;
  readonly min: number;
  readonly max: number;
}

export const TEMPLATE_IDS = ['euler-at-time', 'lock-combination', 'quaternion-product', 'slerp-weights', 'which-order-locks'] as const;
export type TemplateId = (typeof TEMPLATE_IDS)[number];

export const MIN_ROUNDS = 1;
export const MAX_ROUNDS = 10;

const literal = (x: number): string => String(Number(x.toFixed(6)));

/** An expression drawing a number from [min, max] in steps of `step`, both ends included. */
export function drawExpression(min: number, max: number, step: number): string {
  const count = Math.max(0, Math.floor((max - min) / step + 1e-9));
  return `round(${literal(min)} + ${literal(step)} * int(0, ${count}), 6)`;
}

const angleField = (id: string, label: string) => ({ kind: 'number' as const, id, label, unit: '°', tolerance: 0.5, period: 360 });
const numberField = (id: string, label: string, tolerance = 0.01) => ({ kind: 'number' as const, id, label, tolerance });
const AXIS_PARAMS: readonly (readonly [string, string])[] = [
  ['axisName', 'pick(["x", "y", "z"])'],
  ['axis', 'axisName == "x" ? vec(1, 0, 0) : axisName == "y" ? vec(0, 1, 0) : vec(0, 0, 1)'],
];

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
  template(range, _variant, order) {
    const angle = range('angle').draw;
    const keys = [
      { time: 0, euler: '=[a1, a2, a3]' },
      { time: 4, euler: '=[b1, b2, b3]' },
    ];
    return {
      params: [
        ['order', JSON.stringify(order)],
        ...['a1', 'a2', 'a3', 'b1', 'b2', 'b3'].map((name) => [name, angle] as const),
        ['t', range('time').draw],
        ['u', 't / 4'],
        ['r1', 'a1 + (b1 - a1) * u'], ['r2', 'a2 + (b2 - a2) * u'], ['r3', 'a3 + (b3 - a3) * u'],
      ],
      where: ['abs(b1 - a1) + abs(b2 - a2) + abs(b3 - a3) >= 30'],
      question: 'Key 1 at 0 s has the Euler angles ({degText(a1, 0)}, {degText(a2, 0)}, {degText(a3, 0)}), key 2 at 4 s has ({degText(b1, 0)}, {degText(b2, 0)}, {degText(b3, 0)}), both in the order {order}. The Euler method interpolates each angle on its own. Which three angles does it show at t = {num(t, 2)} s?',
      fields: [angleField('a1', `Angle 1 (about ${order[0]})`), angleField('a2', `Angle 2 (about ${order[1]})`), angleField('a3', `Angle 3 (about ${order[2]})`)],
      solutions: [{ a1: 'r1', a2: 'r2', a3: 'r3' }],
      mistakes: [
        { answer: { a1: 'b1 + (a1 - b1) * u', a2: 'b2 + (a2 - b2) * u', a3: 'b3 + (a3 - b3) * u' }, feedback: 'That counts the fraction from the second key: at u = t / 4 the first key weighs 1 − u.' },
      ],
      hints: ['Work out the fraction of the way from key 1 to key 2 first: the keys are 4 s apart.', 'Then move each angle that fraction of the way: a₁ + (a₂ − a₁) u.'],
      working: ['u = {num(t, 2)} / 4 = {num(u, 3)}; each angle is a₁ + (a₂ − a₁) · {num(u, 3)}.'],
      explanation: 'The Euler method blends each angle linearly, a₁ + (a₂ − a₁) u with u = t / 4, every angle with the same u.',
      situation: { order: '=order', frame: 'intrinsic', keyframes: keys, compare: ['euler', 'slerp'], time: 0 },
      reveal: { order: '=order', frame: 'intrinsic', keyframes: keys, compare: ['euler', 'slerp'], time: '=t' },
    };
  },
};

const lockCombination: TaskTemplate = {
  id: 'lock-combination',
  title: 'What survives a lock',
  description: 'A pose at gimbal lock; the student says which combination of the outer angles survives, and its value.',
  prompt: 'At gimbal lock, say which combination of the first and third angles still counts, and its value.',
  ranges: [{ id: 'angle', label: 'First and third angles', unit: '°', min: -60, max: 60, step: 5, lowest: -170, highest: 170 }],
  withhold: ['lock-combination', 'euler-angles'],
  template(range) {
    const pose = { order: '=order', frame: '=frame', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: '=[a, b, c]' }], compare: ['euler', 'slerp'], time: 2 };
    return {
      params: [
        ['order', 'pick(taitBryanOrders())'],
        ['frame', 'pick(["intrinsic", "extrinsic"])'],
        ['b', 'pick([90, -90])'],
        ['a', range('angle').draw],
        ['c', range('angle').draw],
        ['combination', 'lockedCombination(order, b, frame)'],
        ['value', 'combination == "a+c" ? a + c : a - c'],
      ],
      where: ['abs(abs(a) - abs(c)) >= 10'],
      question: 'At key 2 (2 s on the timeline) the rig shows {frame} {order} with a = {degText(a, 0)}, b = {degText(b, 0)}, c = {degText(c, 0)}: locked. Which combination of a and c is all that is left, and what is its value?',
      fields: [
        { kind: 'choice', id: 'combination', label: 'What is left', options: [{ value: 'a+c', label: 'a + c' }, { value: 'a-c', label: 'a − c' }] },
        angleField('value', 'Its value'),
      ],
      solutions: [{ combination: 'combination', value: 'value' }],
      mistakes: [{ answer: { combination: 'combination == "a+c" ? "a-c" : "a+c"', value: 'combination == "a+c" ? a - c : a + c' }, feedback: 'Check the rule: cyclic or not, the frame, and the sign of b each swap it.' }],
      hints: ['Is the order cyclic (XYZ, YZX, ZXY) or not? Is the frame intrinsic or extrinsic? Is b +90° or −90°?', 'With b at ±90° the first and third rings turn about one axis: the same way or opposite ways.'],
      working: ['{combination == "a+c" ? "a + c" : "a − c"} survives in {frame} {order} at b = {degText(b, 0)}: its value is {degText(value, 0)}.'],
      explanation: 'At this middle angle the inner ring\'s axis lies along the outer ring\'s axis, so only one combination of a and c still turns the body.',
      situation: pose,
      reveal: pose,
    };
  },
};

function productTemplate(range: (id: string) => Draw): DocTemplate {
  const c = range('component');
  const whole = `int(${literal(Math.ceil(c.min))}, ${literal(Math.floor(c.max))})`;
  return {
    params: [
      ['a', `quat(${whole}, ${whole}, ${whole}, ${whole})`],
      ['b', `quat(${whole}, ${whole}, ${whole}, ${whole})`],
      ['p', 'a * b'],
      ['r', 'b * a'],
    ],
    where: ['norm(cross(vec(a.x, a.y, a.z), vec(b.x, b.y, b.z))) > 0'],
    question: 'Let a = {quatText(a, 0)} and b = {quatText(b, 0)}, written (w, x, y, z). What is the Hamilton product a b?',
    fields: ['w', 'x', 'y', 'z'].map((k) => numberField(k, `${k} of a b`)),
    solutions: [{ w: 'p.w', x: 'p.x', y: 'p.y', z: 'p.z' }],
    mistakes: [{ answer: { w: 'r.w', x: 'r.x', y: 'r.y', z: 'r.z' }, feedback: 'That is b a: the product of quaternions depends on the order, and the cross product changes sign.' }],
    hints: ['Split each quaternion into its scalar w and its vector (x, y, z).', 'Use a b = [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂].'],
    working: ['a b = [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂] = {quatText(p, 0)}.'],
    explanation: 'a b = [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂]; the cross product makes the order matter.',
  };
}

function sandwichTemplate(range: (id: string) => Draw): DocTemplate {
  return {
    params: [
      ...AXIS_PARAMS,
      ['angle', range('angle').draw],
      ['q', 'axisAngle(axis, angle)'],
      ['v', 'vec(int(-2, 2), int(-2, 2), int(-2, 2))'],
      ['r', 'rotate(q, v)'],
      ['back', 'rotate(conj(q), v)'],
    ],
    where: ['norm(cross(axis, v)) > 0.5', 'abs(angle) > 0', 'norm(r - back) > 0.1'],
    question: 'q turns by {degText(angle, 0)} about the {axisName} axis. Where does q v q̄ take v = {vecText(v, 0)}?',
    fields: ['x', 'y', 'z'].map((k) => numberField(k, `${k} of q v q̄`)),
    solutions: [{ x: 'r.x', y: 'r.y', z: 'r.z' }],
    mistakes: [{ answer: { x: 'back.x', y: 'back.y', z: 'back.z' }, feedback: 'That is q̄ v q: it turns the other way, by minus the angle.' }],
    hints: ['The part of v along the axis stays; only the part across it turns.', 'Turn the part across the axis by the angle, counter-clockwise seen from the tip of the axis.'],
    working: ['q = [cos {degText(angle / 2, 1)}, sin {degText(angle / 2, 1)} {axisName}], and q v q̄ = {vecText(r, 3)}.'],
    explanation: 'q v q̄ turns v by the whole angle about the axis (each side turns it by half), and leaves the part along the axis alone.',
  };
}

function matrixTemplate(range: (id: string) => Draw): DocTemplate {
  return {
    params: [
      ...AXIS_PARAMS,
      ['angle', range('angle').draw],
      ['q', 'axisAngle(axis, angle)'],
      ['m', 'matrix(q)'],
      ['row', 'int(1, 3)'],
      ['col', 'int(1, 3)'],
      ['value', 'entry(m, row, col)'],
      ['swapped', 'entry(m, col, row)'],
      ['colName', 'col == 1 ? "x" : col == 2 ? "y" : "z"'],
      ['rowName', 'row == 1 ? "x" : row == 2 ? "y" : "z"'],
    ],
    where: ['abs(value) > 0.01 || abs(swapped) > 0.01', 'abs(angle) > 0'],
    question: 'q turns by {degText(angle, 0)} about the {axisName} axis. What is the entry in row {row}, column {col} of its rotation matrix R (whose columns are the images of x, y and z)?',
    fields: [numberField('entry', 'The entry')],
    solutions: [{ entry: 'value' }],
    mistakes: [{ answer: { entry: 'swapped' }, feedback: 'That is the entry of the transposed matrix, the opposite turn: column j of R is where axis j goes.', when: 'abs(value - swapped) > 0.01' }],
    hints: ['Column j of R is where the j-th axis goes.', 'Turn that axis by the angle about the rotation axis and read off the coordinate of the row.'],
    working: ['The {colName} axis goes to the column {col} of R; its {rowName} coordinate is {num(value, 3)}.'],
    explanation: 'Column j of R is where the j-th axis goes under the turn; the entry is its coordinate along the row\'s axis.',
  };
}

const quaternionProduct: TaskTemplate = {
  id: 'quaternion-product',
  title: 'A product, q v q̄ or a matrix entry',
  description: 'Quaternion algebra by hand: the Hamilton product of two quaternions, a vector turned by q v q̄, or one entry of the rotation matrix.',
  prompt: 'Work out the quaternion algebra by hand.',
  ranges: [
    { id: 'component', label: 'Components of a and b (whole numbers)', unit: '', min: -2, max: 2, step: 1, lowest: -9, highest: 9 },
    { id: 'angle', label: 'Turn angle (q v q̄, matrix)', unit: '°', min: 30, max: 180, step: 30, lowest: -180, highest: 180 },
  ],
  variant: {
    label: 'Question',
    choices: [{ value: 'product', label: 'The product a b' }, { value: 'sandwich', label: 'A vector turned: q v q̄' }, { value: 'matrix', label: 'An entry of the matrix' }],
  },
  withhold: ['quaternion-algebra', 'quaternion', 'matrix'],
  template(range, variant) {
    if (variant === 'sandwich') return sandwichTemplate(range);
    if (variant === 'matrix') return matrixTemplate(range);
    return productTemplate(range);
  },
};

const slerpWeights: TaskTemplate = {
  id: 'slerp-weights',
  title: 'SLERP weights or the angle turned',
  description: 'From the identity to a turn about an axis: the angle SLERP has turned at u, or its two weights.',
  prompt: 'Predict SLERP between two keys at a fraction u of the way.',
  ranges: [
    { id: 'angle', label: 'Turn between the keys', unit: '°', min: 40, max: 160, step: 10, lowest: 10, highest: 179 },
    { id: 'u', label: 'Fraction u', unit: '', min: 0.1, max: 0.9, step: 0.1, lowest: 0.05, highest: 0.95 },
  ],
  variant: { label: 'Question', choices: [{ value: 'angle', label: 'The angle turned at u' }, { value: 'weights', label: 'The two SLERP weights' }] },
  withhold: ['interpolation', 'path-measures'],
  template(range, variant) {
    const keys = [{ time: 0, q: { w: 1, x: 0, y: 0, z: 0 } }, { time: 4, q: '=q1' }];
    const params: [string, string][] = [
      ...AXIS_PARAMS.map(([a, b]) => [a, b] as [string, string]),
      ['angle', range('angle').draw],
      ['u', range('u').draw],
      ['q1', 'axisAngle(axis, angle)'],
      ['w0', 'sin((1 - u) * angle / 2) / sin(angle / 2)'],
      ['w1', 'sin(u * angle / 2) / sin(angle / 2)'],
    ];
    const lead = 'Key 1 (at 0 s) is the identity; key 2 (at 4 s) turns by {degText(angle, 0)} about the {axisName} axis. SLERP runs from key 1 (u = 0) to key 2 (u = 1).';
    const scenes = {
      situation: { keyframes: keys, compare: ['slerp', 'euler'], time: 0 },
      reveal: { keyframes: keys, compare: ['slerp', 'euler'], time: '=4 * u' },
    };
    if (variant === 'weights') {
      return {
        ...scenes,
        params,
        question: `${lead} At u = {num(u, 2)}, SLERP is w₀ q₀ + w₁ q₁. What are the weights w₀ and w₁?`,
        fields: [numberField('w0', 'w₀'), numberField('w1', 'w₁')],
        solutions: [{ w0: 'w0', w1: 'w1' }],
        mistakes: [{ answer: { w0: '1 - u', w1: 'u' }, feedback: 'Those are the weights of a straight line (LERP): SLERP weighs by sines of angles on the sphere, and its weights add up to more than 1.' }],
        hints: ['Ω is the angle between q₀ and q₁ as unit vectors in 4-D: half the turn between the keys.', 'w₀ = sin((1 − u)Ω) / sin Ω and w₁ = sin(uΩ) / sin Ω.'],
        working: ['Ω = {degText(angle / 2, 1)}; w₀ = sin({num(1 - u, 2)} Ω) / sin Ω = {num(w0, 3)}, w₁ = sin({num(u, 2)} Ω) / sin Ω = {num(w1, 3)}.'],
        explanation: 'The weights are sin((1 − u)Ω) / sin Ω and sin(uΩ) / sin Ω, where Ω, the angle between the quaternions on S³, is half the turn.',
      };
    }
    return {
      ...scenes,
      params,
      question: `${lead} How far has the body turned at u = {num(u, 2)}?`,
      fields: [{ kind: 'number', id: 'turned', label: 'Angle turned', unit: '°', tolerance: 0.5 }],
      solutions: [{ turned: 'u * angle' }],
      mistakes: [{ answer: { turned: 'u * angle / 2' }, feedback: 'That is the angle on S³, half the turn: the body turns twice the angle its quaternion moves.' }],
      hints: ['SLERP runs at a constant angular speed.', 'So the angle turned is the fraction u of the whole turn between the keys.'],
      working: ['{num(u, 2)} × {degText(angle, 0)} = {degText(u * angle, 1)}.'],
      explanation: 'SLERP moves at a constant speed along the great circle, so the body has turned the fraction u of the whole turn.',
    };
  },
};

const whichOrderLocks: TaskTemplate = {
  id: 'which-order-locks',
  title: 'Which order locks for a pose',
  description: 'A single turn about one axis; the student picks, of four Euler orders, the one at gimbal lock in that pose.',
  prompt: 'Find the Euler order that is at gimbal lock for the pose.',
  ranges: [{ id: 'angle', label: 'Turn angle (for orders like XYX)', unit: '°', min: 20, max: 160, step: 10, lowest: 5, highest: 175 }],
  withhold: ['lock-combination', 'euler-angles'],
  template(range) {
    return {
      params: [
        ['proper', 'chance(0.5)'],
        ['axisName', 'pick(["X", "Y", "Z"])'],
        // The orders that lock for a turn about that axis alone: first and last axis it (XYX…), or middle axis it (XYZ…).
        ['locked', 'pick(proper ? (axisName == "X" ? ["XYX", "XZX"] : axisName == "Y" ? ["YXY", "YZY"] : ["ZXZ", "ZYZ"]) : (axisName == "X" ? ["YXZ", "ZXY"] : axisName == "Y" ? ["XYZ", "ZYX"] : ["XZY", "YZX"]))'],
        ['axis', 'axisName == "X" ? vec(1, 0, 0) : axisName == "Y" ? vec(0, 1, 0) : vec(0, 0, 1)'],
        ['angle', `proper ? sign() * ${range('angle').draw} : pick([90, -90])`],
        ['pose', 'axisAngle(axis, angle)'],
        ['o2', 'pick(orders())'],
        ['o3', 'pick(orders())'],
        ['o4', 'pick(orders())'],
        ['slots', 'shuffle([locked, o2, o3, o4])'],
        ['answer', '["A", "B", "C", "D"][indexOf(slots, locked)]'],
      ],
      where: [
        '!locksAt(o2, "intrinsic", pose) && !locksAt(o3, "intrinsic", pose) && !locksAt(o4, "intrinsic", pose)',
        'o2 != o3 && o2 != o4 && o3 != o4',
      ],
      question: 'The body is turned by {degText(angle, 0)} about the {axisName} axis, and by nothing else. Which of these Euler orders (intrinsic) is at gimbal lock in this pose? A: {slots[0]}, B: {slots[1]}, C: {slots[2]}, D: {slots[3]}.',
      fields: [{ kind: 'choice', id: 'order', label: 'The order at lock', options: ['A', 'B', 'C', 'D'].map((v) => ({ value: v, label: v })) }],
      solutions: [{ order: 'answer' }],
      hints: ['An order with three different axes locks when its middle angle is ±90°; one like XYX locks at 0° or 180°.', 'For a turn about one axis alone, find each order\'s middle angle: is that axis its middle axis, or its first and last?'],
      working: ['{locked}: {proper ? "its first and last axes are both " + axisName + ", and a turn about " + axisName + " alone leaves its middle angle at 0°" : "its middle axis is " + axisName + ", turned by " + degText(angle, 0)}.'],
      explanation: 'An order with three different axes locks at a middle angle of ±90°, one like XYX at 0° or 180°; only one of the four is there.',
      situation: { order: 'XYZ', keyframes: [{ time: 0, q: { w: 1, x: 0, y: 0, z: 0 } }, { time: 2, q: '=pose' }], compare: ['slerp', 'euler'], time: 2 },
    };
  },
};

export const TASK_TEMPLATES: readonly TaskTemplate[] = Object.freeze([eulerAtTime, lockCombination, quaternionProduct, slerpWeights, whichOrderLocks]);

export function templateById(id: string): TaskTemplate | undefined {
  return TASK_TEMPLATES.find((t) => t.id === id);
}

const show = (x: number) => literal(x).replace('-', '−');

/** Why a range the teacher typed cannot make fair questions, or null when it can. */
export function rangeProblem(spec: RangeSpec, range: readonly [number, number]): string | null {
  const [min, max] = range;
  if (!Number.isFinite(min) || !Number.isFinite(max)) return 'Both ends must be numbers.';
  if (min < spec.lowest || max > spec.highest) return `Keep it within ${show(spec.lowest)} … ${show(spec.highest)}${spec.unit}.`;
  if (min > max) return 'The lowest value is above the highest.';
  if (max - min < spec.step) return `Leave room for fresh numbers: at least ${show(spec.step)}${spec.unit} between the ends.`;
  return null;
}

/** The default choice for a template: its ranges as the editor starts them. */
export function defaultChoice(id: TemplateId, rounds = 3): TaskChoice {
  const template = templateById(id)!;
  return {
    template: id,
    ranges: Object.fromEntries(template.ranges.map((r) => [r.id, [r.min, r.max] as const])),
    variant: template.variant?.choices[0]!.value ?? '',
    rounds,
  };
}

/** The task of the lesson format for a choice (ranges already checked). */
export function buildTask(choice: TaskChoice, order: EulerOrder): DocTask {
  const template = templateById(choice.template)!;
  const range = (id: string): Draw => {
    const spec = template.ranges.find((r) => r.id === id)!;
    const [min, max] = choice.ranges[id] ?? [spec.min, spec.max];
    return { draw: drawExpression(min, max, spec.step), min, max };
  };
  return {
    prompt: template.prompt,
    withhold: template.withhold,
    rounds: Math.min(MAX_ROUNDS, Math.max(MIN_ROUNDS, Math.round(choice.rounds))),
    template: template.template(range, choice.variant, order),
  };
}
