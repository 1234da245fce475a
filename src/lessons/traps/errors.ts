// The lecture's slips as "find the error" questions, each with fresh numbers: slide 21's sign
// (q̄ v q written with +(n × v) sin θ), slide 23's θ and −θ line, its invariance proof's sign,
// its angle sum (n₁ ≠ n₂) and its dropped n₁ × n₂ term, and slide 26's x from M₂₂ − M₃₃.
// Every value is computed here from src/math, not from the lessons' own helpers.
import { conjugate, fromAxisAngle, multiply, normalize, rotate, toMatrix, vec3, type Mat3, type Quat, type Vec3 } from '../../math';
import { texNum, texQuat, texVec } from '../../text/format';
import { AXIS_LETTERS, cross, deg, dot3, length, num, rad, scale, vecText } from '../format';
import type { Random } from '../random';
import { p, type Challenge } from '../types';
import { arrange, findErrorChallenge, fixField } from './findError';

const UNIT = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)] as const;
const plain = (q: Quat) => ({ w: q.w, x: q.x, y: q.y, z: q.z });
const keyReveal = (...qs: Quat[]) => ({
  keyframes: [{ time: 0, euler: [0, 0, 0] as [number, number, number] }, ...qs.map((q, i) => ({ time: qs.length === 1 ? 2 : i + 1, q: plain(q) }))],
  time: 2,
});
const component = (v: Vec3, i: number) => [v.x, v.y, v.z][i]!;

/** Slide 21: q̄ v q expanded with +(n × v) sin θ, which is q v q̄'s expansion. */
export function sandwichSignError(random: Random): Challenge {
  const axis = random.int(0, 2);
  const n = UNIT[axis]!;
  const theta = random.pick([60, 90, 120, 150]);
  const q = fromAxisAngle(n, rad(theta));
  let v: Vec3;
  let c: number;
  do {
    v = vec3(random.int(-2, 2), random.int(-2, 2), random.int(-2, 2));
    const turn = scale(cross(n, v), Math.sin(rad(theta)));
    const candidates = [0, 1, 2].filter((i) => Math.abs(component(turn, i)) > 0.3);
    c = candidates.length > 0 ? random.pick(candidates) : -1;
  } while (c < 0);
  const active = rotate(q, v);
  const lecture = rotate(conjugate(q), v);
  const letter = AXIS_LETTERS[c]!;
  const { lines, wrong, carried } = arrange(
    random,
    [`$q = [\\cos\\tfrac{\\theta}{2},\\ n\\sin\\tfrac{\\theta}{2}] = ${texQuat(q, 4)}$ and $\\bar q = ${texQuat(conjugate(q), 4)}$`],
    [
      `$n\\cdot v = ${num(dot3(n, v))}$ and $n\\times v = ${texVec(cross(n, v), 0)}$`,
      `$q\\,v\\,\\bar q = v\\cos\\theta + n\\,(n\\cdot v)(1-\\cos\\theta) + (n\\times v)\\sin\\theta$, the Rodrigues formula`,
    ],
    `$\\bar q\\,v\\,q = v\\cos\\theta + n\\,(n\\cdot v)(1-\\cos\\theta) + (n\\times v)\\sin\\theta$`,
    [`so $\\bar q\\,v\\,q = ${texVec(active, 3)}$`],
  );
  return findErrorChallenge({
    intro: `Where does the lecture's sandwich q̄ v q send v = ${vecText(v)}, for a turn of θ = ${theta}° about n = ${AXIS_LETTERS[axis]} = ${vecText(n)}? A derivation:`,
    lines,
    wrong,
    carried,
    ask: `And what should the ${letter} component of q̄ v q be?`,
    fix: fixField(`Corrected ${letter} of q̄ v q`, 0.01),
    values: [component(lecture, c)],
    slips: [
      { value: component(active, c), feedback: 'That is the component the false line gives, and it is q v q̄\'s: the turn by +θ. Swapping q and q̄ turns the other way.' },
      { value: component(v, c), feedback: 'That is v\'s own component: only the part of v along the axis stays put, and this component has a part across it that turns.' },
    ],
    why: 'q̄ is the turn by −θ, so q̄ v q is the Rodrigues formula with −θ: v cos θ + n (n·v)(1 − cos θ) − (n × v) sin θ. The line with +(n × v) sin θ (slide 21\'s last line) is the expansion of q v q̄. Key 2 now holds q.',
    hints: [
      'Test each line against the ones before it. If two lines give q v q̄ and q̄ v q the same right-hand side, the two sandwiches would be equal for every v: are they?',
      'q̄ = [cos θ/2, −n sin θ/2] is the turn by −θ about n. Put −θ into the Rodrigues formula: cos is even, sin is odd.',
      'To be sure, multiply it out with the product rule: q̄ · [0, v] first, then times q. The scalar part must come out 0.',
    ],
    working: [
      p(`q̄ is the turn by −θ = −${theta}° about n, so q̄ v q = v cos θ + n (n·v)(1 − cos θ) − (n × v) sin θ, with a minus on the last term. Line ${wrong + 1} has a plus: it is the expansion of q v q̄ = ${vecText(active, 3)}.`),
      p(`With n·v = ${num(dot3(n, v))} and n × v = ${vecText(cross(n, v), 0)}: q̄ v q = ${vecText(lecture, 3)}, so its ${letter} component is ${num(component(lecture, c), 3)}.`),
    ],
    reveal: keyReveal(q),
  });
}

