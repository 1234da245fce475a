// Lesson 10: quaternion ↔ matrix (lecture slides 24–28). The live matrix of the quaternion at
// the playhead and the way back from it; slide 26's slip (x from M₃₂ − M₂₃, not M₂₂ − M₃₃);
// half turns as ±i, ±j, ±k, where the w-first formula divides by zero; and which of ±q a
// conversion returns (w ≥ 0).
import { conjugate, dot, fromAxisAngle, fromMatrix, negate, norm, toMatrix, vec3, type Mat3, type Quat } from '../math';
import { t } from '../i18n';
import { el, setText } from '../dom/el';
import { TexSlot } from '../dom/tex';
import type { AppState } from '../model/store';
import { METHOD_LABELS } from '../text/methods';
import { fmt, fmtSeconds, texMatrix, texNum, texQuat } from '../text/format';
import { alreadyShown, currentQuat, length, presetQuats, quatAnswer, quatFields, quatText, quaternionMethod, rad, readQuat, scale } from './format';
import type { Random } from './random';
import { figure, math, p, type Challenge, type LessonParts, type LessonWidget, type Preset } from './types';
import { matrixSlipError } from './traps/errors';
import { byRound } from './traps/rounds';

const HALF = Math.SQRT1_2;
/** Below this 4w the w-first formula's division is numerically meaningless. */
const SMALL_FOUR_W = 1e-3;

/** The lecture's slide 26 as printed: w from the trace, then x from M₂₂ − M₃₃ (the slip), y and z correct. */
export function lectureFromMatrix(m: Mat3): Quat {
  const w = Math.sqrt(m[0] + m[4] + m[8] + 1) / 2;
  return { w, x: (m[4] - m[8]) / (4 * w), y: (m[2] - m[6]) / (4 * w), z: (m[3] - m[1]) / (4 * w) };
}

/** Slide 26 with the slip corrected: x = (M₃₂ − M₂₃)/4w. Divides by zero at a half turn. */
export function wFirstFromMatrix(m: Mat3): Quat {
  const w = Math.sqrt(m[0] + m[4] + m[8] + 1) / 2;
  return { w, x: (m[7] - m[5]) / (4 * w), y: (m[2] - m[6]) / (4 * w), z: (m[3] - m[1]) / (4 * w) };
}

const AXES = [
  vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 1, 0), vec3(0, 1, -1), vec3(1, 0, 1), vec3(1, 1, 1), vec3(-1, 1, 0),
];
const ANGLES = [60, 90, 120, 150, -60, -90, 135] as const;

