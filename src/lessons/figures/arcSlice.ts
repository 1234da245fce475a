// SLERP in the one plane where it happens: the 2-D slice of R⁴ through the origin, q₀ and q₁
// (keys 1 and 2 of the scene). The unit circle is that plane's cut of S³; SLERP walks its arc
// at an even pace, LERP the chord (off the sphere), NLERP the chord's points pushed back out
// (unevenly). u moves with a slider or by dragging the violet point; a toggle takes −q₁, the
// same orientation on the other side, to switch between the long and the short arc.
import { dot, negate, type Quat } from '../../math';
import { t } from '../../i18n';
import { button, el, setText, svg } from '../../dom/el';
import type { AppState } from '../../model/store';
import { fmt } from '../../text/format';
import type { LessonWidget } from '../types';

const SIZE = 200;
const C = SIZE / 2;
const R = 70;

/** q₀, q₁ and the blends at u in the slice's coordinates: q₀ = (1, 0), q₁ = (cos φ, sin φ). */
export function slice(q0: Quat, q1: Quat, u: number): { phi: number; slerp: [number, number]; lerp: [number, number]; nlerpAngle: number } | null {
  const d = Math.max(-1, Math.min(1, dot(q0, q1)));
  const phi = Math.acos(d);
  if (Math.sin(phi) < 1e-6) return null;
  const lerp: [number, number] = [(1 - u) + u * Math.cos(phi), u * Math.sin(phi)];
  return { phi, slerp: [Math.cos(u * phi), Math.sin(u * phi)], lerp, nlerpAngle: Math.atan2(lerp[1], lerp[0]) };
}

const at = (x: number, y: number) => ({ x: C + R * x, y: C - R * y });

