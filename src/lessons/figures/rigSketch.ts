// A small gimbal rig beside the lock matrix: the three rings drawn flat (an SVG projection from
// the rig view's own camera direction), posed at the angles the matrix shows, with each ring's
// axis and the angle between the outer and inner axes. Three sliders set a, b, c on the key the
// rig edits (commands.setRigAngle, like the Rig panel), so the matrix and this sketch move
// together; at the singular middle angle the outer and inner axes fall onto one line, drawn in
// the lock colour, and the lost axis appears. It states the angles and, in lock, which
// combination survives; while a question asks for it the drawing stays and the words hold it back.
import { rotate, type EulerFrame, type EulerOrder, type Vec3 } from '../../math';
import { t } from '../../i18n';
import { el, setText, svg } from '../../dom/el';
import type { Commands } from '../../model/commands';
import { angleRange } from '../../model/angleRange';
import { lockMeasure } from '../../model/lockGauge';
import { ANGLE_NAMES, AXIS_NAMES, ringOrientations, ringSequence, unitAxis } from '../../model/rigRings';
import { gimbalAt } from '../../model/sampling';
import { DEG, type Degrees3 } from '../../model/scene';
import { isWithheld } from '../../model/lessonSession';
import type { AppState } from '../../model/store';
import { combinationText } from '../../text/rigText';
import { fmt } from '../../text/format';
import { axisVar, cssVar } from '../../theme';
import type { LessonWidget, WidgetContext } from '../types';

const SIZE = 220;
const C = SIZE / 2;
/** Pixels per rig unit: the outer ring (radius 2.05, as in the 3-D rig) with room for its axis. */
const SCALE = 36;
const RADII = [2.05, 1.7, 1.35] as const;
/** How far each ring's axis line reaches past its hoop, rig units. */
const AXIS_REACH = 0.45;
const SEGMENTS = 72;
/** Outer and inner axes closer than this (degrees) are drawn as aligned: the lock. */
const ALIGNED_DEG = 0.5;

/** The rig view's default camera direction (rigLayout.ts RIG_CAMERA_POSITION), z up. */
const EYE = normalize({ x: 3.4, y: -5.85, z: 3.0 });
const RIGHT = normalize(cross({ x: 0, y: 0, z: 1 }, EYE));
const UP = cross(EYE, RIGHT);

function normalize(v: Vec3): Vec3 {
  const n = Math.hypot(v.x, v.y, v.z);
  return { x: v.x / n, y: v.y / n, z: v.z / n };
}
function cross(a: Vec3, b: Vec3): Vec3 {
  return { x: a.y * b.z - a.z * b.y, y: a.z * b.x - a.x * b.z, z: a.x * b.y - a.y * b.x };
}
const dot = (a: Vec3, b: Vec3): number => a.x * b.x + a.y * b.y + a.z * b.z;
const scaled = (v: Vec3, s: number): Vec3 => ({ x: v.x * s, y: v.y * s, z: v.z * s });

/** A world point on the page: x right, y down; depth > 0 is towards the viewer. */
export function project(p: Vec3): { x: number; y: number; depth: number } {
  return { x: C + SCALE * dot(p, RIGHT), y: C - SCALE * dot(p, UP), depth: dot(p, EYE) };
}

export interface SketchRing {
  /** The world axis the ring turns about (unit). */
  readonly axis: Vec3;
  /** The axis letter ('x', 'y', 'z') and which angle ('a', 'b', 'c') the ring carries. */
  readonly axisName: string;
  readonly angleName: string;
  /** The hoop's points in the world, SEGMENTS + 1 of them (closed). */
  readonly hoop: readonly Vec3[];
}

export interface Sketch {
  /** Outer, middle, inner. */
  readonly rings: readonly [SketchRing, SketchRing, SketchRing];
  /** The angle between the outer and inner rings' axes as lines (0° at the lock), degrees. */
  readonly gapDeg: number;
  readonly aligned: boolean;
  /** u_outer · u_inner: +1 (same way) or −1 (opposite) in lock. */
  readonly alignment: number;
  /** The direction no ring turns the body about well (the lost axis in lock). */
  readonly weakAxis: Vec3;
}

