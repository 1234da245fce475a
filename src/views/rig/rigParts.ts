// The gimbal rig's 3D parts and how they are posed: three nested rings (hoop, pins, dashed
// axis, a tag), the stand's bearings, the weak (in lock: lost) axis as a double arrow, and a
// world-axes gizmo in a corner. Built once; `pose` places them for a rig state. Which ring
// turns about what: model/rigRings.ts. Sizes: ./rigLayout.ts.
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Axis, Quat } from '../../math';
import { ANGLE_NAMES, AXIS_NAMES, ringRotations } from '../../model/rigRings';
import type { RigState } from '../../model/rigState';
import { DEG } from '../../model/scene';
import { fmt } from '../../text/format';
import { AXIS_COLORS, LOCK_COLOR } from '../../theme';
import { createBody } from '../bodyModel';
import { RING_RADII, RING_TUBE, STAND_PIN } from './rigLayout';

/** The weak axis is drawn once the gauge drops below this (far from lock it is arbitrary). */
const WEAK_AXIS_SHOW_BELOW = 0.5;
const WEAK_AXIS_HALF_LENGTH = 2.35;
/** Which side of its pins each ring's tag sits on (outer, middle, inner), to keep tags apart. */
const TAG_SIDE = [1, -1, 1] as const;
/** Where the world-axes gizmo sits, in normalised device coordinates (bottom right). */
const GIZMO_NDC = [0.74, -0.7] as const;

export const AXIS_HEX: Record<Axis, number> = { 0: AXIS_COLORS.x, 1: AXIS_COLORS.y, 2: AXIS_COLORS.z };

export function axisVector(axis: Axis): THREE.Vector3 {
  return new THREE.Vector3(axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0);
}

function toThreeQuat(q: Quat): THREE.Quaternion {
  return new THREE.Quaternion(q.x, q.y, q.z, q.w);
}

export function cssColor(hex: number): string {
  return `#${hex.toString(16).padStart(6, '0')}`;
}

export function tag(className: string): { object: CSS2DObject; element: HTMLDivElement } {
  const element = document.createElement('div');
  element.className = className;
  return { object: new CSS2DObject(element), element };
}

export interface Ring {
  readonly pivot: THREE.Object3D;
  readonly hoop: THREE.Mesh<THREE.TorusGeometry, THREE.MeshStandardMaterial>;
  readonly pins: THREE.Group;
  readonly pinMaterial: THREE.MeshStandardMaterial;
  readonly axisLine: THREE.Line<THREE.BufferGeometry, THREE.LineDashedMaterial>;
  readonly label: { object: CSS2DObject; element: HTMLDivElement };
}

function makeRing(k: 0 | 1 | 2): Ring {
  const material = new THREE.MeshStandardMaterial({ roughness: 0.4, metalness: 0.15 });
  const hoop = new THREE.Mesh(new THREE.TorusGeometry(RING_RADII[k], RING_TUBE, 10, 96), material);
  const pinMaterial = new THREE.MeshStandardMaterial({ roughness: 0.4, metalness: 0.3 });
  const outerReach = k === 0 ? RING_RADII[0] + STAND_PIN : RING_RADII[(k - 1) as 0 | 1];
  // Two short pins on the ring's axis, from its hoop out to the parent's hoop (or the stand).
  const pins = new THREE.Group();
  const pinLength = outerReach - RING_RADII[k] + RING_TUBE;
  for (const side of [-1, 1]) {
    const pin = new THREE.Mesh(new THREE.CylinderGeometry(0.04, 0.04, pinLength, 10), pinMaterial);
    pin.position.y = (side * (outerReach + RING_RADII[k] - RING_TUBE)) / 2;
    pins.add(pin);
  }
  const axisGeometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, -1, 0), new THREE.Vector3(0, 1, 0)]);
  const axisLine = new THREE.Line(axisGeometry, new THREE.LineDashedMaterial({ dashSize: 0.12, gapSize: 0.08, transparent: true, opacity: 0.8 }));
  axisLine.scale.setScalar(RING_RADII[k] + 0.1);
  axisLine.computeLineDistances();
  const pivot = new THREE.Object3D();
  pivot.add(hoop, pins, axisLine);
  const label = tag('rig-label');
  pivot.add(label.object);
  return { pivot, hoop, pins, pinMaterial, axisLine, label };
}

