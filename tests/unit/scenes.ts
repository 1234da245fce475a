// Scenes and an orientation distance for the model's tests, written without the code under test.
import type { EulerOrder, Method, Quat } from '../../src/math';
import { keyFromEuler, type Degrees3, type Scene, type SlerpPath } from '../../src/model/scene';

export function sceneOf(keys: [number, Degrees3][], options: { order?: EulerOrder; slerpPath?: SlerpPath; compare?: [Method, Method] } = {}): Scene {
  const order = options.order ?? 'XYZ';
  return {
    order,
    frame: 'intrinsic',
    keyframes: keys.map(([time, euler]) => keyFromEuler(time, euler, order, 'intrinsic')),
    compare: options.compare ?? ['euler', 'slerp'],
    slerpPath: options.slerpPath ?? 'shortest',
  };
}

/** Orientation distance without the code under test: min(|a−b|, |a+b|) = 2 sin(θ/4). */
export function referenceAngle(a: Quat, b: Quat): number {
  const minus = Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
  const plus = Math.hypot(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z);
  return 4 * Math.asin(Math.min(1, Math.min(minus, plus) / 2));
}