/** The rig's rings, axes and lock for angles in degrees: what the sketch draws. */
export function sketchOf(angles: Degrees3, order: EulerOrder, frame: EulerFrame): Sketch {
  const radians = [angles[0] * DEG, angles[1] * DEG, angles[2] * DEG] as const;
  const specs = ringSequence(order, frame);
  const worlds = ringOrientations(radians, order, frame);
  const rings = specs.map((spec, k) => {
    const q = worlds[k]!;
    const axis = rotate(q, unitAxis(spec.axis));
    // The hoop lies across its normal: its circle is spanned by the ring's own axis and the third direction.
    const normal = rotate(q, unitAxis(spec.hoopNormal));
    const across = cross(normal, axis);
    const hoop = Array.from({ length: SEGMENTS + 1 }, (_, i) => {
      const t = (2 * Math.PI * i) / SEGMENTS;
      const r = RADII[k]!;
      return { x: r * (axis.x * Math.cos(t) + across.x * Math.sin(t)), y: r * (axis.y * Math.cos(t) + across.y * Math.sin(t)), z: r * (axis.z * Math.cos(t) + across.z * Math.sin(t)) };
    });
    return { axis, axisName: AXIS_NAMES[spec.axis], angleName: ANGLE_NAMES[spec.angle], hoop };
  }) as unknown as [SketchRing, SketchRing, SketchRing];
  const measure = lockMeasure(radians, order, frame);
  const s = Math.max(-1, Math.min(1, Math.abs(dot(rings[0].axis, rings[2].axis))));
  // acos loses accuracy near 1; the chord between the unit axes keeps it.
  const sign = dot(rings[0].axis, rings[2].axis) < 0 ? -1 : 1;
  const chord = Math.hypot(rings[0].axis.x - sign * rings[2].axis.x, rings[0].axis.y - sign * rings[2].axis.y, rings[0].axis.z - sign * rings[2].axis.z);
  const gapDeg = s > 0.9 ? (2 * Math.asin(Math.min(1, chord / 2))) / DEG : Math.acos(s) / DEG;
  return { rings, gapDeg, aligned: gapDeg < ALIGNED_DEG, alignment: measure.alignment, weakAxis: measure.weakAxis };
}

/**
 * A hoop as SVG paths: its part well behind the centre (drawn faint and dashed) and the rest. A hoop
 * seen nearly face-on has no part well behind, and is drawn whole.
 */
function hoopPaths(hoop: readonly Vec3[], radius: number): { front: string; back: string } {
  let front = '';
  let back = '';
  for (let i = 1; i < hoop.length; i++) {
    const a = project(hoop[i - 1]!);
    const b = project(hoop[i]!);
    const segment = `M${a.x.toFixed(1)} ${a.y.toFixed(1)}L${b.x.toFixed(1)} ${b.y.toFixed(1)}`;
    if (a.depth + b.depth >= -0.6 * radius) front += segment;
    else back += segment;
  }
  return { front, back };
}

/** The sketch in words: the text alternative and the caption under it. */
export function sketchText(sketch: Sketch, angles: Degrees3, order: EulerOrder, frame: EulerFrame, held = false): string {
  const rings = sketch.rings.map((r, k) => t('figure.rigSketch.ring', { ring: String(k), angle: r.angleName, axis: r.axisName })).join(', ');
  const pose = t('figure.pose', { frame, order, a: fmt(angles[0], 1), b: fmt(angles[1], 1), c: fmt(angles[2], 1) });
  if (sketch.aligned && held) return t('figure.rigSketch.held', { pose, rings, withheld: t('withheld.text') });
  if (sketch.aligned) {
    const combination = sketch.alignment > 0 ? 'a+c' : 'a-c';
    return t('figure.rigSketch.locked', { pose, rings, same: sketch.alignment > 0 ? 'yes' : 'no', combination: combinationText(combination) });
  }
  return t('figure.rigSketch.free', { pose, rings, gap: fmt(sketch.gapDeg, 1) });
}

let sketches = 0;

