// What the gimbal rig shows at the playhead, in numbers: the angles exactly as
// window.gimbalLab.getState().gimbal reports them (gimbalAt), the lock gauge and the rings.
// The words for all of it are in src/text/rigText.ts. Angles here are DEGREES.
import type { EulerFrame, EulerOrder } from '../math';
import { lockMeasure, type LockMeasure } from './lockGauge';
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

/** The ring that carries angle index i. */
export function ringOfAngle(rings: RigState['rings'], angle: 0 | 1 | 2): 0 | 1 | 2 {
  return rings.findIndex((r) => r.angle === angle) as 0 | 1 | 2;
}