export class RigParts {
  readonly rings: readonly [Ring, Ring, Ring] = [makeRing(0), makeRing(1), makeRing(2)];
  private readonly bearings: THREE.Mesh[] = [];
  private readonly weakAxis = new THREE.Group();
  private readonly weakMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true });
  private readonly weakLabel = tag('rig-label rig-label-axis');
  private readonly gizmo = new THREE.Group();

  constructor(scene: THREE.Scene, private readonly camera: THREE.PerspectiveCamera) {
    scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x2a3140, 1.5));
    const key = new THREE.DirectionalLight(0xffffff, 2.2);
    key.position.set(3, -4, 7);
    const rim = new THREE.DirectionalLight(0xbfd4ff, 0.8);
    rim.position.set(-5, 4, -2);
    scene.add(key, rim, this.rings[0].pivot);
    this.rings[0].pivot.add(this.rings[1].pivot);
    this.rings[1].pivot.add(this.rings[2].pivot);
    this.rings[2].pivot.add(createBody());
    this.makeStand(scene);
    this.makeWeakAxis(scene);
    this.makeGizmo();
  }

  /** Two grey bearings, fixed in the world, hold the outer ring's pins. */
  private makeStand(scene: THREE.Scene): void {
    const material = new THREE.MeshStandardMaterial({ color: 0x59636f, roughness: 0.7 });
    for (let i = 0; i < 2; i++) {
      const bearing = new THREE.Mesh(new THREE.SphereGeometry(0.09, 14, 10), material);
      this.bearings.push(bearing);
      scene.add(bearing);
    }
  }

  private makeWeakAxis(scene: THREE.Scene): void {
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.03, 0.03, 2 * WEAK_AXIS_HALF_LENGTH - 0.4, 10), this.weakMaterial);
    this.weakAxis.add(shaft);
    for (const side of [-1, 1]) {
      const head = new THREE.Mesh(new THREE.ConeGeometry(0.1, 0.3, 16), this.weakMaterial);
      head.position.y = side * (WEAK_AXIS_HALF_LENGTH - 0.15);
      if (side < 0) head.rotation.z = Math.PI;
      this.weakAxis.add(head);
    }
    this.weakLabel.object.position.set(0, WEAK_AXIS_HALF_LENGTH + 0.25, 0);
    this.weakAxis.add(this.weakLabel.object);
    this.weakAxis.visible = false;
    scene.add(this.weakAxis);
  }

  /** World axes in a corner: a child of the camera, counter-rotated so it shows world x, y, z. */
  private makeGizmo(): void {
    const length = 0.07;
    for (const axis of [0, 1, 2] as const) {
      const material = new THREE.MeshBasicMaterial({ color: AXIS_HEX[axis] });
      const arrow = new THREE.Group();
      const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.004, 0.004, length, 8), material);
      shaft.position.y = length / 2;
      const head = new THREE.Mesh(new THREE.ConeGeometry(0.011, 0.025, 12), material);
      head.position.y = length + 0.012;
      arrow.add(shaft, head);
      arrow.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axisVector(axis));
      const label = tag(`rig-gizmo-label rig-gizmo-${AXIS_NAMES[axis]}`);
      label.element.textContent = AXIS_NAMES[axis];
      label.object.position.copy(axisVector(axis).multiplyScalar(length + 0.04));
      this.gizmo.add(arrow, label.object);
    }
    this.camera.add(this.gizmo);
  }

  /** Keeps the gizmo in the bottom-right corner, one unit in front of the camera. */
  placeGizmo(): void {
    const ray = new THREE.Vector3(GIZMO_NDC[0], GIZMO_NDC[1], 0.5).applyMatrix4(this.camera.projectionMatrixInverse);
    this.gizmo.position.copy(ray).divideScalar(-ray.z);
    this.gizmo.quaternion.copy(this.camera.quaternion).invert();
  }

  /** Poses the rings for `rig`'s angles; the lock highlight and the weak axis come from `lockState`. */
  pose(rig: RigState, lockState: RigState): void {
    const radians = [rig.angles[0] * DEG, rig.angles[1] * DEG, rig.angles[2] * DEG] as const;
    const rotations = ringRotations(radians, rig.order, rig.frame);
    rig.rings.forEach((spec, k) => {
      const ring = this.rings[k]!;
      ring.pivot.quaternion.copy(toThreeQuat(rotations[k]!));
      const axis = axisVector(spec.axis);
      ring.hoop.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), axisVector(spec.hoopNormal));
      ring.pins.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis);
      ring.axisLine.quaternion.copy(ring.pins.quaternion);
      const lit = lockState.locked && k !== 1;
      const color = lit ? LOCK_COLOR : AXIS_HEX[spec.axis];
      ring.hoop.material.color.setHex(color);
      ring.hoop.material.emissive.setHex(lit ? LOCK_COLOR : 0x000000);
      ring.hoop.material.emissiveIntensity = lit ? 0.45 : 0;
      ring.pinMaterial.color.setHex(color);
      ring.axisLine.material.color.setHex(color);
      // The ring's letter sits on its hoop halfway between its own pins and its child's.
      const across = new THREE.Vector3(0, 0, 1).applyQuaternion(ring.hoop.quaternion).cross(axis);
      ring.label.object.position.copy(axis).addScaledVector(across, TAG_SIDE[k as 0 | 1 | 2]).setLength(RING_RADII[k as 0 | 1 | 2] + 0.2);
      ring.label.element.textContent = `${ANGLE_NAMES[spec.angle]} ${fmt(rig.angles[spec.angle], 0)}°`;
      ring.label.element.style.color = cssColor(color);
      ring.label.element.classList.toggle('is-locked', lit);
    });
    const reach = RING_RADII[0] + STAND_PIN;
    const outerAxis = axisVector(rig.rings[0].axis);
    this.bearings.forEach((bearing, i) => bearing.position.copy(outerAxis).multiplyScalar(i === 0 ? reach : -reach));
    this.showWeakAxis(lockState);
  }

  private showWeakAxis(state: RigState): void {
    const measure = state.measure;
    this.weakAxis.visible = measure.span < WEAK_AXIS_SHOW_BELOW;
    if (!this.weakAxis.visible) return;
    const n = measure.weakAxis;
    this.weakAxis.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(n.x, n.y, n.z));
    this.weakMaterial.opacity = 0.45 + 0.55 * (1 - measure.span / WEAK_AXIS_SHOW_BELOW);
    this.weakLabel.element.textContent = state.locked ? 'lost axis' : 'weakest direction';
  }
}
