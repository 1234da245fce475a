// The headline comparison, predicted before it is played: two keys in intrinsic XYZ with the
// same middle angle b, tweened in Euler angles and by SLERP. With b fixed the Euler path turns
// at a constant rate, |ω|² = ȧ² + ċ² + 2ȧċ sin b (the outer x axis and the inner z axis meet at
// 90° − b), so it turns √(Δa² + Δc² + 2ΔaΔc sin b) in all; the geodesic turns the angle of
// q₀⁻¹q₁, which slide 23's product rule gives: cos θ/2 = cos Δa/2 cos Δc/2 − sin Δa/2 sin Δc/2 sin b.
// The plots' path lengths are the reveal, held while the question is open.
import type { SceneInput } from '../../model/sceneInput';
import { deg, num, numberField, rad } from '../format';
import { distinctMistakes } from '../judge';
import type { Random } from '../random';
import { p, type Challenge } from '../types';

/** Degrees the linear Euler tween turns, intrinsic XYZ, a and c changing by Δa and Δc at fixed b. */
export function eulerTurn(da: number, dc: number, b: number): number {
  return Math.sqrt(Math.max(0, da * da + dc * dc + 2 * da * dc * Math.sin(rad(b))));
}

/** Degrees the geodesic (SLERP, shortest) turns between the same two keys. */
export function geodesicTurn(da: number, dc: number, b: number): number {
  const half = Math.cos(rad(da / 2)) * Math.cos(rad(dc / 2)) - Math.sin(rad(da / 2)) * Math.sin(rad(dc / 2)) * Math.sin(rad(b));
  return 2 * deg(Math.acos(Math.min(1, Math.abs(half))));
}

const STEPS = [40, 50, 60, 70, 80, 90, 100, 110, 120] as const;
const MIDDLES = [-60, -45, -30, 30, 45, 60] as const;

export function headlineChallenge(random: Random): Challenge {
  let a0: number, c0: number, b: number, da: number, dc: number, euler: number, geodesic: number;
  // A detour worth predicting: the Euler path at least 5° longer than the geodesic.
  do {
    a0 = random.int(-4, 4) * 10;
    c0 = random.int(-4, 4) * 10;
    b = random.pick(MIDDLES);
    da = random.sign() * random.pick(STEPS);
    dc = random.sign() * random.pick(STEPS);
    euler = eulerTurn(da, dc, b);
    geodesic = geodesicTurn(da, dc, b);
  } while (euler - geodesic < 5 || geodesic < 20 || (a0 === 0 && c0 === 0));
  const k1: [number, number, number] = [a0, b, c0];
  const k2: [number, number, number] = [a0 + da, b, c0 + dc];
  const fields = [numberField('euler', 'Euler path turns', 1, '°'), numberField('slerp', 'SLERP turns', 1, '°')];
  const solutions = [{ euler, slerp: geodesic }];
  const mistakes = distinctMistakes(fields, solutions, [
    { answer: { euler: Math.abs(da) + Math.abs(dc), slerp: geodesic }, feedback: 'That Euler path turns the rings one after the other. They turn at once, and their turns add as vectors, not as numbers.' },
    { answer: { euler: Math.hypot(da, dc), slerp: geodesic }, feedback: 'That treats the two changing rings\' axes as perpendicular. With b fixed they meet at 90° − b, which adds the term 2ΔaΔc sin b.' },
    { answer: { euler, slerp: euler }, feedback: 'The Euler figure is right, but SLERP takes the geodesic, the single turn q₀⁻¹q₁, which is shorter than the detour.' },
    { answer: { euler, slerp: Math.abs(da + dc) }, feedback: 'The Euler figure is right, but turn angles add only about one common axis. Find the single turn q₀⁻¹q₁ with the product rule.' },
    { answer: { euler, slerp: Math.hypot(da, dc) }, feedback: 'The Euler figure is right, but angles about different axes do not add like the sides of a right triangle. Find q₀⁻¹q₁ with the product rule.' },
  ]);
  const keys = (time: number): SceneInput => ({
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [{ time: 0, euler: k1 }, { time: 2, euler: k2 }],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time,
  });
  return {
    question: [
      p(`Before you play it: key 1 is intrinsic XYZ (a, b, c) = (${k1.map((x) => `${num(x)}°`).join(', ')}) and key 2, two seconds later, is (${k2.map((x) => `${num(x)}°`).join(', ')}): b stays at ${num(b)}°. How far does the body turn in all along the Euler-angle tween, and how far along SLERP's geodesic?`),
    ],
    fields,
    solutions,
    mistakes,
    explanation: `With b fixed the Euler tween turns at a constant rate, √(Δa² + Δc² + 2ΔaΔc sin b) in all; SLERP turns the angle of the single turn q₀⁻¹q₁, from cos θ/2 = cos Δa/2 cos Δc/2 − sin Δa/2 sin Δc/2 sin b. The difference is the detour. Play it now: the plots show both path lengths.`,
    hints: [
      'Both turn about moving axes, so find each as one number: the Euler path as a rate times the time, the geodesic as the angle of the one turn from key 1 to key 2.',
      'Euler, with b fixed: the body turns about x at ȧ and about the rings\' z at ċ, and these two axes meet at 90° − b, so |ω|² = ȧ² + ċ² + 2ȧċ sin b, constant all the way.',
      'Geodesic: q₀⁻¹q₁ is a turn by Δa about one axis and Δc about another at the same 90° − b; by the product rule its scalar part is cos Δa/2 cos Δc/2 − sin Δa/2 sin Δc/2 sin b = cos θ/2.',
    ],
    working: [
      p(`Δa = ${num(da)}°, Δc = ${num(dc)}°, sin b = ${num(Math.sin(rad(b)), 4)}. Euler: √(${num(da * da)} + ${num(dc * dc)} + 2 · ${num(da)} · ${num(dc)} · ${num(Math.sin(rad(b)), 4)}) = ${num(euler, 1)}°.`),
      p(`SLERP: cos θ/2 = ${num(Math.cos(rad(da / 2)), 4)} · ${num(Math.cos(rad(dc / 2)), 4)} − ${num(Math.sin(rad(da / 2)), 4)} · ${num(Math.sin(rad(dc / 2)), 4)} · ${num(Math.sin(rad(b)), 4)}, so θ = ${num(geodesic, 1)}°: the Euler path is ${num(euler - geodesic, 1)}° longer.`),
    ],
    situation: keys(0),
    reveal: keys(1),
    withhold: ['interpolation', 'path-measures', 'quaternion'],
  };
}

