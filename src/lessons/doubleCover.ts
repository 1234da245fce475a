// Lesson 9: the double cover, felt (lecture slides 22–23). q and −q are one orientation; a
// steady turn takes q half way round S³ per full turn of the body, so the body is back after
// 360° but q only after 720°: the belt (plate) trick. Two dials show the body's angle and the
// quaternion's half angle side by side.
import { t } from '../i18n';
import { el, setText, svg } from '../dom/el';
import { fmt, pluralCategory } from '../text/format';
import { rad } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** The quaternion of a steady turn after θ degrees, followed continuously from +1: [cos θ/2, n sin θ/2]. */
export function followedQuaternion(thetaDeg: number): { w: number; s: number } {
  return { w: Math.cos(rad(thetaDeg) / 2), s: Math.sin(rad(thetaDeg) / 2) };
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
  control.append(document.createTextNode(`${t('figure.dials.slider')} `), slider);
  const picture = svg('svg', { viewBox: `-10 0 ${2 * SIZE + 44} ${SIZE + 24}`, class: 'lesson-svg', role: 'img', 'aria-labelledby': caption.id });
  const bodyDial = dial(t('figure.dials.body'), false);
  const quatDial = dial('q: θ/2', true);
  quatDial.group.setAttribute('transform', `translate(${SIZE + 20}, 0)`);
  // The quaternion's circle in the plane of w (across) and its component along n (up).
  const marks = ([['+1', C + R + 3, C + DY + 4, 'start'], ['−1', C - R - 3, C + DY + 4, 'end'], ['n', C + 4, C + DY - R - 3, 'start']] as const).map(([text, x, y, anchor]) => {
    const node = svg('text', { x, y, 'text-anchor': anchor, class: 'svg-label svg-small' });
    node.textContent = text;
    return node;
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
      t('figure.dials.caption', {
        theta, turns: fmt(turns, 2), turnWord: pluralCategory(turns, 2), rest: theta % 360, w: fmt(w, 2), s: fmt(s, 2),
        state: theta % 720 === 0 ? 'identity' : theta % 360 === 0 ? 'minus' : w < 0 ? 'far' : 'near',
      }),
    );
  };
  slider.addEventListener('input', draw);
  draw();
  return { element, update() {} };
}


/** What documents/double-cover.md places by name: its figures (with what each holds back) and its question maker. */
export const doubleCoverParts: LessonParts = {
  figures: {
    'double-cover-dials': figure(dialsWidget, ['quaternion']),
  },
};
