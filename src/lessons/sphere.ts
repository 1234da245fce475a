// Lesson 11: the 4D sphere and geodesics (lecture slides 23 and 30). Unit quaternions live on
// S³; the S³ view projects them stereographically from −1. A warm-up one dimension down (the
// circle onto a line) shows the projection and the antipode: −q lands at −p/|p|².
import { vec3, type Quat, type Vec3 } from '../math';
import { t as say } from '../i18n';
import { el, setText, svg } from '../dom/el';
import { fmt } from '../text/format';
import { rad, scale } from './format';
import { sceneTable } from './widgets';
import { figure, type LessonParts, type LessonWidget } from './types';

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
  control.append(document.createTextNode(`${say('figure.circle.slider')} `), slider);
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
      say('figure.circle.caption', { phi: slider.value, t: fmt(t, 2), far: fmt(tFar, 2), off: Math.abs(tFar) > FAR || Math.abs(t) > FAR ? 'yes' : 'no' }),
    );
  };
  slider.addEventListener('input', draw);
  draw();
  return { element, update() {} };
}

function radiusTable(): LessonWidget {
  return sceneTable(say('figure.radius.caption'), [say('figure.key'), 'w', say('figure.radius.radius'), say('figure.radius.ball')], (scene) =>
    scene.keyframes.map((k, i) => {
      const r = stereographicRadius(k.q);
      return [String(i + 1), fmt(k.q.w, 3), Number.isFinite(r) ? fmt(r, 3) : '∞', say('figure.radius.inside', { inside: r <= 1 ? 'yes' : 'no' })];
    }),
  );
}

/** What documents/sphere.md places by name: its figures, with what each holds back (its task is a template there). */
export const sphereParts: LessonParts = {
  figures: {
    'great-circle': figure(circleWidget, ['quaternion']),
    'sphere-radius-table': figure(radiusTable, ['quaternion']),
  },
};
