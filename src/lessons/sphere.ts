// Lesson 11: the 4D sphere and geodesics (lecture slides 23 and 30). Unit quaternions live on
// S³; the S³ view projects them stereographically from −1. A warm-up one dimension down (the
// circle onto a line) shows the projection and the antipode: −q lands at −p/|p|².
import { fromAxisAngle, negate, vec3, type Quat, type Vec3 } from '../math';
import { el, setText, svg } from '../dom/el';
import { fmt } from '../text/format';
import { alreadyShown, length, presetQuats, quatText, rad, readVec, scale, sub, vectorAnswer, vectorFields } from './format';
import type { Random } from './random';
import { sceneTable } from './widgets';
import { figure, math, p, type Challenge, type LessonParts, type LessonWidget, type Preset } from './types';

/** Distance from the origin of q's stereographic image from −1: |v| / (1 + w) = tan(θ/4). */
export function stereographicRadius(q: Quat): number {
  const v = Math.hypot(q.x, q.y, q.z);
  return 1 + q.w <= 0 ? Infinity : v / (1 + q.w);
}

/** The stereographic image from −1: v / (1 + w). */
export function stereographic(q: Quat): Vec3 {
  const k = 1 / (1 + q.w);
  return vec3(q.x * k, q.y * k, q.z * k);
}

/** Where −q lands, from p alone: −p / |p|². */
export function antipodeImage(point: Vec3): Vec3 {
  const r2 = point.x ** 2 + point.y ** 2 + point.z ** 2;
  return scale(point, -1 / r2);
}

const AXES = [
  vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(-1, 0, 0), vec3(0, -1, 0), vec3(0, 0, -1),
  vec3(1, 1, 0), vec3(0, -1, 1), vec3(1, 0, -1), vec3(1, 1, 1), vec3(-1, 1, 0), vec3(0, 1, 1),
];
const ANGLES = [60, 90, 120, 150, 210, 240, 270] as const;

function sphereChallenge(random: Random, _round: number, preset: Preset): Challenge {
  let q: Quat;
  // Not one of the preset's keys, whose images the lesson's table lists.
  do {
    const raw = random.pick(AXES);
    q = fromAxisAngle(scale(raw, 1 / length(raw)), rad(random.pick(ANGLES)));
  } while (alreadyShown(q, presetQuats(preset)));
  const image = stereographic(q);
  const far = stereographic(negate(q));
  const v = vec3(q.x, q.y, q.z);
  const both = (a: Vec3, b: Vec3) => ({ ...vectorAnswer('p', a), ...vectorAnswer('a', b) });
  const r2 = length(image) ** 2;
  const candidates = [
    { value: both(image, scale(image, 1 / r2)), feedback: 'The image of q is right. For −q you inverted p in the unit sphere but did not reflect it: −q lies on the other side of the centre, −p/|p|².' },
    { value: both(image, scale(image, -1)), feedback: 'The image of q is right. −q is not simply −p: the projection is not linear, and −q = [−w, −v] lands at −v/(1 − w) = −p/|p|².' },
    { value: both(scale(v, 1 / (1 - q.w)), scale(v, -1 / (1 + q.w))), feedback: 'You projected from +1, the identity. The S³ view projects from −1, so that the identity sits at the centre: p = v/(1 + w).' },
    { value: both(v, scale(v, -1)), feedback: 'That is the vector part itself. The stereographic image divides it by 1 + w.' },
  ];
  const close = (a: Vec3, b: Vec3) => length(sub(a, b)) < 0.05;
  const mistakes = candidates
    .filter((c) => !(close(readVec(c.value, 'p'), image) && close(readVec(c.value, 'a'), far)))
    .map((c) => ({ answer: c.value, feedback: c.feedback }));
  return {
    question: [
      p(`q = ${quatText(q, 4)} (w, x, y, z). Where do q and −q land in the stereographic view (projected from −1)?`),
    ],
    fields: [...vectorFields('p', 'Image of q,', 0.01), ...vectorFields('a', 'Image of −q,', 0.01)],
    solutions: [both(image, far)],
    mistakes,
    explanation: `p = v/(1 + w); −q = [−w, −v] gives −v/(1 − w), which is −p/|p|²: inverted in the unit sphere and reflected through the centre. ${q.w < 0 ? 'q has w < 0, so it lands outside the unit ball and −q inside.' : 'q has w > 0, so it lands inside the unit ball and −q outside.'} Key 2 now holds q; the S³ view shows it and, faint, −q.`,
    hints: [
      'The projection from −1 sends q = [w, v] to v/(1 + w): divide the vector part by 1 + w.',
      '−q = [−w, −v]: project it with the same formula. Compare the result with p: it is −p/|p|² (in the circle warm-up, −1/t).',
      'A check: q and −q land on opposite sides of the origin, and the product of their distances from it is 1.',
    ],
    reveal: {
      keyframes: [
        { time: 0, euler: [0, 0, 0] },
        { time: 2, q: { w: q.w, x: q.x, y: q.y, z: q.z } },
      ],
      slerpPath: 'direct',
      time: 2,
    },
    revealView: { antipodes: true, sphereMode: 'stereographic' },
  };
}