/** Slide 23: "[cos θ/2, −n sin θ/2] = [cos θ/2, n sin θ/2]", which equates q̄ with q. */
export function minusThetaError(random: Random): Challenge {
  const axis = random.int(0, 2);
  const n = scale(UNIT[axis]!, random.sign());
  const theta = random.pick([60, 90, 120, 150, 240]);
  const q = fromAxisAngle(n, rad(theta));
  const { lines, wrong } = arrange(
    random,
    [`$q(\\theta, n) = [\\cos\\tfrac{\\theta}{2},\\ n\\sin\\tfrac{\\theta}{2}] = ${texQuat(q, 4)}$`],
    [
      `$\\bar q = [\\cos\\tfrac{\\theta}{2},\\ -n\\sin\\tfrac{\\theta}{2}] = ${texQuat(conjugate(q), 4)}$`,
      `$q(-\\theta, -n) = [\\cos(-\\tfrac{\\theta}{2}),\\ -n\\sin(-\\tfrac{\\theta}{2})] = ${texQuat(q, 4)}$`,
    ],
    `$[\\cos\\tfrac{\\theta}{2},\\ -n\\sin\\tfrac{\\theta}{2}] = [\\cos\\tfrac{\\theta}{2},\\ n\\sin\\tfrac{\\theta}{2}]$, so $(\\theta, n)$ and $(-\\theta, -n)$ are the same turn`,
  );
  return findErrorChallenge({
    intro: `Slide 23 argues that a turn by θ about n and a turn by −θ about −n are the same. Here θ = ${theta}° and n = ${vecText(n)}:`,
    lines,
    wrong,
    ask: 'The left side of the false line is the quaternion of a turn about n (as given): by what angle?',
    fix: fixField('Left side turns about n by', 0.5, '°', 360),
    values: [-theta],
    slips: [
      { value: theta, feedback: 'That is the right side\'s angle. The two sides have opposite vector parts, so they are not the same quaternion and not the same turn.' },
      { value: -theta / 2, feedback: 'That is the half angle the quaternion holds. The turn it describes is twice that.' },
      { value: theta / 2, feedback: 'That is the half angle the quaternion holds, with the wrong sign as well.' },
    ],
    why: '[cos θ/2, −n sin θ/2] is q̄, the turn by −θ about n: the inverse, not q. The true statement puts both signs in: (−θ, −n) gives [cos(−θ/2), −n sin(−θ/2)] = q itself. Key 2 now holds q.',
    hints: [
      'Compare the two sides of each line component by component, with the numbers of line 1.',
      '[cos θ/2, −n sin θ/2] is the conjugate q̄. Write it as [cos(φ/2), n sin(φ/2)] for the same n, and read off φ.',
      'cos is even and sin is odd: cos(−φ/2) = cos(φ/2) and sin(−φ/2) = −sin(φ/2).',
    ],
    working: [
      p(`The left side of line ${wrong + 1} has the vector part −n sin θ/2, the right side +n sin θ/2, and sin ${theta / 2}° is not 0: they differ, so the line is false.`),
      p(`The left side is [cos(−θ/2), n sin(−θ/2)]: the turn by −θ = −${theta}° about n, the inverse of q. The true statement is q(−θ, −n) = q.`),
    ],
    reveal: keyReveal(q),
  });
}

