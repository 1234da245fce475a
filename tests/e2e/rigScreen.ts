// Where the rig view draws a point of its (reset) rig on screen, computed the way the view
// places its camera (src/views/rig/rigLayout.ts), so that a test can grab a ring.
import * as THREE from 'three';
import type { Locator } from '@playwright/test';
import { rigCameraDistance, rigViewOffset, RIG_CAMERA_FOV_DEG, RIG_CAMERA_POSITION, RING_RADII } from '../../src/views/rig/rigLayout';

type Box = { x: number; y: number; width: number; height: number };

/** The band the rig view keeps for its lock banner at its foot (data-band, px). */
export async function rigBand(view: Locator): Promise<number> {
  return Number((await view.getAttribute('data-band')) ?? 0);
}

/** The outer ring's point nearest the camera, at zero angles (the ring lies in the x–y plane), in page pixels. */
export function outerRingPoint(box: Box, band = 0): { x: number; y: number } {
  const camera = new THREE.PerspectiveCamera(RIG_CAMERA_FOV_DEG, box.width / box.height, 0.1, 100);
  camera.up.set(0, 0, 1);
  camera.position.set(...RIG_CAMERA_POSITION).setLength(rigCameraDistance(box.width, box.height, band));
  camera.lookAt(0, 0, 0);
  const offset = rigViewOffset(band);
  camera.setViewOffset(box.width, box.height, offset.x, offset.y, box.width, box.height);
  camera.updateMatrixWorld();
  const p = new THREE.Vector3(0, -RING_RADII[0], 0).project(camera);
  return { x: box.x + ((p.x + 1) / 2) * box.width, y: box.y + ((1 - p.y) / 2) * box.height };
}
