// The concept check's small diagrams, drawn as inline SVG with DOM APIs (no markup strings).
// Each is a labelled image (role="img" with the item's alt text); none shows an answer.
import { formatNumber, t } from '../../i18n';
import { svg } from '../../dom/el';
import type { Picture } from '../../check/items';

const WIDTH = 260;
const HEIGHT = 120;

function frame(alt: string): SVGSVGElement {
  const root = svg('svg', { viewBox: `0 0 ${WIDTH} ${HEIGHT}`, class: 'check-picture', role: 'img', 'aria-label': alt });
  return root;
}

const text = (x: number, y: number, content: string, anchor = 'middle'): SVGTextElement => {
  const t = svg('text', { x, y, 'text-anchor': anchor, class: 'check-picture-text' });
  t.textContent = content;
  return t;
};

/** Rows of "Box n → turn → turn": the same turns in different orders. */
function turns(rows: readonly (readonly string[])[], alt: string): SVGSVGElement {
  const root = frame(alt);
  const rowH = HEIGHT / rows.length;
  rows.forEach((row, r) => {
    const y = rowH * r + rowH / 2;
    root.append(svg('rect', { x: 6, y: y - 14, width: 28, height: 28, rx: 3, class: 'check-picture-box' }), text(6, y + 26, row[0] ?? '', 'start'));
    row.slice(1).forEach((label, i) => {
      const x0 = 44 + i * 100;
      root.append(
        svg('line', { x1: x0, y1: y, x2: x0 + 80, y2: y, class: 'check-picture-line' }),
        svg('path', { d: `M ${x0 + 80} ${y - 5} L ${x0 + 90} ${y} L ${x0 + 80} ${y + 5} Z`, class: 'check-picture-head' }),
        text(x0 + 45, y - 8, `${i + 1}. ${label}`),
      );
    });
  });
  return root;
}

/** Three nested rings seen from the side; the middle one tilted by `middleDeg`. */
function gimbal(order: string, middleDeg: number, alt: string): SVGSVGElement {
  const root = frame(alt);
  const cx = WIDTH - 70, cy = HEIGHT / 2;
  const tilt = Math.abs(Math.cos((middleDeg * Math.PI) / 180));
  root.append(
    svg('ellipse', { cx, cy, rx: 54, ry: 54, class: 'check-picture-ring' }),
    svg('ellipse', { cx, cy, rx: 42, ry: Math.max(4, 42 * tilt), class: 'check-picture-ring is-middle' }),
    svg('ellipse', { cx, cy, rx: 30, ry: 30, class: 'check-picture-ring' }),
    text(6, 30, t('checkItem.ring', { ring: '0', axis: order[0]! }), 'start'),
    text(6, 64, t('checkItem.ring', { ring: '1', axis: order[1]!, angle: `${formatNumber(middleDeg)}°` }), 'start'),
    text(6, 98, t('checkItem.ring', { ring: '2', axis: order[2]! }), 'start'),
  );
  return root;
}

/** A circle standing for the unit quaternions, with labelled points on it. */
function circle(points: readonly { label: string; angleDeg: number }[], alt: string): SVGSVGElement {
  const root = frame(alt);
  const cx = WIDTH / 2, cy = HEIGHT / 2, r = 46;
  root.append(svg('circle', { cx, cy, r, class: 'check-picture-ring' }), svg('circle', { cx, cy, r: 2, class: 'check-picture-head' }));
  for (const p of points) {
    const a = (p.angleDeg * Math.PI) / 180;
    const x = cx + r * Math.cos(a), y = cy - r * Math.sin(a);
    root.append(svg('circle', { cx: x, cy: y, r: 5, class: 'check-picture-dot' }), text(cx + (r + 18) * Math.cos(a), cy - (r + 14) * Math.sin(a) + 5, p.label));
  }
  return root;
}

/** Keys joined by a path that bends at each of them. */
function keys(labels: readonly string[], alt: string): SVGSVGElement {
  const root = frame(alt);
  const step = (WIDTH - 60) / Math.max(1, labels.length - 1);
  const at = (i: number) => ({ x: 30 + i * step, y: i % 2 === 0 ? 80 : 40 });
  const d = labels.map((_, i) => `${i === 0 ? 'M' : 'L'} ${at(i).x} ${at(i).y}`).join(' ');
  root.append(svg('path', { d, class: 'check-picture-line', fill: 'none' }));
  labels.forEach((label, i) => {
    const { x, y } = at(i);
    root.append(svg('circle', { cx: x, cy: y, r: 5, class: 'check-picture-dot' }), text(x, i % 2 === 0 ? y + 22 : y - 12, label));
  });
  return root;
}

export function drawPicture(picture: Picture): SVGSVGElement {
  switch (picture.kind) {
    case 'turns': return turns(picture.rows, picture.alt);
    case 'gimbal': return gimbal(picture.order, picture.middleDeg, picture.alt);
    case 'circle': return circle(picture.points, picture.alt);
    case 'keys': return keys(picture.labels, picture.alt);
  }
}
