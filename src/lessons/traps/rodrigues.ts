// Slide 17's Rodrigues formula through its split: v∥ = (n·v) n stays, v⊥ = v − v∥ turns by θ in
// the plane across n, R(v) = v∥ + v⊥ cos θ + (n × v) sin θ. The question gives an axis (not
// always of length 1), an angle and a vector, and asks for v∥ and R(v).
import { fromAxisAngle, vec3, type Vec3 } from '../../math';
import { add, cross, dot3, length, num, rad, scale, sub, vecText, vectorAnswer, vectorFields } from '../format';
import { distinctMistakes } from '../judge';
import type { Random } from '../random';
import { p, type Challenge } from '../types';

const DIRECTIONS = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 1, 0), vec3(0, 1, 1), vec3(1, 0, 1), vec3(1, -1, 0), vec3(0, 1, -1)] as const;
const ANGLES = [60, 90, 120, 150, -60, -90] as const;

/** v∥, v⊥ and R(v) by the split, for a unit n. */
export function rodriguesSplit(n: Vec3, radians: number, v: Vec3): { parallel: Vec3; perpendicular: Vec3; rotated: Vec3 } {
  const parallel = scale(n, dot3(n, v));
  const perpendicular = sub(v, parallel);
  const rotated = add(parallel, scale(perpendicular, Math.cos(radians)), scale(cross(n, v), Math.sin(radians)));
  return { parallel, perpendicular, rotated };
}

export function rodriguesChallenge(random: Random): Challenge {
  let d: Vec3, n: Vec3, theta: number, v: Vec3;
  // Both parts of v matter: some of it along the axis, some across.
  do {
    d = random.pick(DIRECTIONS);
    n = scale(d, 1 / length(d));
    theta = random.pick(ANGLES);
    v = vec3(random.int(-2, 2), random.int(-2, 2), random.int(-2, 2));
  } while (Math.abs(dot3(n, v)) < 0.5 || length(sub(v, scale(n, dot3(n, v)))) < 0.7);
  const { parallel, perpendicular, rotated } = rodriguesSplit(n, rad(theta), v);
  const both = (par: Vec3, rot: Vec3) => ({ ...vectorAnswer('p', par), ...vectorAnswer('r', rot) });
  const fields = [...vectorFields('p', 'v∥', 0.01), ...vectorFields('r', 'R(v)', 0.01)];
  const solutions = [both(parallel, rotated)];
  const other = rodriguesSplit(n, rad(-theta), v).rotated;
  const unit = length(d) === 1;
  const mistakes = distinctMistakes(fields, solutions, [
    { answer: both(parallel, other), feedback: 'v∥ is right, but R(v) turns the wrong way: a right-handed turn by θ adds (n × v) sin θ.' },
    { answer: both(perpendicular, rotated), feedback: 'That v∥ is v⊥, the part across the axis: v∥ = (n·v) n lies along n.' },
    ...(unit ? [] : [{ answer: both(scale(d, dot3(d, v)), rotated), feedback: `The axis along ${vecText(d)} is not of length 1: (n·v) n needs the unit n, so divide the direction by its length (in each of the two n).` }]),
    { answer: both(parallel, add(scale(perpendicular, Math.cos(rad(theta))), scale(cross(n, v), Math.sin(rad(theta))))), feedback: 'v∥ is right; your R(v) is v⊥ turned, without v∥. The part along the axis stays: add it back.' },
    { answer: both(parallel, add(scale(v, Math.cos(rad(theta))), scale(cross(n, v), Math.sin(rad(theta))))), feedback: 'v∥ is right; your R(v) turns all of v as if it lay across the axis. Only v⊥ turns: the term n (n·v)(1 − cos θ) keeps v∥ whole.' },
  ]);
  const q = fromAxisAngle(n, rad(theta));
  return {
    question: [
      p(`A turn by θ = ${num(theta)}° about the axis along ${vecText(d)}${unit ? '' : ' (not of length 1)'}, applied to v = ${vecText(v)}. Split v into v∥ along the axis and v⊥ across it: what is v∥, and where does v go, R(v)?`),
    ],
    fields,
    solutions,
    mistakes,
    explanation: 'v∥ = (n·v) n with the unit n stays where it is; v⊥ = v − v∥ turns by θ in the plane across n, to v⊥ cos θ + (n × v) sin θ; R(v) is their sum, the Rodrigues formula. Key 2 now holds the turn.',
    hints: [
      'Make the axis a unit vector n first. The part of v along it is its projection, (n·v) n; the rest, v − v∥, lies across the axis.',
      'Only v⊥ turns, in the plane across n: to v⊥ cos θ + (n × v⊥) sin θ, and n × v⊥ = n × v. Then add v∥ back.',
      'Checks: R(v) is as long as v, and R(v)·n = v·n (the part along the axis did not move).',
    ],
    working: [
      p(`n = ${vecText(n, 4)}, n·v = ${num(dot3(n, v), 4)}, so v∥ = ${vecText(parallel, 4)} and v⊥ = v − v∥ = ${vecText(perpendicular, 4)}.`),
      p(`n × v = ${vecText(cross(n, v), 4)}; with cos θ = ${num(Math.cos(rad(theta)), 4)} and sin θ = ${num(Math.sin(rad(theta)), 4)}, R(v) = v∥ + v⊥ cos θ + (n × v) sin θ = ${vecText(rotated, 4)}.`),
    ],
    reveal: {
      keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, q: { w: q.w, x: q.x, y: q.y, z: q.z } }],
      time: 2,
    },
  };
}

