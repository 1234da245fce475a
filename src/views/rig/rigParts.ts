// The gimbal rig's 3D parts and how they are posed: three nested rings (hoop, pins, dashed
// axis, a tag), the stand's bearings, the weak (in lock: lost) axis as a double arrow, and a
// world-axes gizmo in a corner. Built once; `pose` places them for a rig state. Which ring
// turns about what: model/rigRings.ts. Sizes: ./rigLayout.ts.
import { t } from '../../i18n';
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import type { Axis } from '../../math';
import { ANGLE_NAMES, AXIS_NAMES, ringRotations } from '../../model/rigRings';
import type { RigState } from '../../model/rigState';
import { DEG } from '../../model/scene';
import { setStyle, setText } from '../../dom/el';
import { fmt } from '../../text/format';
import { createBody, paintBody, type Body } from '../bodyModel';
import { lineMaterial, litMaterial, solidColors, unlitMaterial } from '../materials';
import { faint, type ViewPalette } from '../palette';
import { addLights } from '../viewKit';
import { LABEL_PRIORITY } from '../labelLayer';
import { RING_RADII, RING_TUBE, STAND_PIN } from './rigLayout';

/** The weak axis is drawn once the gauge drops below this (far from lock it is arbitrary). */
const WEAK_AXIS_SHOW_BELOW = 0.5;
const WEAK_AXIS_HALF_LENGTH = 2.35;
/** Which side of its pins each ring's tag sits on (outer, middle, inner), to keep tags apart. */
const TAG_SIDE = [1, -1, 1] as const;
/**
 * Where the world-axes gizmo sits (bottom right): its height in normalised device
 * coordinates, and its distance from the right edge in units of half the view's height,
 * so that it keeps clear of the edge in a narrow view too.
 */
const GIZMO_NDC_Y = -0.7;
const GIZMO_RIGHT_MARGIN = 0.385;
/**
 * Hoop segments: around the tube (a hexagon: the tube is a few pixels thick, so its outline
 * reads round, and the lit triangles, paid per vertex in software GL, are a quarter fewer
 * than an octagon's), and along the ring (a 48-gon is within half a pixel of a circle at this size).
 */
const HOOP_TUBE_SEGMENTS = 6;
const HOOP_SEGMENTS = 48;
const PIN_SEGMENTS = 8;
/** The ring's axis is drawn dashed: dash and gap as fractions of its half-length. */
const AXIS_DASH = 0.12;
const AXIS_GAP = 0.08;

const AXIS_KEY = ['x', 'y', 'z'] as const;
const Y_AXIS = new THREE.Vector3(0, 1, 0);
/** The world axes x, y, z, never written (a pose reads them every frame: see axisVector for a copy). */
const UNIT_AXES = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)] as const;
/** Scratch vectors of a pose (it runs every frame a ring moves). */
const across = new THREE.Vector3();
const weakDirection = new THREE.Vector3();
/** The ring axes' dashes are this faint. */
const AXIS_LINE_STRENGTH = 0.8;

export function axisColor(palette: ViewPalette, axis: Axis): number {
  return palette.axes[AXIS_KEY[axis]];
}

export function axisVector(axis: Axis): THREE.Vector3 {
  return new THREE.Vector3(axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0);
}

export function cssColor(hex: number): string {
  return `#${hex.toString(16).padStart(6, '0')}`;
}

export function tag(className: string, priority: number): { object: CSS2DObject; element: HTMLDivElement } {
  const element = document.createElement('div');
  element.className = className;
  const object = new CSS2DObject(element);
  object.userData.priority = priority;
  return { object, element };
}

export interface Ring {
  readonly pivot: THREE.Object3D;
  /** Hoop and pins in one mesh, rebuilt when the order changes which axes they lie on. */
  readonly mesh: THREE.Mesh<THREE.BufferGeometry, THREE.MeshLambertMaterial>;
  readonly axisLine: THREE.LineSegments<THREE.BufferGeometry, THREE.LineBasicMaterial>;
  readonly label: { object: CSS2DObject; element: HTMLDivElement };
  /** The axes the mesh was built for ("axis hoopNormal"). */
  built: string;
  /** The colour the ring is painted in, and whether lit (colour × 2 + lit; −1: to paint). */
  painted: number;
}

/** A ring's hoop (in the plane normal to `hoopNormal`) and its two pins on `axis`, as one geometry. */
function ringGeometry(k: 0 | 1 | 2, axis: Axis, hoopNormal: Axis): THREE.BufferGeometry {
  const hoop = new THREE.TorusGeometry(RING_RADII[k], RING_TUBE, HOOP_TUBE_SEGMENTS, HOOP_SEGMENTS);
  hoop.applyQuaternion(new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), axisVector(hoopNormal)));
  const outerReach = k === 0 ? RING_RADII[0] + STAND_PIN : RING_RADII[(k - 1) as 0 | 1];
  // Two short pins on the ring's axis, from its hoop out to the parent's hoop (or the stand).
  const pinLength = outerReach - RING_RADII[k] + RING_TUBE;
  const toAxis = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), axisVector(axis));
  const pins = [-1, 1].map((side) => {
    const pin = new THREE.CylinderGeometry(0.04, 0.04, pinLength, PIN_SEGMENTS);
    pin.translate(0, (side * (outerReach + RING_RADII[k] - RING_TUBE)) / 2, 0);
    return pin.applyQuaternion(toAxis);
  });
  return solidColors(mergeGeometries([hoop, ...pins])!);
}

