// Lesson 9: the double cover, felt (lecture slides 22–23). q and −q are one orientation; a
// steady turn takes q half way round S³ per full turn of the body, so the body is back after
// 360° but q only after 720°: the belt (plate) trick. Two dials show the body's angle and the
// quaternion's half angle side by side.
import { fromAxisAngle } from '../math';
import { el, setText, svg } from '../dom/el';
import { fmt } from '../text/format';
import { AXES, AXIS_LETTERS, num, numberField, rad } from './format';
import { distinctMistakes } from './judge';
import type { Random } from './random';
import { figure, math, p, type Challenge, type LessonParts, type LessonWidget } from './types';

/** The quaternion of a steady turn after θ degrees, followed continuously from +1: [cos θ/2, n sin θ/2]. */
export function followedQuaternion(thetaDeg: number): { w: number; s: number } {
  return { w: Math.cos(rad(thetaDeg) / 2), s: Math.sin(rad(thetaDeg) / 2) };
}

const RATES = [45, 60, 90, 120] as const;

function doubleCoverChallenge(random: Random): Challenge {
  const axis = random.int(0, 2) as 0 | 1 | 2;
  const rate = random.pick(RATES);
  // Past one full turn of the body (where q and the body part ways), short of two.
  let angle: number;
  do angle = random.int(21, 69) * 10;
  while (angle % 90 === 0);
  const seconds = angle / rate;
  const shown = Math.round(seconds * 100) / 100;
  const theta = rate * shown;
  const { w, s } = followedQuaternion(theta);
  const back = 720 / rate;
  const letter = AXIS_LETTERS[axis];
  const full = followedQuaternion(2 * theta);
  const mistakes = [
    { answer: { w: -w, s: -s, back }, feedback: 'That is −q: the same orientation, so the body cannot tell. But followed continuously from +1 the quaternion has gone on past it: the path on S³ does not jump to the other sign.' },
    { answer: { w: full.w, s: full.s, back: 360 / rate }, feedback: 'You used the full angle. The quaternion holds half of it, [cos θ/2, n sin θ/2], which is why it needs two full turns of the body to come round once.' },
    { answer: { w, s, back: 360 / rate }, feedback: 'After 360° the body is back where it started, but q = −1 there, the other quaternion of the same orientation. q comes back to +1 only after 720°.' },
    { answer: { w: full.w, s: full.s, back }, feedback: 'The time is right; the quaternion holds half the turned angle, not all of it.' },
  ];
  const fields = [numberField('w', 'w', 0.01), numberField('s', `${letter} component`, 0.01), numberField('back', 'q back at +1 after', 0.02, 's')];
  const solutions = [{ w, s, back }];
  return {
    question: [
      p(`The body starts at rest (q = 1) and turns steadily about ${letter} at ${rate}°/s. Follow its quaternion continuously along the way. At t = ${num(shown, 2)} s, what are q's w and its ${letter} component? And when is q back at +1 for the first time?`),
    ],
    fields,
    solutions,
    mistakes: distinctMistakes(fields, solutions, mistakes),
    explanation: 'q = [cos θ/2, n sin θ/2] with θ the angle turned so far; the half angle goes once round the circle only when the body has turned twice. The keys now hold the turn, and the S³ view shows q going out through −1 and back.',
    hints: [
      'How many degrees has the body turned at t? The quaternion holds half of that angle.',
      'q = [cos θ/2, n sin θ/2] with θ = rate × t, without folding θ back into one turn: the sign of w tells which of the two quaternions the path has reached.',
      'After t seconds the body has turned θ = rate · t; q = [cos θ/2, n sin θ/2] has gone θ/2 round its circle, so it is back at +1 only when θ/2 reaches 360°.',
    ],
    reveal: {
      keyframes: Array.from({ length: 9 }, (_, k) => {
        const q = fromAxisAngle(AXES[axis]!, rad(90 * k));
        return { time: (90 * k) / rate, q: { w: q.w, x: q.x, y: q.y, z: q.z } };
      }),
      compare: ['slerp', 'squad'],
      slerpPath: 'direct',
      time: shown,
    },
    revealView: { antipodes: true, sphereMode: 'stereographic' },
  };
}

