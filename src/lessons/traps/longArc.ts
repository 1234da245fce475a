// The long arc, once: q₀(q₀⁻¹q₁)^u with q₀·q₁ < 0 and no sign flip. q₀⁻¹q₁ then has w < 0, its
// arc φ (cos φ = q₀·q₁) is more than 90°, and the body turns 2uφ by u, past 180° in all: the
// long way round. With −q₁ (the "shortest" path) it would have turned 2u(180° − φ).
import { dot, fromAxisAngle, negate, vec3, type Quat } from '../../math';
import { deg, directArcScene, length, num, numberField, quatText, rad, scale } from '../format';
import { distinctMistakes } from '../judge';
import type { Random } from '../random';
import { p, type Challenge } from '../types';

const AXES = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 1, 0), vec3(0, 1, 1), vec3(1, 0, -1)] as const;
const FRACTIONS = [0.2, 0.25, 0.3, 0.4, 0.6, 0.7, 0.75, 0.8] as const;

/** Degrees turned by u along q₀(q₀⁻¹q₁)^u as written, and along the shortest path (with −q₁ when q₀·q₁ < 0). */
export function turnedBy(q0: Quat, q1: Quat, u: number): { direct: number; shortest: number } {
  const phi = Math.acos(Math.max(-1, Math.min(1, dot(q0, q1))));
  return { direct: 2 * u * deg(phi), shortest: 2 * u * deg(Math.min(phi, Math.PI - phi)) };
}

export function longArcChallenge(random: Random): Challenge {
  let q0: Quat, q1: Quat, phi: number;
  // Clearly the long way: φ well past 90°, and not so close to 180° that the two ways look alike.
  do {
    const a = random.pick(AXES);
    const b = random.pick(AXES);
    q0 = fromAxisAngle(scale(a, 1 / length(a)), rad(random.int(1, 9) * 10));
    q1 = fromAxisAngle(scale(b, 1 / length(b)), rad(random.int(3, 15) * 10));
    if (dot(q0, q1) > 0) q1 = negate(q1);
    phi = deg(Math.acos(Math.max(-1, Math.min(1, dot(q0, q1)))));
  } while (phi < 105 || phi > 165);
  const u = random.pick(FRACTIONS);
  const { direct, shortest } = turnedBy(q0, q1, u);
  const fields = [numberField('direct', 'Turned by u, as written', 1, '°'), numberField('shortest', 'Turned by u, shortest', 1, '°')];
  const solutions = [{ direct, shortest }];
  const mistakes = distinctMistakes(fields, solutions, [
    { answer: { direct: shortest, shortest }, feedback: 'Your first number is the short way. As written, with q₀·q₁ < 0, q₀⁻¹q₁ has w < 0, and its power walks the long arc.' },
    { answer: { direct: shortest, shortest: direct }, feedback: 'The two are swapped: the formula as written takes the long arc here, and −q₁ the short one.' },
    { answer: { direct: u * phi, shortest: u * (180 - phi) }, feedback: 'Those are arcs on S³. The body turns twice the arc, because a quaternion holds the half angle.' },
    { answer: { direct: 360 - direct, shortest }, feedback: 'The shortest figure is right; your first one is the angle back to q₀ from where the body is, not how far it has turned along the way.' },
  ]);
  return {
    question: [
      p(`q₀ = ${quatText(q0, 4)} and q₁ = ${quatText(q1, 4)} (w, x, y, z). SLERP as the lecture writes it, q₀(q₀⁻¹q₁)^u with q^u = exp(u log q), without flipping q₁. Through what angle has the body turned along the way by u = ${u}? And how far would it have turned by then on the shortest path, with −q₁?`),
    ],
    fields,
    solutions,
    mistakes,
    explanation: 'q₀⁻¹q₁ = [cos φ, n sin φ] with cos φ = q₀·q₁ < 0, so φ > 90°; its power u is [cos uφ, n sin uφ], a fraction u of that arc, and the body turns twice the arc: 2uφ, the long way. With −q₁ the arc is 180° − φ. The keys now hold q₀ and q₁ on the direct path, the playhead at u.',
    hints: [
      'Everything follows from one number, the arc φ between the keys on S³: cos φ = q₀·q₁, with its sign. Is it more or less than 90°?',
      'q₀⁻¹q₁ = [cos φ, n sin φ] (its w is q₀·q₁), and q^u = exp(u log q) = [cos uφ, n sin uφ]: by u the quaternion has gone uφ along the arc.',
      'The body turns twice what its quaternion does. −q₁ is as far from q₀ on S³ as 180° − φ.',
    ],
    working: [
      p(`cos φ = q₀·q₁ = ${num(dot(q0, q1), 4)}, so φ = ${num(phi, 2)}°, more than 90°: the formula as written goes the long way.`),
      p(`By u = ${u} the quaternion has gone uφ = ${num(u * phi, 2)}° along its arc, so the body has turned 2uφ = ${num(direct, 2)}°. With −q₁ the arc is 180° − φ = ${num(180 - phi, 2)}°, and the body would have turned ${num(shortest, 2)}°.`),
    ],
    reveal: directArcScene(q0, q1, u),
    withhold: ['quaternion', 'interpolation', 'path-measures'],
  };
}
