// Lesson 7: rotating with quaternions (lecture slides 21–23). v′ = q v q̄, the half angle per
// side (which holds for the part of v across the axis only), and the lecture's q̄ v q, which
// it writes on slides 21, 23 (twice) and 24 and which turns by −θ. The lesson's task is a
// template in documents/quaternion-rotation.md; here are its figures.
import { conjugate, fromAxisAngle, multiply, quat, toAxisAngle, vec3, type Quat, type Vec3 } from '../math';
import { t } from '../i18n';
import { el, setText, svg } from '../dom/el';
import { TexSlot } from '../dom/tex';
import type { AppState } from '../model/store';
import { fmt, texQuat } from '../text/format';
import { deg, quatText, rad, vecText } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';
import { guessArrowWidget } from './figures/guessArrow';

const HALF = Math.SQRT1_2;
/** Key 2 of the preset: a quarter turn about z, q = [cos 45°, (0, 0, sin 45°)]. */
export const QUARTER_TURN_Z: Quat = quat(HALF, 0, 0, HALF);

const pure = (v: Vec3): Quat => quat(0, v.x, v.y, v.z);
const vectorPart = (q: Quat): Vec3 => vec3(q.x, q.y, q.z);

/** q v q̄, the rotation this lab uses (active, right-handed). */
export const sandwich = (q: Quat, v: Vec3): Vec3 => vectorPart(multiply(multiply(q, pure(v)), conjugate(q)));
/** q̄ v q, the lecture's form on slides 21, 23 and 24. */
export const lectureSandwich = (q: Quat, v: Vec3): Vec3 => vectorPart(multiply(multiply(conjugate(q), pure(v)), q));

const SIZE = 150;
const C = SIZE / 2;
const R = 56;

/** The half-angle split: v = v∥ + v⊥ for a turn about z, θ chosen on a slider. */
function halfAngleWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure half-angle');
  const caption = el('figcaption');
  caption.id = 'half-angle-caption';
  const control = el('label', 'lesson-slider');
  const slider = el('input');
  slider.type = 'range';
  slider.min = '0';
  slider.max = '360';
  slider.step = '5';
  slider.value = '120';
  control.append(document.createTextNode(`${t('figure.halfAngle.slider')} `), slider);
  const picture = svg('svg', { viewBox: `0 0 ${SIZE} ${SIZE}`, class: 'lesson-svg half-angle-svg', role: 'img', 'aria-labelledby': caption.id });
  const arrow = (cls: string) => svg('line', { x1: C, y1: C, x2: C, y2: C, class: cls, 'stroke-linecap': 'round' });
  const start = arrow('svg-vec svg-vec-start');
  const half = arrow('svg-vec svg-vec-half');
  const full = arrow('svg-vec svg-vec-full');
  picture.append(svg('circle', { cx: C, cy: C, r: R, class: 'svg-axis svg-circle' }), start, half, full);
  const label = (text: string, cls: string) => {
    const node = svg('text', { class: `svg-label ${cls}` });
    node.textContent = text;
    picture.append(node);
    return node;
  };
  const halfLabel = label('q v⊥', 'svg-vec-half');
  const fullLabel = label('q v⊥ q̄', 'svg-vec-full');
  const startLabel = label('v⊥', 'svg-vec-start');
  const formulas = new TexSlot(true);
  element.append(control, picture, formulas.element, caption);
  const place = (line: SVGLineElement, text: SVGTextElement, angleDeg: number) => {
    const x = C + R * Math.cos(rad(angleDeg));
    const y = C - R * Math.sin(rad(angleDeg));
    line.setAttribute('x2', String(x));
    line.setAttribute('y2', String(y));
    text.setAttribute('x', String(C + (R + 14) * Math.cos(rad(angleDeg)) - 12));
    text.setAttribute('y', String(C - (R + 10) * Math.sin(rad(angleDeg)) + 4));
  };
  const draw = () => {
    const theta = Number(slider.value);
    const q = fromAxisAngle(vec3(0, 0, 1), rad(theta));
    const vPerp = vec3(1, 0, 0);
    const vPar = vec3(0, 0, 1);
    place(start, startLabel, 0);
    place(half, halfLabel, theta / 2);
    place(full, fullLabel, theta);
    const qvPerp = multiply(q, pure(vPerp));
    const qvPar = multiply(q, pure(vPar));
    formulas.set(
      `\\begin{aligned} q\\,v_\\perp &= ${texQuat(qvPerp, 2)} \\\\ q\\,v_\\perp\\bar q &= ${texQuat(multiply(qvPerp, conjugate(q)), 2)} \\\\ q\\,v_\\parallel &= ${texQuat(qvPar, 2)} \\\\ q\\,v_\\parallel\\bar q &= ${texQuat(multiply(qvPar, conjugate(q)), 2)} \\end{aligned}`,
    );
    setText(
      caption,
      t('figure.halfAngle.caption', { v: vecText(vec3(1, 0, 1)), parallel: vecText(vPar), perpendicular: vecText(vPerp), half: fmt(theta / 2, 1), scalar: fmt(qvPar.w, 2) }),
    );
  };
  slider.addEventListener('input', draw);
  draw();
  return { element, update() {} };
}

function trapWidget(): LessonWidget {
  const element = el('div', 'lesson-figure');
  const readout = el('p', 'lesson-readout');
  const active = new TexSlot(true);
  const passive = new TexSlot(true);
  element.append(readout, active.element, passive.element);
  let shown: Quat | null = null;
  return {
    element,
    update(state: AppState) {
      const key = state.scene.keyframes[1];
      if (!key || key.q === shown) return;
      shown = key.q;
      const q = key.q;
      const x = vec3(1, 0, 0);
      const { axis, angle } = toAxisAngle(q);
      setText(readout, t('figure.trap.readout', { q: quatText(q), angle: fmt(deg(angle), 1), axis: vecText(axis, 2), x: vecText(x) }));
      const turned = t('figure.trap.turnedBy');
      active.set(`q\\,v\\,\\bar q = ${texQuat(pure(sandwich(q, x)))}\\quad(\\text{${turned} }\\theta)`);
      passive.set(`\\bar q\\,v\\,q = ${texQuat(pure(lectureSandwich(q, x)))}\\quad(\\text{${turned} }{-\\theta})`);
    },
  };
}

/** What documents/quaternion-rotation.md places by name: its figures, with what each holds back. */
export const quaternionRotationParts: LessonParts = {
  figures: {
    'half-angle': figure(halfAngleWidget, ['quaternion-algebra']),
    'sandwich-trap': figure(trapWidget, ['quaternion-algebra']),
    'guess-arrow': figure(guessArrowWidget),
  },
};