const INVARIANT_VECTORS = [vec3(1, 2, 2), vec3(2, -1, 2), vec3(2, 2, -1), vec3(0, 3, 4), vec3(-1, 2, 2), vec3(1, 1, 1)] as const;

/** Slide 23's proof that v is invariant under turns about itself: [s, −c v][0, v] = [c v·v, s v], not [−c v·v, s v]. */
export function invarianceSignError(random: Random): Challenge {
  const v = random.pick(INVARIANT_VECTORS);
  const theta = random.pick([60, 90, 120]);
  const vv = dot3(v, v);
  const s = Math.cos(rad(theta / 2));
  const c = Math.sin(rad(theta / 2)) / Math.sqrt(vv);
  const q = fromAxisAngle(scale(v, 1 / length(v)), rad(theta));
  const { lines, wrong } = arrange(
    random,
    [`$q = [s,\\ c\\,v]$ with $s = ${texNum(s, 4)}$ and $c = ${texNum(c, 4)}$, so that $s^2 + c^2\\,(v\\cdot v) = 1$`],
    [`$v\\cdot v = ${vv}$`, `$\\bar q = [s,\\ -c\\,v]$`],
    `$\\bar q\\,[0, v] = [s,\\ -c\\,v]\\,[0, v] = [-c\\,(v\\cdot v),\\ s\\,v]$`,
    [`$[c\\,(v\\cdot v),\\ s\\,v]\\,[s,\\ c\\,v] = [0,\\ (s^2 + c^2\\,v\\cdot v)\\,v] = [0, v]$, so $\\bar q\\,v\\,q = v$`],
  );
  return findErrorChallenge({
    intro: `Slide 23 proves that a turn about v leaves v where it is. Here v = ${vecText(v)} and the turn is θ = ${theta}° about it:`,
    lines,
    wrong,
    ask: 'And what is the scalar part of q̄ [0, v]?',
    fix: fixField('Scalar part of q̄ [0, v]', 0.01),
    values: [c * vv],
    slips: [
      { value: -c * vv, feedback: 'That is the scalar part the false line writes. The product rule\'s scalar part is s₁s₂ − v₁·v₂, and here v₁ = −c v.' },
      { value: 0, feedback: 'q̄ [0, v] is not a pure quaternion: only the whole sandwich q̄ v q is.' },
    ],
    why: 'The product rule gives [s₁s₂ − v₁·v₂, …]; with [s, −c v] times [0, v] the scalar part is −(−c v)·v = +c (v·v). Only with the plus sign does the last step come out as [0, v]. Key 2 now holds the turn about v.',
    hints: [
      'Check each product with the product rule, [s₁, v₁][s₂, v₂] = [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁ × v₂], one part at a time.',
      'In q̄ [0, v], s₁ = s, v₁ = −c v, s₂ = 0 and v₂ = v. Mind the two minus signs in the scalar part.',
      'The line after the false one uses a scalar part with the other sign: that is the sign the proof needs.',
    ],
    working: [
      p(`[s, −c v] [0, v] = [s·0 − (−c v)·v, s v + 0 + (−c v) × v] = [c (v·v), s v], since v × v = 0. Line ${wrong + 1} writes −c (v·v).`),
      p(`With c = ${num(c, 4)} and v·v = ${vv}, the scalar part is ${num(c * vv, 4)}.`),
    ],
    reveal: keyReveal(q),
  });
}

interface Pair {
  readonly a: number;
  readonly b: number;
  readonly t1: number;
  readonly t2: number;
  readonly q1: Quat;
  readonly q2: Quat;
  readonly product: Quat;
}

function pair(random: Random, angles: readonly number[]): Pair {
  const a = random.int(0, 2);
  const b = (a + random.int(1, 2)) % 3;
  const t1 = random.pick(angles);
  const t2 = random.pick(angles);
  const q1 = fromAxisAngle(UNIT[a]!, rad(t1));
  const q2 = fromAxisAngle(UNIT[b]!, rad(t2));
  return { a, b, t1, t2, q1, q2, product: multiply(q1, q2) };
}