export function arcSliceWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure arc-slice');
  const caption = el('figcaption');
  caption.id = 'arc-slice-caption';
  caption.setAttribute('aria-live', 'polite');
  const control = el('label', 'lesson-slider');
  const slider = el('input');
  slider.type = 'range';
  slider.min = '0';
  slider.max = '1';
  slider.step = '0.01';
  slider.value = '0.4';
  control.append(document.createTextNode('u '), slider);
  let flipped = false;
  const toggle = button(t('figure.slice.flip'), () => {
    flipped = !flipped;
    toggle.setAttribute('aria-pressed', String(flipped));
    draw();
  }, { pressed: false });
  const picture = svg('svg', { viewBox: `0 0 ${SIZE} ${SIZE}`, class: 'lesson-svg arc-slice-svg', role: 'img', 'aria-labelledby': caption.id });
  const circle = svg('circle', { cx: C, cy: C, r: R, class: 'svg-arc-other' });
  const arc = svg('path', { class: 'svg-arc' });
  const chord = svg('line', { class: 'svg-chord' });
  const radius = svg('line', { x1: C, y1: C, class: 'svg-ray svg-ray-far' });
  const lerpDot = svg('circle', { r: 4.5, class: 'svg-lerp' });
  const nlerpDot = svg('circle', { r: 4, class: 'svg-point-far' });
  const slerpDot = svg('circle', { r: 6, class: 'svg-slerp' });
  const label = (text: string) => {
    const node = svg('text', { class: 'svg-label svg-small', 'text-anchor': 'middle' });
    node.textContent = text;
    return node;
  };
  const q0Label = label('q₀');
  const q1Label = label('q₁');
  const minusLabel = label('−q₁');
  const q0Dot = svg('circle', { r: 3.5, class: 'svg-point' });
  const q1Dot = svg('circle', { r: 3.5, class: 'svg-point' });
  const minusDot = svg('circle', { r: 3.5, class: 'svg-point-far' });
  picture.append(circle, svg('circle', { cx: C, cy: C, r: 2, class: 'svg-point' }), arc, chord, radius, q0Dot, q1Dot, minusDot, q0Label, q1Label, minusLabel, lerpDot, nlerpDot, slerpDot);
  const actions = el('div', 'guess-actions');
  actions.append(toggle);
  element.append(control, actions, picture, caption);

  let keys: [Quat, Quat] | null = null;
  const move = (node: SVGElement, p: { x: number; y: number }, dx = 0, dy = 0) => {
    if (node instanceof SVGTextElement) {
      node.setAttribute('x', String(p.x + dx));
      node.setAttribute('y', String(p.y + dy));
    } else {
      node.setAttribute('cx', String(p.x));
      node.setAttribute('cy', String(p.y));
    }
  };
  function draw(): void {
    if (!keys) return;
    const u = Number(slider.value);
    const target = flipped ? negate(keys[1]) : keys[1];
    const s = slice(keys[0], target, u);
    if (!s) {
      setText(caption, t('figure.slice.same'));
      return;
    }
    const end = at(Math.cos(s.phi), Math.sin(s.phi));
    const start = at(1, 0);
    arc.setAttribute('d', `M ${start.x} ${start.y} A ${R} ${R} 0 ${s.phi > Math.PI ? 1 : 0} 0 ${end.x} ${end.y}`);
    chord.setAttribute('x1', String(start.x));
    chord.setAttribute('y1', String(start.y));
    chord.setAttribute('x2', String(end.x));
    chord.setAttribute('y2', String(end.y));
    const sp = at(...s.slerp);
    radius.setAttribute('x2', String(sp.x));
    radius.setAttribute('y2', String(sp.y));
    move(q0Dot, start);
    move(q0Label, at(1.22, 0), 0, 4);
    move(flipped ? minusDot : q1Dot, end);
    move(flipped ? q1Dot : minusDot, at(-Math.cos(s.phi), -Math.sin(s.phi)));
    move(flipped ? minusLabel : q1Label, at(1.22 * Math.cos(s.phi), 1.22 * Math.sin(s.phi)), 0, 4);
    move(flipped ? q1Label : minusLabel, at(-1.22 * Math.cos(s.phi), -1.22 * Math.sin(s.phi)), 0, 4);
    move(slerpDot, sp);
    move(lerpDot, at(...s.lerp));
    move(nlerpDot, at(Math.cos(s.nlerpAngle), Math.sin(s.nlerpAngle)));
    const deg = (r: number) => fmt((r * 180) / Math.PI, 0);
    const q = flipped ? '−q₁' : 'q₁';
    const which = Math.cos(s.phi) < 0
      ? t('figure.slice.long', { q, phi: deg(s.phi), other: flipped ? 'q₁' : '−q₁' })
      : t('figure.slice.short', { q, phi: deg(s.phi) });
    const off = Math.hypot(...s.lerp);
    setText(caption, t('figure.slice.caption', { q, which, u: fmt(u, 2), along: deg(u * s.phi), off: fmt(off, 2), nlerp: deg(s.nlerpAngle) }));
  }
  slider.addEventListener('input', draw);
  let dragging = false;
  const follow = (event: PointerEvent) => {
    if (!keys) return;
    const box = picture.getBoundingClientRect();
    if (box.width === 0) return;
    const x = ((event.clientX - box.left) / box.width) * SIZE - C;
    const y = C - ((event.clientY - box.top) / box.height) * SIZE;
    const s = slice(keys[0], flipped ? negate(keys[1]) : keys[1], 0);
    if (!s) return;
    const angle = (Math.atan2(y, x) + 2 * Math.PI) % (2 * Math.PI);
    slider.value = String(Math.max(0, Math.min(1, angle / s.phi)).toFixed(2));
    draw();
  };
  slerpDot.addEventListener('pointerdown', (event) => {
    dragging = true;
    picture.setPointerCapture?.(event.pointerId);
    if (event.cancelable) event.preventDefault();
  });
  picture.addEventListener('pointermove', (event) => dragging && follow(event));
  const stop = () => (dragging = false);
  picture.addEventListener('pointerup', stop);
  picture.addEventListener('pointercancel', stop);

  let shown: unknown = null;
  return {
    element,
    update(state: AppState) {
      const [a, b] = state.scene.keyframes;
      if (!a || !b || state.scene === shown) return;
      shown = state.scene;
      keys = [a.q, b.q];
      draw();
    },
  };
}
