import { describe, expect, it } from 'vitest';
import { rigCameraDistance, rigViewOffset, RIG_CAMERA_FOV_DEG, RIG_CAMERA_POSITION, RIG_VIEW_SHIFT_PX, RING_RADII, STAND_PIN } from '../../../../src/views/rig/rigLayout';

const DEFAULT_DISTANCE = Math.hypot(...RIG_CAMERA_POSITION);

/** The half-width (px) that a sphere of radius r at this distance takes in a view of the given height. */
function halfWidthPx(r: number, distance: number, height: number): number {
  const angle = Math.asin(r / distance);
  return (Math.tan(angle) / Math.tan(((RIG_CAMERA_FOV_DEG / 2) * Math.PI) / 180)) * (height / 2);
}

describe('rigCameraDistance', () => {
  it('keeps the default camera in a view as wide as the desktop layout’s', () => {
    expect(rigCameraDistance(430, 290)).toBeCloseTo(DEFAULT_DISTANCE, 12);
    expect(rigCameraDistance(1000, 500)).toBeCloseTo(DEFAULT_DISTANCE, 12);
  });

  it('moves back in a tall, narrow view until the outer ring and its pins fit beside the shift', () => {
    for (const [width, height] of [[670, 800], [390, 300], [300, 700]] as const) {
      const distance = rigCameraDistance(width, height);
      expect(distance).toBeGreaterThan(DEFAULT_DISTANCE);
      const reach = halfWidthPx(RING_RADII[0] + STAND_PIN, distance, height);
      expect(reach).toBeLessThan(width / 2 - RIG_VIEW_SHIFT_PX);
      expect(reach).toBeGreaterThan((width / 2 - RIG_VIEW_SHIFT_PX) * 0.85);
    }
  });

  it('grows as the view narrows', () => {
    expect(rigCameraDistance(400, 800)).toBeGreaterThan(rigCameraDistance(600, 800));
  });
});

describe('the lock banner band', () => {
  it('moves the camera back so the rig fits above the band, and the drawing up', () => {
    expect(rigCameraDistance(430, 290, 80)).toBeGreaterThan(rigCameraDistance(430, 290));
    expect(rigCameraDistance(430, 290, 0)).toBe(rigCameraDistance(430, 290));
    expect(rigViewOffset(80).y).toBeGreaterThan(0);
    expect(rigViewOffset(0)).toEqual({ x: -RIG_VIEW_SHIFT_PX, y: 0 });
  });
});