const pairLine = (t: Pair) =>
  `$q_1 = [\\cos\\tfrac{\\theta_1}{2},\\ n_1\\sin\\tfrac{\\theta_1}{2}] = ${texQuat(t.q1, 4)}$ with $\\theta_1 = ${t.t1}°$, $n_1 = ${AXIS_LETTERS[t.a]}$, and $q_2 = ${texQuat(t.q2, 4)}$ with $\\theta_2 = ${t.t2}°$, $n_2 = ${AXIS_LETTERS[t.b]}$`;
const scalarLine = (t: Pair) =>
  `the scalar part of $q_1 q_2$ is $\\cos\\tfrac{\\theta_1}{2}\\cos\\tfrac{\\theta_2}{2} - \\sin\\tfrac{\\theta_1}{2}\\sin\\tfrac{\\theta_2}{2}\\,(n_1\\cdot n_2) = ${texNum(t.product.w, 4)}$`;
const crossLine = (t: Pair) => `$n_1\\cdot n_2 = 0$ and $n_1\\times n_2 = ${texVec(cross(UNIT[t.a]!, UNIT[t.b]!), 0)}$`;

/** Slide 23's angle sum: q₁q₂ is one turn by θ₁ + θ₂ only about a common axis. */
export function angleSumError(random: Random): Challenge {
  let t: Pair;
  let angle: number;
  do {
    t = pair(random, [60, 90, 120]);
    angle = 2 * deg(Math.acos(Math.max(-1, Math.min(1, t.product.w))));
  } while (Math.abs(angle - (t.t1 + t.t2)) < 5);
  const { lines, wrong } = arrange(
    random,
    [pairLine(t)],
    [crossLine(t), scalarLine(t), `the vector part is $n_1\\sin\\tfrac{\\theta_1}{2}\\cos\\tfrac{\\theta_2}{2} + n_2\\cos\\tfrac{\\theta_1}{2}\\sin\\tfrac{\\theta_2}{2} + (n_1\\times n_2)\\sin\\tfrac{\\theta_1}{2}\\sin\\tfrac{\\theta_2}{2}$`],
    `so $q_1 q_2 = [\\cos\\tfrac{\\theta_1+\\theta_2}{2},\\ n\\sin\\tfrac{\\theta_1+\\theta_2}{2}]$: one turn by $\\theta_1 + \\theta_2 = ${t.t1 + t.t2}°$`,
  );
  return findErrorChallenge({
    intro: 'Slide 23 claims that two turns in a row are one turn by the sum of their angles. A derivation with two turns about different axes:',
    lines,
    wrong,
    ask: 'By what angle does the single turn q₁q₂ really turn?',
    fix: fixField('Angle of q₁q₂', 0.5, '°', 360),
    values: [angle, -angle],
    slips: [
      { value: t.t1 + t.t2, feedback: 'That is the sum the false line claims. Angles add only for two turns about one common axis; here n₁ ≠ n₂.' },
      { value: deg(Math.acos(Math.max(-1, Math.min(1, t.product.w)))), feedback: 'That is the half angle: the scalar part is cos θ/2, so the turn is twice the angle whose cosine it is.' },
    ],
    why: 'With n₁ ≠ n₂ the scalar part is cos θ₁/2 cos θ₂/2 − sin θ₁/2 sin θ₂/2 (n₁·n₂), not cos((θ₁ + θ₂)/2) unless n₁ = n₂, and the vector part keeps its n₁ × n₂ term: one turn about a third axis, by an angle read from w = cos θ/2. Key 2 and 3 now hold q₁ and q₁q₂.',
    hints: [
      'Which lines use n₁ = n₂? Slide 23\'s sum needs the two axes to be the same; here they are not.',
      'The angle of any unit quaternion is read from its scalar part: w = cos θ/2. Find w of q₁q₂ with the product rule.',
      'The product rule\'s scalar part is cos θ₁/2 cos θ₂/2 − sin θ₁/2 sin θ₂/2 (n₁·n₂), and here n₁·n₂ = 0.',
    ],
    working: [
      p(`Line ${wrong + 1} writes the product as a turn about one n by θ₁ + θ₂; that needs n₁ = n₂, and here n₁ = ${AXIS_LETTERS[t.a]}, n₂ = ${AXIS_LETTERS[t.b]}.`),
      p(`The scalar part is cos ${num(t.t1 / 2)}° cos ${num(t.t2 / 2)}° − 0 = ${num(t.product.w, 4)}, so θ = 2 arccos ${num(t.product.w, 4)} = ${num(angle, 1)}°, not ${t.t1 + t.t2}°.`),
    ],
    reveal: keyReveal(t.q1, t.product),
  });
}

