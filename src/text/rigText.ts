// The gimbal rig in words: the texts the rig view, its aria-label, the rig panel and the
// keyframe editor share, so a lock reads the same everywhere. Angles are DEGREES.
import { isProperEuler, type EulerFrame, type EulerOrder } from '../math';
import { WITHHELD_TEXT } from '../model/lessonSession';
import { ANGLE_NAMES, AXIS_NAMES, RING_NAMES, type RingSpec } from '../model/rigRings';
import { LOST_AXIS_TURN_DEG } from '../model/lockGauge';
import type { LostAxisTurn, OrderChange, RigState } from '../model/rigState';
import { fmt } from './format';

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

/**
 * "only a + c is determined", or — while a lesson's question asks which combination survives
 * (`held`) — the same sentence without the answer.
 */
export function survivorText(combination: 'a+c' | 'a-c', held = false): string {
  return held ? `only one combination of a and c is determined (which one? ${WITHHELD_TEXT})` : `only ${combinationText(combination)} is determined`;
}

/** The sentence shown when the rig is locked, or null. */
export function lockMessage(state: RigState, held = false): string | null {
  if (!state.locked) return null;
  return `Gimbal lock: ${survivorText(state.measure.combination, held)} — 3 degrees of freedom became 2.`;
}

/** Which rings light up in lock, in words. */
export function lockedRingsText(state: RigState): string {
  const [outer, , inner] = state.rings;
  const name = (ring: RingSpec) => `${ANGLE_NAMES[ring.angle]}, about ${AXIS_NAMES[ring.axis]}`;
  return `The outer ring (${name(outer)}) and the inner ring (${name(inner)}) now turn the body about the same axis; no ring can turn it about the lost axis.`;
}

/** The rig view's aria-label: order, frame, angles and lock state in words. */
export function describeRig(state: RigState, held = false, anglesHeld = false): string {
  const parts = ([0, 1, 2] as const).map((k) => {
    const ring = state.rings[k];
    const value = anglesHeld ? `? (${WITHHELD_TEXT})` : `${fmt(state.angles[ring.angle], 1)}°`;
    return `${ANGLE_NAMES[ring.angle]} = ${value} about ${AXIS_NAMES[ring.axis]} (${RING_NAMES[k]} ring)`;
  });
  const lock = state.locked
    ? `gimbal locked: ${survivorText(state.measure.combination, held)}, 3 degrees of freedom became 2`
    : `not locked, lock gauge ${formatSpan(state.measure.span)}`;
  return `Gimbal rig, ${state.frame} ${state.order}: ${parts.join(', ')}; ${lock}.`;
}

/** What changing the order did, in words: always the first sentence, the lock crossings after it. */
export function orderChangeText(frame: EulerFrame, order: EulerOrder, change: OrderChange, held = false): { text: string; crossesLock: boolean } {
  const crossed: string[] = change.keys.map(({ index, locked }) =>
    locked
      ? `keyframe ${index + 1} is at gimbal lock in this order (its third angle is set to 0)`
      : `keyframe ${index + 1} is no longer at gimbal lock`,
  );
  if (change.rig === 'locked') crossed.unshift(`the rig is now locked: ${survivorText(change.combination, held)}`);
  if (change.rig === 'unlocked') crossed.unshift('the rig is out of gimbal lock: all three angles are determined again');
  const text = `Same orientations, angles recomputed for ${frame} ${order}.` + (crossed.length ? ` This crosses a lock: ${crossed.join('; ')}.` : '');
  return { text, crossesLock: crossed.length > 0 };
}

/** The result of "try to turn about the lost axis", in words. */
export function lostAxisTurnText(turn: LostAxisTurn, locked: boolean): string {
  const swings = ([0, 1, 2] as const).map((i) => {
    const change = turn.swings[i];
    return `${ANGLE_NAMES[i]} ${change >= 0.05 ? '+' : ''}${fmt(change, 1)}°`;
  });
  const ratio = turn.ringToBodyRate;
  return (
    `Turning the body ${LOST_AXIS_TURN_DEG}° about the ${locked ? 'lost axis' : 'weakest direction'} moved the angles by ${swings.join(', ')}. ` +
    `At the fastest moment a ring turned ${ratio < 10 ? ratio.toFixed(1) : Math.round(ratio)} times as fast as the body` +
    (ratio > 20 ? ': the Euler rates blow up, the rings jump.' : '.')
  );
}