function matrixChallenge(random: Random, round: number, preset: Preset): Challenge {
  const halfTurn = round >= 1;
  let exact: Quat;
  // Not one of the preset's keys, whose matrices and quaternions the lesson shows.
  do {
    const raw = random.pick(AXES);
    exact = fromAxisAngle(scale(raw, 1 / length(raw)), rad(halfTurn ? 180 : random.pick(ANGLES)));
  } while (alreadyShown(exact, presetQuats(preset)));
  // The question shows M to three decimals, which moves the quaternion by far less than the tolerance.
  const m = toMatrix(exact).map((v) => Math.round(v * 1000) / 1000 + 0) as unknown as Mat3;
  const q = exact;
  // The lab's own representative (w ≥ 0, and at w = 0 the largest component positive) for the reveal.
  const shown = fromMatrix(toMatrix(exact));
  const solutions = [quatAnswer('q', q), quatAnswer('q', negate(q))];
  const candidates: { value: Quat; feedback: string }[] = [
    { value: conjugate(q), feedback: 'That is the conjugate, the opposite turn: you read M as the lecture\'s row-vector matrix (its transpose). Here M acts on column vectors, v′ = M v.' },
  ];
  if (!halfTurn) {
    candidates.push({ value: lectureFromMatrix(m), feedback: 'Your x came from slide 26 as printed, (M₂₂ − M₃₃)/4w. That is a slip: the difference that equals 4wx is M₃₂ − M₂₃.' });
  }
  const close = (a: Quat, b: Quat) => Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z) < 0.03;
  const mistakes = candidates
    .flatMap((c) => [c, { ...c, value: negate(c.value) }])
    .filter((c) => ![q, negate(q)].some((s) => close(s, c.value)))
    .map((c) => ({ answer: quatAnswer('q', c.value), feedback: c.feedback }));
  return {
    question: [p('A rotation matrix (column vectors, v′ = M v):'), math(`M = ${texMatrix(m, 3)}`), p('Give its unit quaternion (w, x, y, z). Either of the two signs is right.')],
    fields: quatFields('q', 'q', 0.01),
    solutions,
    mistakes,
    comment: (answer) => {
      const given = readQuat(answer, 'q');
      const n = norm(given);
      return Number.isFinite(n) && Math.abs(n - 1) > 0.02 ? 'Your q is not of length 1, and a rotation\'s quaternion is.' : '';
    },
    explanation: halfTurn
      ? 'The trace is −1, so w = 0 and the w-first formula divides by zero: start from the largest diagonal entry instead (1 + M₁₁ − M₂₂ − M₃₃ = 4x², and so on). A half turn is ±(0, n): both signs are the same rotation. Key 2 now holds the w ≥ 0 one that the lab\'s conversion picks, with the largest component positive.'
      : 'w = ½√(1 + M₁₁ + M₂₂ + M₃₃), then x = (M₃₂ − M₂₃)/4w, y = (M₁₃ − M₃₁)/4w, z = (M₂₁ − M₁₂)/4w; −q gives the same M. Key 2 now holds q (the w ≥ 0 one), and the widget shows the way back.',
    hints: [
      halfTurn
        ? 'Add up the diagonal: the trace is 1 + 2 cos θ. What angle is this, and what does that make w?'
        : 'The trace gives w first: M₁₁ + M₂₂ + M₃₃ + 1 = 4w².',
      halfTurn
        ? 'With w = 0 the off-diagonal differences are all 0; use the diagonal: 1 + M₁₁ − M₂₂ − M₃₃ = 4x², 1 − M₁₁ + M₂₂ − M₃₃ = 4y², 1 − M₁₁ − M₂₂ + M₃₃ = 4z², and the sums M₁₂ + M₂₁ = 4xy, … for the relative signs.'
        : 'Then x = (M₃₂ − M₂₃)/4w, y = (M₁₃ − M₃₁)/4w, z = (M₂₁ − M₁₂)/4w (slide 26 has the x difference wrong).',
      'Check your q: its matrix, from the formula of slide 25, must give M back.',
    ],
    reveal: {
      keyframes: [
        { time: 0, euler: [0, 0, 0] },
        { time: 2, q: { w: shown.w, x: shown.x, y: shown.y, z: shown.z } },
      ],
      time: 2,
    },
  };
}

function matrixWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const matrix = new TexSlot(true);
  const back = new TexSlot(true);
  const note = el('p', 'lesson-readout');
  element.append(readout, matrix.element, back.element, note);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const q = currentQuat(state);
      const signature = quatText(q, 4);
      if (signature === shown) return;
      shown = signature;
      const m = toMatrix(q);
      setText(readout, t('figure.matrix.readout', { method: METHOD_LABELS[quaternionMethod(state)], time: fmtSeconds(state.time), q: quatText(q) }));
      matrix.set(`M = ${texMatrix(m)}`);
      const w = Math.sqrt(Math.max(0, m[0] + m[4] + m[8] + 1)) / 2;
      const recovered = fromMatrix(m);
      back.set(`\\begin{aligned} w &= \\tfrac{1}{2}\\sqrt{1 + M_{11} + M_{22} + M_{33}} = ${texNum(w)} \\\\ q_{\\text{${t('figure.matrix.back')}}} &= ${texQuat(recovered)} \\end{aligned}`);
      const sign = t(dot(recovered, q) < 0 ? 'figure.matrix.otherSign' : 'figure.matrix.sameSign');
      setText(
        note,
        4 * w < SMALL_FOUR_W
          ? t('figure.matrix.halfTurn')
          : `${t('figure.matrix.wayBack', { w4: fmt(4 * w, 3), x: fmt((m[7] - m[5]) / (4 * w), 3), y: fmt((m[2] - m[6]) / (4 * w), 3), z: fmt((m[3] - m[1]) / (4 * w), 3) })} ${sign}`,
      );
    },
  };
}

/** What documents/quaternion-matrix.md places by name: its figures (with what each holds back) and its question maker. */
export const quaternionMatrixParts: LessonParts = {
  figures: {
    'quaternion-matrix': figure(matrixWidget, ['quaternion']),
  },
  generators: { 'quaternion-matrix': byRound(matrixChallenge, matrixChallenge, matrixSlipError) },
};