const SIZE = 120;
const C = SIZE / 2;
const R = 44;
/** The dials' centre sits this far below their middle, clear of their titles. */
const DY = 18;

function dial(title: string, withHand: boolean): { group: SVGGElement; hand: SVGLineElement; body: SVGPathElement } {
  const group = svg('g');
  const label = svg('text', { x: C, y: 13, 'text-anchor': 'middle', class: 'svg-label' });
  label.textContent = title;
  const hand = svg('line', { x1: C, y1: C + DY, x2: C, y2: C + DY, class: 'svg-vec svg-vec-full' });
  const body = svg('path', { d: '', class: 'svg-plate' });
  group.append(label, svg('circle', { cx: C, cy: C + DY, r: R, class: 'svg-axis svg-circle' }), body);
  if (withHand) group.append(hand);
  return { group, hand, body };
}

/** The 720° turn: the body's dial against the quaternion's, one slider for the angle turned. */
function dialsWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const caption = el('figcaption');
  caption.id = 'double-cover-caption';
  const control = el('label', 'lesson-slider');
  const slider = el('input');
  slider.type = 'range';
  slider.min = '0';
  slider.max = '720';
  slider.step = '10';
  slider.value = '360';
  control.append(document.createTextNode('Angle turned θ '), slider);
  const picture = svg('svg', { viewBox: `-10 0 ${2 * SIZE + 44} ${SIZE + 24}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const bodyDial = dial('the body: θ', false);
  const quatDial = dial('q: θ/2', true);
  quatDial.group.setAttribute('transform', `translate(${SIZE + 20}, 0)`);
  // The quaternion's circle in the plane of w (across) and its component along n (up).
  const marks = ([['+1', C + R + 3, C + DY + 4, 'start'], ['−1', C - R - 3, C + DY + 4, 'end'], ['n', C + 4, C + DY - R - 3, 'start']] as const).map(([text, x, y, anchor]) => {
    const t = svg('text', { x, y, 'text-anchor': anchor, class: 'svg-label svg-small' });
    t.textContent = text;
    return t;
  });
  quatDial.group.append(...marks);
  picture.append(bodyDial.group, quatDial.group);
  element.append(control, picture, caption);
  const hand = (line: SVGLineElement, angleDeg: number) => {
    line.setAttribute('x2', String(C + R * Math.cos(rad(angleDeg))));
    line.setAttribute('y2', String(C + DY - R * Math.sin(rad(angleDeg))));
  };
  const draw = () => {
    const theta = Number(slider.value);
    hand(quatDial.hand, theta / 2);
    // The body as a plate with a notch, turned by θ: it looks the same at θ and θ + 360°.
    const a = rad(theta);
    const point = (r: number, da: number) => `${C + r * Math.cos(a + da)},${C + DY - r * Math.sin(a + da)}`;
    bodyDial.body.setAttribute('d', `M${point(30, 0)} L${point(18, 2.3)} L${point(18, -2.3)} Z`);
    const { w, s } = followedQuaternion(theta);
    const turns = theta / 360;
    setText(
      caption,
      `After θ = ${theta}° (${fmt(turns, 2)} turns) the body looks as it does after ${theta % 360}°, but q = [cos θ/2, n sin θ/2] has w = ${fmt(w, 2)} and n-part ${fmt(s, 2)}: ${
        theta % 720 === 0 ? 'q = +1 again.' : theta % 360 === 0 ? 'q = −1, the other quaternion of the rest pose.' : w < 0 ? 'w < 0, the far hemisphere of S³.' : 'w > 0.'
      }`,
    );
  };
  slider.addEventListener('input', draw);
  draw();
  return { element, update() {} };
}

const RATE = 90;

/** What documents/double-cover.md places by name: its figures (with what each holds back) and its question maker. */
export const doubleCoverParts: LessonParts = {
  figures: {
    'double-cover-dials': figure(dialsWidget, ['quaternion']),
  },
  generators: { 'double-cover': doubleCoverChallenge },
};