/** Slide 23's proof writes the vector part of q₁q₂ without its n₁ × n₂ term. */
export function droppedCrossError(random: Random): Challenge {
  const t = pair(random, [60, 90, 120, -60, -90]);
  const third = 3 - t.a - t.b;
  const n1 = UNIT[t.a]!;
  const n2 = UNIT[t.b]!;
  const s1 = Math.sin(rad(t.t1 / 2));
  const c1 = Math.cos(rad(t.t1 / 2));
  const s2 = Math.sin(rad(t.t2 / 2));
  const c2 = Math.cos(rad(t.t2 / 2));
  const dropped = vec3(...([0, 1, 2].map((i) => component(n1, i) * s1 * c2 + component(n2, i) * c1 * s2) as [number, number, number]));
  const right = component(vec3(t.product.x, t.product.y, t.product.z), third);
  const letter = AXIS_LETTERS[third]!;
  const { lines, wrong, carried } = arrange(
    random,
    [pairLine(t)],
    [scalarLine(t), crossLine(t)],
    `the vector part of $q_1 q_2$ is $n_1\\sin\\tfrac{\\theta_1}{2}\\cos\\tfrac{\\theta_2}{2} + n_2\\cos\\tfrac{\\theta_1}{2}\\sin\\tfrac{\\theta_2}{2} = ${texVec(dropped, 4)}$`,
    [`so $q_1 q_2 = ${texQuat({ w: t.product.w, x: dropped.x, y: dropped.y, z: dropped.z }, 4)}$`],
  );
  return findErrorChallenge({
    intro: 'Slide 23 multiplies two unit quaternions [cos θ₁/2, n₁ sin θ₁/2] [cos θ₂/2, n₂ sin θ₂/2]. A derivation with two turns about different axes:',
    lines,
    wrong,
    carried,
    ask: `What should the ${letter} component of q₁q₂ be?`,
    fix: fixField(`Corrected ${letter} of q₁q₂`, 0.01),
    values: [right],
    slips: [
      { value: 0, feedback: 'That is the false line\'s value: the product rule has a third term, (n₁ × n₂) sin θ₁/2 sin θ₂/2, and it points along this axis.' },
      { value: -right, feedback: 'The right size with the wrong sign: the term is n₁ × n₂, in that order, not n₂ × n₁.' },
    ],
    why: 'The product rule\'s vector part is s₁v₂ + s₂v₁ + v₁ × v₂: with v₁ = n₁ sin θ₁/2 and v₂ = n₂ sin θ₂/2 the cross term (n₁ × n₂) sin θ₁/2 sin θ₂/2 is there whenever n₁ ≠ ±n₂. Without it the product is not even of length 1. Keys 2 and 3 now hold q₁ and q₁q₂.',
    hints: [
      'A product of two unit quaternions has length 1. Check the length of the quaternion the lines end with.',
      'The product rule: [s₁, v₁][s₂, v₂] = [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁ × v₂]. Which of its terms is missing?',
      `n₁ × n₂ points along ${letter}: the missing term is the only one with a component there.`,
    ],
    working: [
      p(`Line ${wrong + 1} drops v₁ × v₂ = (n₁ × n₂) sin θ₁/2 sin θ₂/2 from the product rule; n₁ × n₂ = ${vecText(cross(n1, n2), 0)}.`),
      p(`So the ${letter} component is ${num(component(cross(n1, n2), third), 0)} · sin ${num(t.t1 / 2)}° · sin ${num(t.t2 / 2)}° = ${num(right, 4)}.`),
    ],
    reveal: keyReveal(t.q1, t.product),
  });
}

const MATRIX_AXES = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 1, 0), vec3(0, 1, -1), vec3(1, 0, 1), vec3(1, 1, 1), vec3(-1, 1, 0)];