/** The ring's axis as a dashed line along y, from −1 to 1 (scaled to the ring). */
function dashedAxis(): THREE.BufferGeometry {
  const points: number[] = [];
  for (let y = -1; y < 1; y += AXIS_DASH + AXIS_GAP) points.push(0, y, 0, 0, Math.min(1, y + AXIS_DASH), 0);
  return new THREE.BufferGeometry().setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
}

function makeRing(k: 0 | 1 | 2): Ring {
  const mesh = new THREE.Mesh(new THREE.BufferGeometry(), litMaterial(0xffffff));
  const axisLine = new THREE.LineSegments(dashedAxis(), lineMaterial());
  axisLine.scale.setScalar(RING_RADII[k] + 0.1);
  const pivot = new THREE.Object3D();
  const label = tag('rig-label', LABEL_PRIORITY.ring);
  pivot.add(mesh, axisLine, label.object);
  return { pivot, mesh, axisLine, label, built: '', painted: -1 };
}

export class RigParts {
  readonly rings: readonly [Ring, Ring, Ring] = [makeRing(0), makeRing(1), makeRing(2)];
  /** The stand's two bearings, one mesh (one draw call) turned onto the outer ring's axis. */
  private readonly bearings = new THREE.Mesh(new THREE.BufferGeometry(), litMaterial(0x59636f));
  private readonly weakAxis = new THREE.Group();
  private readonly weakMaterial = unlitMaterial();
  private readonly weakLabel = tag('rig-label rig-label-axis', LABEL_PRIORITY.key);
  private readonly gizmo = new THREE.Group();
  /** The gizmo's three arrows in one mesh (one draw call), coloured per vertex; `gizmoAxes` says which arrow each vertex is on. */
  private gizmoArrows: THREE.Mesh<THREE.BufferGeometry, THREE.MeshBasicMaterial> | null = null;
  private gizmoAxes = new Uint8Array();
  private readonly body: Body = createBody();
  private palette: ViewPalette | null = null;

  constructor(scene: THREE.Scene, private readonly camera: THREE.PerspectiveCamera) {
    addLights(scene);
    scene.add(this.rings[0].pivot);
    this.rings[0].pivot.add(this.rings[1].pivot);
    this.rings[1].pivot.add(this.rings[2].pivot);
    this.rings[2].pivot.add(this.body);
    this.makeStand(scene);
    this.makeWeakAxis(scene);
    this.makeGizmo();
  }

  /** Two grey bearings, fixed in the world, hold the outer ring's pins (at ± the stand's reach along the mesh's y). */
  private makeStand(scene: THREE.Scene): void {
    const reach = RING_RADII[0] + STAND_PIN;
    const balls = [-1, 1].map((side) => new THREE.SphereGeometry(0.09, 8, 5).translate(0, side * reach, 0));
    this.bearings.geometry = solidColors(mergeGeometries(balls)!);
    scene.add(this.bearings);
  }

  private makeWeakAxis(scene: THREE.Scene): void {
    const shaft = new THREE.CylinderGeometry(0.03, 0.03, 2 * WEAK_AXIS_HALF_LENGTH - 0.4, 8);
    const heads = [-1, 1].map((side) => {
      const head = new THREE.ConeGeometry(0.1, 0.3, 12);
      if (side < 0) head.rotateZ(Math.PI);
      return head.translate(0, side * (WEAK_AXIS_HALF_LENGTH - 0.15), 0);
    });
    this.weakAxis.add(new THREE.Mesh(solidColors(mergeGeometries([shaft, ...heads])!), this.weakMaterial));
    this.weakLabel.object.position.set(0, WEAK_AXIS_HALF_LENGTH + 0.25, 0);
    this.weakAxis.add(this.weakLabel.object);
    this.weakAxis.visible = false;
    scene.add(this.weakAxis);
  }