const W = 260;
const H = 200;
const CX = 130;
const CY = 100;
const R = 60;
/** Images farther than this (in circle radii) are off the drawing. */
const FAR = 1.6;

/** The circle S¹ projected from −1 onto the line through its centre: t = tan(φ/2), and −1/t for the antipode. */
function circleWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const caption = el('figcaption');
  caption.id = 'circle-projection-caption';
  const control = el('label', 'lesson-slider');
  const slider = el('input');
  slider.type = 'range';
  slider.min = '-170';
  slider.max = '170';
  slider.step = '5';
  slider.value = '100';
  control.append(document.createTextNode('Angle φ of the point on the circle '), slider);
  const picture = svg('svg', { viewBox: `0 0 ${W} ${H}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const ray = svg('line', { class: 'svg-ray' });
  const farRay = svg('line', { class: 'svg-ray svg-ray-far' });
  const point = svg('circle', { r: 5, class: 'svg-point' });
  const antipode = svg('circle', { r: 5, class: 'svg-point svg-point-far' });
  const image = svg('circle', { r: 5, class: 'svg-image' });
  const farImage = svg('circle', { r: 5, class: 'svg-image svg-point-far' });
  const pole = svg('circle', { cx: CX - R, cy: CY, r: 4, class: 'svg-pole' });
  const poleLabel = svg('text', { x: CX - R - 6, y: CY + 4, 'text-anchor': 'end', class: 'svg-label' });
  poleLabel.textContent = '−1';
  const oneLabel = svg('text', { x: CX + R + 6, y: CY + 4, class: 'svg-label' });
  oneLabel.textContent = '+1';
  picture.append(
    svg('circle', { cx: CX, cy: CY, r: R, class: 'svg-axis svg-circle' }),
    svg('line', { x1: CX, y1: 4, x2: CX, y2: H - 4, class: 'svg-axis svg-image-line' }),
    ray, farRay, pole, poleLabel, oneLabel, point, antipode, image, farImage,
  );
  element.append(control, picture, caption);
  const at = (x: number, y: number) => ({ x: CX + R * x, y: CY - R * y });
  const draw = () => {
    const phi = rad(Number(slider.value));
    const on = at(Math.cos(phi), Math.sin(phi));
    const off = at(-Math.cos(phi), -Math.sin(phi));
    const t = Math.tan(phi / 2);
    const tFar = -1 / t;
    const clip = (value: number) => Math.max(-FAR, Math.min(FAR, value));
    const hit = at(0, clip(t));
    const hitFar = at(0, clip(tFar));
    const from = at(-1, 0);
    for (const [line, target] of [[ray, on], [farRay, off]] as const) {
      line.setAttribute('x1', String(from.x));
      line.setAttribute('y1', String(from.y));
      // Continue the ray to the image line (and past the circle point if the image is beyond it).
      const end = target === on ? (Math.abs(t) <= FAR ? hit : on) : Math.abs(tFar) <= FAR ? hitFar : off;
      const farther = Math.hypot(end.x - from.x, end.y - from.y) > Math.hypot(target.x - from.x, target.y - from.y) ? end : target;
      line.setAttribute('x2', String(farther.x));
      line.setAttribute('y2', String(farther.y));
    }
    point.setAttribute('cx', String(on.x));
    point.setAttribute('cy', String(on.y));
    antipode.setAttribute('cx', String(off.x));
    antipode.setAttribute('cy', String(off.y));
    image.setAttribute('cx', String(hit.x));
    image.setAttribute('cy', String(hit.y));
    image.setAttribute('visibility', Math.abs(t) <= FAR ? 'visible' : 'hidden');
    farImage.setAttribute('cx', String(hitFar.x));
    farImage.setAttribute('cy', String(hitFar.y));
    farImage.setAttribute('visibility', Math.abs(tFar) <= FAR ? 'visible' : 'hidden');
    setText(
      caption,
      `The point at φ = ${slider.value}° is projected from −1 onto the vertical line through the centre: it lands at t = tan(φ/2) = ${fmt(t, 2)}. Its antipode (hollow) lands at −1/t = ${fmt(tFar, 2)}${Math.abs(tFar) > FAR || Math.abs(t) > FAR ? ', off the drawing' : ''}: inverted and reflected.`,
    );
  };
  slider.addEventListener('input', draw);
  draw();
  return { element, update() {} };
}

function radiusTable(): LessonWidget {
  return sceneTable('Where each key lands in the stereographic view', ['Key', 'w', 'Radius |v|/(1+w)', 'Unit ball'], (scene) =>
    scene.keyframes.map((k, i) => {
      const r = stereographicRadius(k.q);
      return [String(i + 1), fmt(k.q.w, 3), Number.isFinite(r) ? fmt(r, 3) : '∞', r <= 1 ? 'inside' : 'outside'];
    }),
  );
}

/** What documents/sphere.md places by name: its figures (with what each holds back) and its question maker. */
export const sphereParts: LessonParts = {
  figures: {
    'great-circle': figure(circleWidget, ['quaternion']),
    'sphere-radius-table': figure(radiusTable, ['quaternion']),
  },
  generators: { 'sphere': sphereChallenge },
};
