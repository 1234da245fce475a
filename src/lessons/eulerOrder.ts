// Lesson 2: Euler angles, and why the order matters. The same three numbers read in the six
// Tait–Bryan orders give six different orientations; one other reading gives the same one.
import { angleBetween, fromEuler, type EulerOrder } from '../math';
import { DEG, toRadians, type Degrees3 } from '../model/scene';
import type { AppState } from '../model/store';
import { el, setText } from '../dom/el';
import { fmt } from '../text/format';
import { list, math, p, type Lesson, type LessonWidget } from './types';

export const ORDER_ANGLES: Degrees3 = [30, 45, 30];
const TAIT_BRYAN: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
/** Angles typed into the UI are rounded; agreement to this many degrees counts as the same numbers. */
const SAME_ANGLES_DEG = 0.01;
/** The key must still hold the preset orientation (to float noise) for the task to count. */
const SAME_ORIENTATION_RAD = 1e-6;

const target = () => fromEuler(toRadians(ORDER_ANGLES), 'XYZ', 'intrinsic');
const angles = (a: Degrees3) => `(${a.map((x) => `${fmt(x, 1)}°`).join(', ')})`;

function orderTable(): LessonWidget {
  const element = el('figure', 'lesson-figure');
  const table = el('table', 'lesson-table');
  const caption = el('caption');
  const head = el('tr');
  const cols = [el('th', undefined, 'Order (intrinsic)'), el('th', undefined, 'Differs from XYZ by')];
  for (const col of cols) col.scope = 'col';
  head.append(...cols);
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  table.append(caption, thead, body);
  element.append(table);
  let shown: Degrees3 | null = null;
  return {
    element,
    update(state: AppState) {
      const key = state.scene.keyframes[1];
      if (!key || key.euler === shown) return;
      shown = key.euler;
      setText(caption, `Key 2's numbers ${angles(key.euler)} read in each order`);
      const base = fromEuler(toRadians(key.euler), 'XYZ', 'intrinsic');
      body.replaceChildren(
        ...TAIT_BRYAN.map((order) => {
          const row = el('tr');
          const diff = angleBetween(base, fromEuler(toRadians(key.euler), order, 'intrinsic')) / DEG;
          const name = el('th', undefined, order);
          name.scope = 'row';
          row.append(name, el('td', undefined, `${fmt(diff, 1)}°`));
          return row;
        }),
      );
    },
  };
}

export const eulerOrder: Lesson = {
  id: 'euler-order',
  title: 'Euler angles, and why order matters',
  short: 'Order',
  text: [
    p('Three angles can describe any orientation: turn about one axis, then a second, then a third. The angles alone are not enough: the order of the turns, and whether each turns about the body\'s own (moved) axes or about the fixed world axes, are part of the description.'),
    p('In this lab intrinsic XYZ means: turn by $a$ about $x$, then by $b$ about the body\'s new $y$, then by $c$ about its newest $z$. With column vectors ($v\' = Mv$) that is'),
    math('M = R_x(a)\\,R_y(b)\\,R_z(c)'),
    p('Matrix products do not commute, so a different order is a different product: $R_x(90°)R_y(90°) \\ne R_y(90°)R_x(90°)$. The table below applies key 2\'s three numbers in every order.'),
    list(
      'Extrinsic (fixed-axis) XYZ is $R_z(c)\\,R_y(b)\\,R_x(a)$: the same axes, read from the other end.',
      'The lecture writes its matrices for row vectors ($v\' = vM$); ours are their transposes. Same rotations, mirrored bookkeeping.',
    ),
  ],
  preset: {
    order: 'XYZ',
    frame: 'intrinsic',
    keyframes: [
      { time: 0, euler: [0, 0, 0] },
      { time: 2, euler: [...ORDER_ANGLES] as [number, number, number] },
    ],
    compare: ['euler', 'slerp'],
    slerpPath: 'shortest',
    time: 2,
  },
  views: ['gimbal', 'stage'],
  steps: [
    { caption: 'Key 2 holds a = 30°, b = 45°, c = 30°, read as intrinsic XYZ.', time: 2 },
    { caption: 'Half way: the rig turns each ring by half its angle.', time: 1 },
    { caption: 'Read in another order, the same three numbers would end somewhere else: rotations do not commute.', time: 2 },
  ],
  task: {
    prompt: 'Change the Euler order or frame in the Rig panel (the orientation is kept, the angles are rewritten). Find another order in which key 2 reads the same three numbers, 30°, 45°, 30°: two orders that agree for these angles.',
    check(state) {
      const { scene } = state;
      const key = scene.keyframes[1];
      if (!key) return { done: false, feedback: 'The scene needs a second keyframe; open the lesson again to get it back.' };
      if (angleBetween(key.q, target()) > SAME_ORIENTATION_RAD) {
        return { done: false, feedback: 'Key 2 no longer holds the lesson\'s orientation. Undo, or open the lesson again, then change only the order.' };
      }
      if (scene.order === 'XYZ' && scene.frame === 'intrinsic') {
        return { done: false, feedback: 'Key 2 reads (30°, 45°, 30°) in intrinsic XYZ, as set. Pick another order or frame in the Rig panel and watch the numbers change.' };
      }
      const same = key.euler.every((v, i) => Math.abs(v - ORDER_ANGLES[i]!) <= SAME_ANGLES_DEG);
      if (!same) {
        return {
          done: false,
          feedback: `In ${scene.frame} ${scene.order} the same orientation reads ${angles(key.euler)}: other numbers, so 30°, 45°, 30° in this order would turn the body elsewhere. Try another (the frame matters too).`,
        };
      }
      return {
        done: true,
        feedback: `${scene.frame} ${scene.order} reads (30°, 45°, 30°) too. Turning about the moving axes x, y, z is turning about the fixed axes z, y, x: the same product Rx·Ry·Rz, read from the other end. Here a = c, so even the numbers agree.`,
      };
    },
  },
  widget: orderTable,
};