  /** World axes in a corner: a child of the camera, counter-rotated so it shows world x, y, z. */
  private makeGizmo(): void {
    const length = 0.07;
    const arrows = ([0, 1, 2] as const).map((axis) => {
      const shaft = new THREE.CylinderGeometry(0.004, 0.004, length, 6).translate(0, length / 2, 0);
      const head = new THREE.ConeGeometry(0.011, 0.025, 10).translate(0, length + 0.012, 0);
      const label = tag(`rig-gizmo-label rig-gizmo-${AXIS_NAMES[axis]}`, LABEL_PRIORITY.axis);
      label.element.textContent = AXIS_NAMES[axis];
      label.object.position.copy(axisVector(axis).multiplyScalar(length + 0.04));
      this.gizmo.add(label.object);
      return mergeGeometries([shaft, head])!.applyQuaternion(new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), axisVector(axis)));
    });
    this.gizmoAxes = new Uint8Array(arrows.reduce((sum, a) => sum + a.getAttribute('position').count, 0));
    let at = 0;
    arrows.forEach((a, axis) => {
      const count = a.getAttribute('position').count;
      this.gizmoAxes.fill(axis, at, at + count);
      at += count;
    });
    this.gizmoArrows = new THREE.Mesh(solidColors(mergeGeometries(arrows)!), unlitMaterial());
    this.gizmo.add(this.gizmoArrows);
    this.camera.add(this.gizmo);
  }

  /** Keeps the gizmo in the bottom-right corner, one unit in front of the camera. */
  placeGizmo(): void {
    const ray = new THREE.Vector3(1 - GIZMO_RIGHT_MARGIN / this.camera.aspect, GIZMO_NDC_Y, 0.5).applyMatrix4(this.camera.projectionMatrixInverse);
    this.gizmo.position.copy(ray).divideScalar(-ray.z);
    this.gizmo.quaternion.copy(this.camera.quaternion).invert();
  }

  /** The colours that do not depend on the pose; the rings' are set by pose. */
  paint(palette: ViewPalette): void {
    this.palette = palette;
    for (const ring of this.rings) ring.painted = -1;
    const colors = this.gizmoArrows!.geometry.getAttribute('color') as THREE.BufferAttribute;
    const axisColors = ([0, 1, 2] as const).map((axis) => new THREE.Color(axisColor(palette, axis)));
    this.gizmoAxes.forEach((axis, i) => {
      const c = axisColors[axis]!;
      colors.setXYZ(i, c.r, c.g, c.b);
    });
    colors.needsUpdate = true;
    paintBody(this.body, palette.body);
    this.bearings.material.color.setHex(palette.wire);
  }

  /**
   * Poses the rings for `rig`'s angles; the lock highlight and the weak axis come from `lockState`.
   * `anglesHeld`: a lesson's open question asks for these angles, so the ring labels do not say them.
   */
  pose(rig: RigState, lockState: RigState, anglesHeld = false): void {
    const palette = this.palette!;
    const radians = [rig.angles[0] * DEG, rig.angles[1] * DEG, rig.angles[2] * DEG] as const;
    const rotations = ringRotations(radians, rig.order, rig.frame);
    rig.rings.forEach((spec, k) => {
      const ring = this.rings[k]!;
      const q = rotations[k]!;
      ring.pivot.quaternion.set(q.x, q.y, q.z, q.w);
      const axis = UNIT_AXES[spec.axis];
      const built = `${spec.axis} ${spec.hoopNormal}`;
      if (ring.built !== built) {
        ring.mesh.geometry.dispose();
        ring.mesh.geometry = ringGeometry(k as 0 | 1 | 2, spec.axis, spec.hoopNormal);
        ring.axisLine.quaternion.setFromUnitVectors(Y_AXIS, axis);
        ring.built = built;
      }
      const lit = lockState.locked && k !== 1;
      const color = lit ? palette.lock : axisColor(palette, spec.axis);
      // A drag poses every step; the colours change only with the lock (and the palette).
      if (ring.painted !== color * 2 + Number(lit)) {
        ring.painted = color * 2 + Number(lit);
        ring.mesh.material.color.setHex(color);
        ring.mesh.material.emissive.setHex(lit ? palette.lock : 0x000000);
        ring.mesh.material.emissiveIntensity = lit ? 0.45 : 0;
        ring.axisLine.material.color.setHex(faint(palette, color, AXIS_LINE_STRENGTH));
      }
      // The ring's letter sits on its hoop halfway between its own pins and its child's.
      across.copy(UNIT_AXES[spec.hoopNormal]).cross(axis);
      ring.label.object.position.copy(axis).addScaledVector(across, TAG_SIDE[k as 0 | 1 | 2]).setLength(RING_RADII[k as 0 | 1 | 2] + 0.2);
      setText(ring.label.element, `${ANGLE_NAMES[spec.angle]} ${anglesHeld ? '?' : `${fmt(rig.angles[spec.angle], 0)}°`}`);
      setStyle(ring.label.element, 'color', cssColor(color));
      ring.label.element.classList.toggle('is-locked', lit);
    });
    this.bearings.quaternion.setFromUnitVectors(Y_AXIS, UNIT_AXES[rig.rings[0].axis]);
    this.showWeakAxis(lockState, palette);
  }

  private showWeakAxis(state: RigState, palette: ViewPalette): void {
    const measure = state.measure;
    this.weakAxis.visible = measure.span < WEAK_AXIS_SHOW_BELOW;
    if (!this.weakAxis.visible) return;
    const n = measure.weakAxis;
    this.weakAxis.quaternion.setFromUnitVectors(Y_AXIS, weakDirection.set(n.x, n.y, n.z));
    // Nearer the lock, stronger: from 45% to the full key colour.
    this.weakMaterial.color.setHex(faint(palette, palette.key, 0.45 + 0.55 * (1 - measure.span / WEAK_AXIS_SHOW_BELOW)));
    setText(this.weakLabel.element, state.locked ? t('rig.lostAxisLabel') : t('rig.weakestLabel'));
  }
}
