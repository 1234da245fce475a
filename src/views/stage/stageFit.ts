// How the stage fits its two bodies to the view's shape (plain numbers, no three.js): side by
// side in a wide view, one above the other in a tall one, along a diagonal in between.
const DEG = Math.PI / 180;

export type StageLayout = 'side' | 'overlay';

/** Centre distance of each body from the middle when side by side. */
export const SIDE_OFFSET = 1.3;
export const FOV_DEG = 35;
/** Half the extent each body takes on screen, in world units: its sphere, axes and name. */
const BODY_EXTENT = 1.5;
/** Pixels the view's own text takes: the title above, the toolbar and legend below, a little at the sides. */
const MARGIN_PX = { top: 30, bottom: 42, side: 10 } as const;
/** Perspective makes the nearer parts larger than the fit's straight projection: this much slack. */
const PERSPECTIVE_SLACK = 1.08;

/**
 * Where the camera sits and which way the two bodies lie apart so that they fill a view of
 * this size: side by side in a wide view, one above the other in a tall one, along a diagonal
 * between (a near-square presenter panel). `angle` is the line from the first body to the
 * second, measured down from the screen's right; the distance fits both bodies and their
 * names inside the room the view's text leaves.
 */
export function stageFit(layout: StageLayout, width: number, height: number): { distance: number; angle: number } {
  const k = 2 * Math.tan((FOV_DEG / 2) * DEG);
  const usableH = Math.max(0.2, (height - MARGIN_PX.top - MARGIN_PX.bottom) / Math.max(1, height));
  const aspect = Math.max(0.1, (width - 2 * MARGIN_PX.side) / Math.max(1, height));
  const apart = layout === 'side' ? 2 * SIDE_OFFSET : 0;
  let best = { distance: Infinity, angle: 0 };
  for (let degrees = 0; degrees <= 90; degrees += 5) {
    const a = degrees * DEG;
    const across = 2 * BODY_EXTENT + apart * Math.cos(a);
    const down = 2 * BODY_EXTENT + apart * Math.sin(a);
    const distance = PERSPECTIVE_SLACK * Math.max(across / (k * aspect), down / (k * usableH));
    if (distance < best.distance - 1e-9) best = { distance, angle: a };
  }
  return best;
}