/** Slide 26: x from (M₂₂ − M₃₃)/4w; the difference that equals 4wx is M₃₂ − M₂₃. */
export function matrixSlipError(random: Random): Challenge {
  let m: Mat3;
  let w: number, x: number, slip: number;
  do {
    const raw = random.pick(MATRIX_AXES);
    const exact = fromAxisAngle(scale(raw, 1 / length(raw)), rad(random.pick([60, 90, 120, 135, -60, -90])));
    m = toMatrix(exact).map((value) => Math.round(value * 1000) / 1000 + 0) as unknown as Mat3;
    w = Math.sqrt(1 + m[0] + m[4] + m[8]) / 2;
    x = (m[7] - m[5]) / (4 * w);
    slip = (m[4] - m[8]) / (4 * w);
  } while (Math.abs(x - slip) < 0.1 || Math.abs(x) < 0.05);
  const y = (m[2] - m[6]) / (4 * w);
  const z = (m[3] - m[1]) / (4 * w);
  const rows = {
    x: `$4wx = M_{22} - M_{33}$, so $x = ${texNum(slip, 4)}$`,
    y: `$4wy = M_{13} - M_{31}$, so $y = ${texNum(y, 4)}$`,
    z: `$4wz = M_{21} - M_{12}$, so $z = ${texNum(z, 4)}$`,
  };
  const order = random.shuffle(['x', 'y', 'z'] as const);
  const lines = [`$4w^2 = 1 + M_{11} + M_{22} + M_{33} = ${texNum(4 * w * w, 4)}$, so $w = ${texNum(w, 4)}$`, ...order.map((k) => rows[k]), `so $q = ${texQuat({ w, x: slip, y, z }, 4)}$`];
  const wrong = 1 + order.indexOf('x');
  const texM = `\\begin{pmatrix} ${[0, 1, 2].map((r) => [0, 1, 2].map((c) => texNum(m[3 * r + c]!, 3)).join(' & ')).join(' \\\\ ')} \\end{pmatrix}`;
  return findErrorChallenge({
      intro: `Slide 26 reads a quaternion off a rotation matrix (column vectors, v′ = M v), M = $${texM}$:`,
      lines,
      wrong,
      carried: [4],
      ask: 'And what should x be?',
      fix: fixField('Corrected x', 0.01),
      values: [x],
      slips: [
        { value: slip, feedback: 'That is the false line\'s x, from the diagonal difference M₂₂ − M₃₃, which says nothing about the axis. 4wx is the difference across the diagonal.' },
        { value: -x, feedback: 'The right size with the sign of the transpose: 4wx = M₃₂ − M₂₃, row 3 minus row 2, not the other way.' },
      ],
      why: 'Writing out M from q (slide 25), M₃₂ − M₂₃ = (2yz + 2wx) − (2yz − 2wx) = 4wx, just as M₁₃ − M₃₁ = 4wy and M₂₁ − M₁₂ = 4wz. Slide 26\'s M₂₂ − M₃₃ is a slip. Key 2 now holds q.',
      hints: [
        'Check each line against the matrix of slide 25: which entries of M contain wx, wy or wz?',
        'The off-diagonal pairs differ by four times one product: M₃₂ − M₂₃ = (2yz + 2wx) − (2yz − 2wx). Which line uses a diagonal difference instead?',
        'A check: your q must be of length 1, and the false line\'s q is not.',
      ],
      working: [
        p(`From slide 25, M₃₂ = 2yz + 2wx and M₂₃ = 2yz − 2wx, so 4wx = M₃₂ − M₂₃; line ${wrong + 1} uses M₂₂ − M₃₃ instead.`),
        p(`x = (M₃₂ − M₂₃)/4w = (${num(m[7], 3)} − ${m[5] < 0 ? `(${num(m[5], 3)})` : num(m[5], 3)})/${num(4 * w, 4)} = ${num(x, 4)}.`),
      ],
      reveal: keyReveal(normalize({ w, x, y, z })),
  });
}

/** quaternion-rotation's find-the-error questions: slide 21's sign, slide 23's θ/−θ line and its invariance proof. */
export const rotationErrors = (random: Random): Challenge => random.pick([sandwichSignError, minusThetaError, invarianceSignError])(random);
/** composition's: slide 23's angle sum, and its dropped n₁ × n₂ term. */
export const compositionErrors = (random: Random): Challenge => random.pick([angleSumError, droppedCrossError])(random);
