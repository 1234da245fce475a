// Sizes and the default camera of the gimbal rig view, as plain numbers (no three.js), so
// end-to-end tests can find a ring on screen the way the view places it. World units; the
// world is z-up, like the body frame of views/bodyModel.ts.

/** Hoop radii, outer to inner: the airplane (2 units long) fits inside the inner one. */
export const RING_RADII = [2.05, 1.7, 1.35] as const;
export const RING_TUBE = 0.055;
/** Pins join each ring to its parent; the outer ring's pins reach this far beyond it. */
export const STAND_PIN = 0.3;
/** Vertical field of view of the rig camera, degrees. */
export const RIG_CAMERA_FOV_DEG = 38;
/** Where "Reset view" puts the camera (looking at the origin, z up): a three-quarter view. */
export const RIG_CAMERA_POSITION = [3.4, -5.85, 3.0] as const;
/** The rig is drawn this many pixels right of the view's centre, clear of its angle legend. */
export const RIG_VIEW_SHIFT_PX = 45;
/** How far the rig reaches from its centre: the outer ring and its pins. */
const RIG_REACH = RING_RADII[0] + STAND_PIN;
/** Room left beside the rig when a narrow view is fitted to it. */
const RIG_FIT_MARGIN = 1.08;

/**
 * The camera's distance from the rig's centre in a view of this size (CSS px): the default
 * camera's, or farther where the view is too narrow for the outer ring and its pins
 * (presenter mode, a phone).
 */
export function rigCameraDistance(width: number, height: number): number {
  const halfWidth = Math.max(1, width / 2 - RIG_VIEW_SHIFT_PX);
  const tanHalf = Math.tan(((RIG_CAMERA_FOV_DEG / 2) * Math.PI) / 180) * (halfWidth / Math.max(1, height / 2));
  const needed = (RIG_REACH * RIG_FIT_MARGIN) / Math.sin(Math.atan(tanHalf));
  return Math.max(Math.hypot(...RIG_CAMERA_POSITION), needed);
}
