// The change of basis between the lab's Z-up world and the Y-up world of VRML, X3D and glTF.
//
// The lab: x forward (the body's nose), y left, z up (the fin). VRML, X3D and glTF: y up.
// The same physical axes in the Y-up world are x → x, y → −z, z → y: a turn of −90° about x,
//   Y_UP_FROM_LAB = [cos(−45°), sin(−45°), 0, 0]   (Hamilton, scalar first)
// — Blender's choice for glTF, so a Z-up model looks the same on both sides. Exports wrap the
// lab's scene in a Transform (a glTF node) with this rotation; imports undo it.
import { conjugate, multiply, normalize, quat, type Quat } from '../math';

export const Y_UP_FROM_LAB: Quat = quat(Math.SQRT1_2, -Math.SQRT1_2, 0, 0);

/** The wrapper as a VRML/X3D rotation: axis x, angle −π/2. */
export const Y_UP_FROM_LAB_AXIS_ANGLE: readonly [number, number, number, number] = [1, 0, 0, -Math.PI / 2];

/**
 * The same turn written in other axes: `frame` maps the axes a rotation is written in to the
 * lab's world, and the result is frame · q · frame⁻¹. A turn about the file's "up" becomes a
 * turn about the lab's "up".
 */
export function reexpress(q: Quat, frame: Quat): Quat {
  return normalize(multiply(multiply(frame, q), conjugate(frame)));
}

/** The lab-from-parent frame for a node whose parents turn its axes by `parentWorld` in a Y-up world. */
export function labFromYUpParent(parentWorld: Quat): Quat {
  return normalize(multiply(conjugate(Y_UP_FROM_LAB), parentWorld));
}
