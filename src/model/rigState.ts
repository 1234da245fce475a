// What the gimbal rig shows at the playhead, in numbers: the angles exactly as
// window.gimbalLab.getState().gimbal reports them (gimbalAt), the lock gauge and the rings.
// The words for all of it are in src/text/rigText.ts. Angles here are DEGREES.
import { toEuler, type EulerFrame, type EulerOrder } from '../math';
import { LOST_AXIS_TURN_DEG, lockMeasure, turnPath, type LockMeasure } from './lockGauge';
import { ringSequence, type RingSpec } from './rigRings';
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

/** The rig state of the last time asked about, per scene: the rig view, its keys, its drag and the Rig panel share it. */
const latest = new WeakMap<Scene, { readonly time: number; readonly rig: RigState }>();

export function rigState(scene: Scene, time: number): RigState {
  const cached = latest.get(scene);
  if (cached?.time === time) return cached.rig;
  const rig = rigStateOf(scene.order, scene.frame, gimbalAt(scene, time));
  latest.set(scene, { time, rig });
  return rig;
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

/** The ring that carries angle index i. */
export function ringOfAngle(rings: RigState['rings'], angle: 0 | 1 | 2): 0 | 1 | 2 {
  return rings.findIndex((r) => r.angle === angle) as 0 | 1 | 2;
}

/** Steps of the "turn about the lost axis" path: enough for a smooth 1.6 s animation. */
export const TURN_STEPS = 60;

export interface LostAxisTurn {
  /** The rig's angles (degrees) along the turn, start first. */
  readonly path: readonly Degrees3[];
  /** How much each angle changed from start to end, degrees. */
  readonly swings: Degrees3;
  /** The fastest ring rate along the way, as a multiple of the body's own rate. */
  readonly ringToBodyRate: number;
}

/**
 * Turns the body LOST_AXIS_TURN_DEG about the rig's weakest direction (the lost axis in
 * lock) and reports what the rings must do: in lock the rates blow up, the rings jump.
 */
export function lostAxisTurn(rig: RigState, steps = TURN_STEPS): LostAxisTurn {
  const start = [rig.angles[0] * DEG, rig.angles[1] * DEG, rig.angles[2] * DEG] as const;
  const radians = turnPath(start, rig.order, rig.frame, rig.measure.weakAxis, LOST_AXIS_TURN_DEG * DEG, steps);
  const path = radians.map((p) => [p[0] / DEG, p[1] / DEG, p[2] / DEG] as const);
  const first = path[0]!;
  const last = path[path.length - 1]!;
  let fastest = 0;
  for (let k = 1; k < path.length; k++) {
    for (const i of [0, 1, 2] as const) fastest = Math.max(fastest, Math.abs(path[k]![i] - path[k - 1]![i]));
  }
  return {
    path,
    swings: [last[0] - first[0], last[1] - first[1], last[2] - first[2]],
    ringToBodyRate: fastest / (LOST_AXIS_TURN_DEG / steps),
  };
}

export interface OrderChange {
  /** The rig entered ('locked') or left ('unlocked') gimbal lock, or neither (null). */
  readonly rig: 'locked' | 'unlocked' | null;
  readonly combination: LockMeasure['combination'];
  /** Keys whose lock state the new order changed, with their state now. */
  readonly keys: readonly { readonly index: number; readonly locked: boolean }[];
}

/** What re-expressing the same orientations in another order did to the lock (rig and keys). */
export function orderChange(before: { scene: Scene; time: number }, after: { scene: Scene; time: number }): OrderChange {
  const rigBefore = rigState(before.scene, before.time);
  const rigAfter = rigState(after.scene, after.time);
  const keys: { index: number; locked: boolean }[] = [];
  after.scene.keyframes.forEach((key, index) => {
    const was = before.scene.keyframes[index];
    const now = toEuler(key.q, after.scene.order, after.scene.frame).gimbalLock;
    if (was && now !== toEuler(was.q, before.scene.order, before.scene.frame).gimbalLock) keys.push({ index, locked: now });
  });
  const rig = rigAfter.locked === rigBefore.locked ? null : rigAfter.locked ? 'locked' : 'unlocked';
  return { rig, combination: rigAfter.measure.combination, keys };
}
