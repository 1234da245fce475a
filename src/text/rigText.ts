// The gimbal rig in words: the texts the rig view, its aria-label, the rig panel and the
// keyframe editor share, so a lock reads the same everywhere. Angles are DEGREES.
import { t } from '../i18n';
import { isProperEuler, type EulerFrame, type EulerOrder } from '../math';
import { WITHHELD_TEXT } from '../model/lessonSession';
import { ANGLE_NAMES, AXIS_NAMES, type RingSpec } from '../model/rigRings';
import { LOST_AXIS_TURN_DEG } from '../model/lockGauge';
import type { LostAxisTurn, OrderChange, RigState } from '../model/rigState';
import { fmt } from './format';

/** The lock gauge as a percentage: 100% for perpendicular ring axes, 0% in lock. */
export function formatSpan(span: number): string {
  const percent = span * 100;
  return t('rig.percent', { value: percent >= 10 || percent === 0 ? fmt(percent, 0) : fmt(percent, 1) });
}

export function combinationText(combination: 'a+c' | 'a-c'): string {
  return combination === 'a+c' ? 'a + c' : 'a − c';
}

/** "a, about x (outer ring)" for ring k. */
export function ringCaption(rings: RigState['rings'], k: 0 | 1 | 2): string {
  const ring = rings[k];
  return t('rig.ringCaption', { angle: ANGLE_NAMES[ring.angle], axis: AXIS_NAMES[ring.axis], ring: String(k) });
}

/** The formula and one sentence per ring saying which rotation it performs. */
export function ringRoles(order: EulerOrder, frame: EulerFrame): { formula: string; rings: [string, string, string] } {
  const [p, q, r] = [...order].map((ch) => ch.toLowerCase()) as [string, string, string];
  if (frame === 'intrinsic') {
    return {
      formula: t('rig.roles.intrinsic', { order, p, q, r }),
      rings: [t('rig.roles.intrinsic.outer', { p }), t('rig.roles.intrinsic.middle', { q }), t('rig.roles.intrinsic.inner', { r })],
    };
  }
  return {
    formula: t('rig.roles.extrinsic', { order, p, q, r, reversed: `${r.toUpperCase()}${q.toUpperCase()}${p.toUpperCase()}` }),
    rings: [t('rig.roles.extrinsic.outer', { r }), t('rig.roles.extrinsic.middle', { q }), t('rig.roles.extrinsic.inner', { p })],
  };
}

/** The singular middle angle(s) in words, for hints. */
export function singularText(order: EulerOrder): string {
  return isProperEuler(order) ? t('rig.singularProper') : 'b = ±90°';
}

/**
 * "only a + c is determined", or — while a lesson's question asks which combination survives
 * (`held`) — the same sentence without the answer.
 */
export function survivorText(combination: 'a+c' | 'a-c', held = false): string {
  return held ? t('rig.survivorHeld', { withheld: WITHHELD_TEXT }) : t('rig.survivor', { combination: combinationText(combination) });
}

/** The sentence shown when the rig is locked, or null. */
export function lockMessage(state: RigState, held = false): string | null {
  if (!state.locked) return null;
  return t('rig.lockMessage', { survivor: survivorText(state.measure.combination, held) });
}

/** Which rings light up in lock, in words. */
export function lockedRingsText(state: RigState): string {
  const [outer, , inner] = state.rings;
  const name = (ring: RingSpec) => t('rig.ringName', { angle: ANGLE_NAMES[ring.angle], axis: AXIS_NAMES[ring.axis] });
  return t('rig.lockedRings', { outer: name(outer), inner: name(inner) });
}

/** The rig view's aria-label: order, frame, angles and lock state in words. */
export function describeRig(state: RigState, held = false, anglesHeld = false): string {
  const parts = ([0, 1, 2] as const).map((k) => {
    const ring = state.rings[k];
    const value = anglesHeld ? `? (${WITHHELD_TEXT})` : `${fmt(state.angles[ring.angle], 1)}°`;
    return t('rig.describe.ring', { angle: ANGLE_NAMES[ring.angle], value, axis: AXIS_NAMES[ring.axis], ring: String(k) });
  });
  const lock = state.locked
    ? t('rig.describe.locked', { survivor: survivorText(state.measure.combination, held) })
    : t('rig.describe.free', { span: formatSpan(state.measure.span) });
  return t('rig.describe', { frame: state.frame, order: state.order, parts: parts.join(', '), lock });
}

/** What changing the order did, in words: always the first sentence, the lock crossings after it. */
export function orderChangeText(frame: EulerFrame, order: EulerOrder, change: OrderChange, held = false): { text: string; crossesLock: boolean } {
  const crossed: string[] = change.keys.map(({ index, locked }) =>
    locked ? t('rig.order.keyLocked', { n: index + 1 }) : t('rig.order.keyFree', { n: index + 1 }),
  );
  if (change.rig === 'locked') crossed.unshift(t('rig.order.rigLocked', { survivor: survivorText(change.combination, held) }));
  if (change.rig === 'unlocked') crossed.unshift(t('rig.order.rigFree'));
  const text = t('rig.order.same', { frame, order }) + (crossed.length ? ` ${t('rig.order.crosses', { crossed: crossed.join('; ') })}` : '');
  return { text, crossesLock: crossed.length > 0 };
}

/** The result of "try to turn about the lost axis", in words. */
export function lostAxisTurnText(turn: LostAxisTurn, locked: boolean): string {
  const swings = ([0, 1, 2] as const).map((i) => {
    const change = turn.swings[i];
    return `${ANGLE_NAMES[i]} ${change >= 0.05 ? '+' : ''}${fmt(change, 1)}°`;
  });
  const ratio = turn.ringToBodyRate;
  return t('rig.lostAxis', {
    degrees: LOST_AXIS_TURN_DEG, locked: locked ? 'yes' : 'no', swings: swings.join(', '),
    ratio: ratio < 10 ? fmt(ratio, 1) : String(Math.round(ratio)), blowUp: ratio > 20 ? 'yes' : 'no',
  });
}