export function rigSketchWidget(context: WidgetContext): LessonWidget {
  const id = ++sketches;
  const element = el('figure', 'lesson-figure rig-sketch');
  const caption = el('figcaption');
  caption.id = `rig-sketch-caption-${id}`;
  const picture = svg('svg', { viewBox: `0 0 ${SIZE} ${SIZE}`, class: 'lesson-svg rig-sketch-svg', role: 'img', 'aria-labelledby': caption.id });
  const backs = [0, 1, 2].map(() => svg('path', { class: 'rig-sketch-hoop is-back', fill: 'none' }));
  const fronts = [0, 1, 2].map(() => svg('path', { class: 'rig-sketch-hoop', fill: 'none' }));
  // Under a locked hoop, a dark casing: the lock yellow alone is faint on a light panel.
  const casings = [0, 1, 2].map(() => svg('path', { class: 'rig-sketch-casing', fill: 'none' }));
  const axes = [0, 1, 2].map(() => svg('line', { class: 'rig-sketch-axis', 'stroke-linecap': 'round' }));
  const tags = [0, 1, 2].map(() => svg('text', { class: 'svg-label svg-small rig-sketch-tag', 'text-anchor': 'middle' }));
  const lost = svg('line', { class: 'rig-sketch-lost', 'marker-start': `url(#rig-sketch-head-${id})`, 'marker-end': `url(#rig-sketch-head-${id})` });
  const defs = svg('defs');
  const marker = svg('marker', { id: `rig-sketch-head-${id}`, viewBox: '0 0 10 10', refX: 5, refY: 5, markerWidth: 5, markerHeight: 5, orient: 'auto-start-reverse' });
  marker.append(svg('path', { d: 'M0 0L10 5L0 10Z', class: 'rig-sketch-lost-head' }));
  defs.append(marker);
  const gap = svg('text', { x: 8, y: SIZE - 9, class: 'svg-label rig-sketch-gap' });
  const badge = svg('rect', { x: 2, y: SIZE - 26, height: 23, rx: 4, class: 'rig-sketch-badge' });
  picture.append(defs, ...backs, ...axes, ...casings, ...fronts, lost, ...tags, badge, gap);

  // a, b, c sliders: keyboard-usable, each one undo step per press or drag (commands.setRigAngle).
  const controls = el('div', 'rig-sketch-controls');
  const sliders = ([0, 1, 2] as const).map((i) => {
    const row = el('div', 'lesson-slider');
    const input = el('input');
    input.type = 'range';
    input.step = '5';
    input.id = `rig-sketch-${ANGLE_NAMES[i]}-${id}`;
    const label = el('label', undefined, ANGLE_NAMES[i]);
    label.htmlFor = input.id;
    // The value beside the slider, outside its label: the slider's name stays "a", its value is its own.
    const value = el('output', 'rig-sketch-value');
    value.setAttribute('for', input.id);
    value.setAttribute('aria-hidden', 'true');
    row.append(label, input, value);
    let gesture: ReturnType<Commands['beginGesture']> | null = null;
    input.addEventListener('input', () => {
      gesture ??= context.commands.beginGesture();
      try {
        context.commands.setRigAngle(i, Number(input.value));
      } catch {
        // Refused (the key cannot take it): the slider goes back to what the rig shows on the next update.
      }
    });
    input.addEventListener('change', () => {
      if (gesture !== null) context.commands.endGesture(gesture);
      gesture = null;
    });
    controls.append(row);
    return { input, value };
  });
  element.append(picture, controls, caption);

  let shown = '';
  return {
    element,
    update(state: AppState) {
      const { scene, time } = state;
      const { angles } = gimbalAt(scene, time);
      // While a question asks which combination survives, the words keep it back; the drawing stays, to reason from.
      const held = isWithheld(state.session, 'lock-combination');
      const key = `${scene.order} ${scene.frame} ${angles.join(' ')} ${held}`;
      if (key === shown) return;
      shown = key;
      const sketch = sketchOf(angles, scene.order, scene.frame);
      const placed: { x: number; y: number }[] = [];
      sketch.rings.forEach((ring, k) => {
        const lit = sketch.aligned && k !== 1;
        const colour = lit ? cssVar('lock') : axisVar(ring.axisName as 'x' | 'y' | 'z');
        const { front, back } = hoopPaths(ring.hoop, RADII[k]!);
        fronts[k]!.setAttribute('d', front);
        backs[k]!.setAttribute('d', back);
        // Lines and words of the locked pair in the text colour: the yellow hoops mark the lock, and yellow words are faint on a light panel.
        const ink = lit ? cssVar('text') : colour;
        for (const node of [fronts[k]!, backs[k]!]) node.style.stroke = colour;
        axes[k]!.style.stroke = ink;
        fronts[k]!.classList.toggle('is-locked', lit);
        casings[k]!.setAttribute('d', lit ? front : '');
        const reach = RADII[0] + AXIS_REACH - 0.2 * k;
        const p = project(scaled(ring.axis, reach));
        const q = project(scaled(ring.axis, -reach));
        axes[k]!.setAttribute('x1', q.x.toFixed(1));
        axes[k]!.setAttribute('y1', q.y.toFixed(1));
        axes[k]!.setAttribute('x2', p.x.toFixed(1));
        axes[k]!.setAttribute('y2', p.y.toFixed(1));
        // The tag sits at one end of its axis, the end farther from the tags placed before (in lock two axes share a line).
        const spot = (e: { x: number; y: number }) => ({ x: Math.min(SIZE - 18, Math.max(18, e.x)), y: Math.min(SIZE - 30, Math.max(12, e.y + (e.y < C ? -4 : 12))) });
        const room = (e: { x: number; y: number }) => Math.min(Infinity, ...placed.map((o) => Math.hypot(o.x - e.x, o.y - e.y)));
        const [first, second] = [spot(p), spot(q)];
        const end = room(second) > room(first) + 1 ? second : first;
        placed.push(end);
        const tag = tags[k]!;
        tag.setAttribute('x', end.x.toFixed(1));
        tag.setAttribute('y', end.y.toFixed(1));
        tag.style.fill = ink;
        setText(tag, `${ring.angleName} (${ring.axisName})`);
      });
      lost.style.display = sketch.aligned ? '' : 'none';
      if (sketch.aligned) {
        const p = project(scaled(sketch.weakAxis, RADII[0] + 0.3));
        const q = project(scaled(sketch.weakAxis, -(RADII[0] + 0.3)));
        lost.setAttribute('x1', q.x.toFixed(1));
        lost.setAttribute('y1', q.y.toFixed(1));
        lost.setAttribute('x2', p.x.toFixed(1));
        lost.setAttribute('y2', p.y.toFixed(1));
      }
      const gapText = sketch.aligned ? t('figure.rigSketch.gapLocked') : t('figure.rigSketch.gap', { gap: fmt(sketch.gapDeg, 0) });
      setText(gap, gapText);
      gap.classList.toggle('is-locked', sketch.aligned);
      badge.style.display = sketch.aligned ? '' : 'none';
      // The text's own length once laid out; before that (a hidden panel) a width that fits it at 14px.
      // Words longer than the drawing is wide (a long language) are squeezed to fit it.
      gap.removeAttribute('textLength');
      gap.removeAttribute('lengthAdjust');
      const room = SIZE - 16;
      const measured = typeof gap.getComputedTextLength === 'function' ? gap.getComputedTextLength() : 0;
      if (measured > room) {
        gap.setAttribute('textLength', String(room));
        gap.setAttribute('lengthAdjust', 'spacingAndGlyphs');
      }
      const length = measured > 0 ? Math.min(measured, room) : Math.min(gapText.length * 7.6, room);
      badge.setAttribute('width', String(Math.round(length + 12)));
      sliders.forEach(({ input, value }, i) => {
        const range = angleRange(scene.order, i as 0 | 1 | 2);
        input.min = String(range.min);
        input.max = String(range.max);
        input.value = String(angles[i]);
        input.setAttribute('aria-valuetext', `${fmt(angles[i]!, 1)}°`);
        setText(value, `${fmt(angles[i]!, 0)}°`);
      });
      setText(caption, sketchText(sketch, angles, scene.order, scene.frame, held));
    },
  };
}
