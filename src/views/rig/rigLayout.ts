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
/** The view's top row (its title and buttons), kept clear when the banner's band is kept. */
const RIG_TOP_PX = 34;
/** How far the rig reaches from its centre: the outer ring and its pins. */
const RIG_REACH = RING_RADII[0] + STAND_PIN;
/** Room left beside the rig when a narrow view is fitted to it. */
const RIG_FIT_MARGIN = 1.08;

/**
 * The camera's distance from the rig's centre in a view of this size (CSS px): the default
 * camera's, or farther where the view is too narrow for the outer ring and its pins
 * (presenter mode, a phone), or too short once `band` px at the foot are kept for the lock
 * banner (the rig is drawn in the room above it, see rigViewOffset).
 */
export function rigCameraDistance(width: number, height: number, band = 0): number {
  const halfWidth = Math.max(1, width / 2 - RIG_VIEW_SHIFT_PX);
  const tan = Math.tan(((RIG_CAMERA_FOV_DEG / 2) * Math.PI) / 180);
  const tanHalf = tan * (halfWidth / Math.max(1, height / 2));
  const needed = (RIG_REACH * RIG_FIT_MARGIN) / Math.sin(Math.atan(tanHalf));
  const room = Math.max(0.2, (height - band - RIG_TOP_PX) / Math.max(1, height));
  const neededTall = band > 0 ? (RIG_REACH * RIG_FIT_MARGIN) / Math.sin(Math.atan(tan * room)) : 0;
  return Math.max(Math.hypot(...RIG_CAMERA_POSITION), needed, neededTall);
}

/** How far (px) the drawing is offset in x and y: right of the legend, and up out of the banner's band (below the top row). */
export function rigViewOffset(band = 0): { x: number; y: number } {
  return { x: -RIG_VIEW_SHIFT_PX, y: band > 0 ? (band - RIG_TOP_PX) / 2 : 0 };
}
