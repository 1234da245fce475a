// What the gimbal rig shows at the playhead, in numbers and in words: the angles exactly as
// window.gimbalLab.getState().gimbal reports them (gimbalAt), the lock gauge, and the texts
// the rig view, its aria-label and the rig panel share. Angles here are DEGREES.
import type { EulerFrame, EulerOrder, Vec3 } from '../math';
import { isProperEuler } from '../math';
import { lockMeasure, type LockMeasure } from './lockGauge';
import { ANGLE_NAMES, AXIS_NAMES, RING_NAMES, ringSequence, type RingSpec } from './rigRings';
import { DEG, type Degrees3, type Scene } from './scene';
import { gimbalAt } from './sampling';

export interface RigState {
  readonly order: EulerOrder;
  readonly frame: EulerFrame;
  /** Degrees, as getState().gimbal.angles. */
  readonly angles: Degrees3;
  readonly locked: boolean;
  readonly measure: LockMeasure;
  /** Outer, middle, inner. */
  readonly rings: readonly [RingSpec, RingSpec, RingSpec];
}

export function rigState(scene: Scene, time: number): RigState {
  return rigStateOf(scene.order, scene.frame, gimbalAt(scene, time));
}

export function rigStateOf(order: EulerOrder, frame: EulerFrame, gimbal: { angles: Degrees3; locked: boolean }): RigState {
  const { angles, locked } = gimbal;
  return {
    order,
    frame,
    angles,
    locked,
    measure: lockMeasure([angles[0] * DEG, angles[1] * DEG, angles[2] * DEG], order, frame),
    rings: ringSequence(order, frame),
  };
}

/** A degree value for reading: one decimal, a true minus sign, no "−0.0". */
export function formatDegrees(value: number, decimals = 1): string {
  const rounded = Number(value.toFixed(decimals));
  const text = Math.abs(rounded).toFixed(decimals);
  return rounded < 0 ? `−${text}` : text;
}

/** The lock gauge as a percentage: 100% for perpendicular ring axes, 0% in lock. */
export function formatSpan(span: number): string {
  const percent = span * 100;
  return `${percent >= 10 || percent === 0 ? percent.toFixed(0) : percent.toFixed(1)}%`;
}

export function combinationText(combination: 'a+c' | 'a-c'): string {
  return combination === 'a+c' ? 'a + c' : 'a − c';
}

/** "a, about x (outer ring)" for ring k. */
export function ringCaption(rings: RigState['rings'], k: 0 | 1 | 2): string {
  const ring = rings[k];
  return `${ANGLE_NAMES[ring.angle]} about ${AXIS_NAMES[ring.axis]} (${RING_NAMES[k]} ring)`;
}

/** The ring that carries angle index i. */
export function ringOfAngle(rings: RigState['rings'], angle: 0 | 1 | 2): 0 | 1 | 2 {
  return rings.findIndex((r) => r.angle === angle) as 0 | 1 | 2;
}

/** The formula and one sentence per ring saying which rotation it performs. */
export function ringRoles(order: EulerOrder, frame: EulerFrame): { formula: string; rings: [string, string, string] } {
  const [p, q, r] = [...order].map((ch) => ch.toLowerCase()) as [string, string, string];
  if (frame === 'intrinsic') {
    return {
      formula: `Intrinsic ${order}: M = R${p}(a)·R${q}(b)·R${r}(c), each turn about the axes as the turns before it left them.`,
      rings: [
        `Outer ring: a about ${p}, fixed in the world.`,
        `Middle ring: b about ${q}, carried by the outer ring (${q} after the a turn).`,
        `Inner ring: c about ${r}, carried by both (${r} after the a and b turns); the body rides on it.`,
      ],
    };
  }
  return {
    formula:
      `Extrinsic ${order}: M = R${r}(c)·R${q}(b)·R${p}(a), turns about the fixed world axes ${p}, then ${q}, then ${r}. ` +
      `That equals intrinsic ${r.toUpperCase()}${q.toUpperCase()}${p.toUpperCase()} with the angles reversed, so the rig nests them the other way round.`,
    rings: [
      `Outer ring: c about world ${r}, the last rotation applied.`,
      `Middle ring: b about ${q}, carried by the outer ring.`,
      `Inner ring: a about ${p}, carried by both: the first rotation applied sits next to the body.`,
    ],
  };
}

/** The singular middle angle(s) in words, for hints. */
export function singularText(order: EulerOrder): string {
  return isProperEuler(order) ? 'b = 0° or b = 180°' : 'b = ±90°';
}

/** The sentence shown when the rig is locked, or null. */
export function lockMessage(state: RigState): string | null {
  if (!state.locked) return null;
  return `Gimbal lock: only ${combinationText(state.measure.combination)} is determined — 3 degrees of freedom became 2.`;
}

/** Which rings light up in lock, in words. */
export function lockedRingsText(state: RigState): string {
  const [outer, , inner] = state.rings;
  const name = (ring: RingSpec) => `${ANGLE_NAMES[ring.angle]}, about ${AXIS_NAMES[ring.axis]}`;
  return `The outer ring (${name(outer)}) and the inner ring (${name(inner)}) now turn the body about the same axis; no ring can turn it about the lost axis.`;
}

/** The rig view's aria-label: order, frame, angles and lock state in words. */
export function describeRig(state: RigState): string {
  const parts = ([0, 1, 2] as const).map((k) => {
    const ring = state.rings[k];
    return `${ANGLE_NAMES[ring.angle]} = ${formatDegrees(state.angles[ring.angle])}° about ${AXIS_NAMES[ring.axis]} (${RING_NAMES[k]} ring)`;
  });
  const lock = state.locked
    ? `gimbal locked: only ${combinationText(state.measure.combination)} is determined, 3 degrees of freedom became 2`
    : `not locked, lock gauge ${formatSpan(state.measure.span)}`;
  return `Gimbal rig, ${state.frame} ${state.order}: ${parts.join(', ')}; ${lock}.`;
}

export function formatVector(v: Vec3, decimals = 2): string {
  return `(${[v.x, v.y, v.z].map((c) => formatDegrees(c, decimals)).join(', ')})`;
}
