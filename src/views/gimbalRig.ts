// The gimbal rig: three nested rings for the scene's Euler order and frame (see
// model/rigRings.ts for which ring turns about what), the airplane (views/bodyModel.ts) on
// the inner ring, a world-axes gizmo, the locked rings lit in lock, and the weak (in lock:
// lost) axis as a double arrow. It draws exactly the angles of getState().gimbal (gimbalAt).
// Dragging a ring turns it about its axis: that input goes through the rig-editing commands
// (ui/rigEditing.ts) like the sliders do; the view never writes the store itself.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Axis } from '../math';
import type { Commands } from '../model/commands';
import { ANGLE_NAMES, AXIS_NAMES, RING_NAMES, ringRotations } from '../model/rigRings';
import { rigState, rigStateOf, type RigState } from '../model/rigState';
import { fmt } from '../text/format';
import { combinationText, describeRig, formatSpan } from '../text/rigText';
import { DEG, type Degrees3, type Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { AXIS_COLORS, LOCK_COLOR, VIEW_BACKGROUND } from '../theme';
import { angleRange, fitAngle } from '../ui/rigAngleInput';
import { goToRigTarget, newRigGesture, setRigAngle } from '../ui/rigEditing';
import type { RenderHost, View } from './renderHost';
import { createBody } from './bodyModel';
import { RIG_CAMERA_FOV_DEG, RIG_CAMERA_POSITION, RIG_VIEW_SHIFT_PX, RING_RADII, RING_TUBE, STAND_PIN } from './rigLayout';

const DEFAULT_CAMERA = new THREE.Vector3(...RIG_CAMERA_POSITION);
/** The weak axis is drawn once the gauge drops below this (far from lock it is arbitrary). */
const WEAK_AXIS_SHOW_BELOW = 0.5;
const WEAK_AXIS_HALF_LENGTH = 2.35;
/** Ring drags: screen pixels per radian never fall below this, so a hoop seen edge-on still turns. */
const MIN_DRAG_PX_PER_RAD = 90;
/** Duration of the "turn about the lost axis" animation, and how long its end pose stays. */
const TURN_MS = 1600;
const TURN_HOLD_MS = 1200;

/** Which side of its pins each ring's tag sits on (outer, middle, inner), to keep tags apart. */
const TAG_SIDE = [1, -1, 1] as const;

/** Where the world-axes gizmo sits, in normalised device coordinates (bottom right). */
const GIZMO_NDC = [0.74, -0.7] as const;

const AXIS_HEX: Record<Axis, number> = { 0: AXIS_COLORS.x, 1: AXIS_COLORS.y, 2: AXIS_COLORS.z };

function axisVector(axis: Axis): THREE.Vector3 {
  return new THREE.Vector3(axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0);
}

function toThreeQuat(q: { w: number; x: number; y: number; z: number }): THREE.Quaternion {
  return new THREE.Quaternion(q.x, q.y, q.z, q.w);
}

function label(className: string): { object: CSS2DObject; element: HTMLDivElement } {
  const element = document.createElement('div');
  element.className = className;
  return { object: new CSS2DObject(element), element };
}

interface Ring {
  readonly pivot: THREE.Object3D;
  readonly hoop: THREE.Mesh<THREE.TorusGeometry, THREE.MeshStandardMaterial>;
  readonly pins: THREE.Group;
  readonly pinMaterial: THREE.MeshStandardMaterial;
  readonly axisLine: THREE.Line<THREE.BufferGeometry, THREE.LineDashedMaterial>;
  readonly label: { object: CSS2DObject; element: HTMLDivElement };
}

interface TurnAnimation {
  readonly path: readonly Degrees3[];
  readonly started: number;
  readonly scene: Scene;
  readonly time: number;
  readonly reduced: boolean;
}

interface Drag {
  readonly pointerId: number;
  readonly ring: 0 | 1 | 2;
  readonly angleIndex: 0 | 1 | 2;
  readonly startAngle: number;
  readonly startX: number;
  readonly startY: number;
  readonly direction: THREE.Vector2;
  readonly pxPerRad: number;
  readonly mergeKey: string;
}

class GimbalRigView implements View {
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(RIG_CAMERA_FOV_DEG, 1.5, 0.1, 100);
  private readonly controls: OrbitControls;
  private readonly labels = new CSS2DRenderer();
  private readonly rings: Ring[] = [];
  private readonly body = createBody();
  private readonly bearings: THREE.Mesh[] = [];
  private readonly weakAxis = new THREE.Group();
  private readonly weakMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true });
  private readonly weakLabel = label('rig-label rig-label-axis');
  private readonly gizmo = new THREE.Group();
  private readonly banner: HTMLElement;
  /** One line per angle, in the ring's colour: the values, legible whatever the rings' pose. */
  private readonly legend: HTMLElement[] = [];
  private readonly orderCaption: HTMLElement;
  private lastScene: Scene | null = null;
  private lastTime = NaN;
  private lastOrderKey = '';
  private shown: RigState | null = null;
  private turn: TurnAnimation | null = null;
  private drag: Drag | null = null;
  private labelSize = { w: 0, h: 0 };
  private readonly raycaster = new THREE.Raycaster();

  constructor(
    readonly element: HTMLElement,
    private readonly store: Store,
    private readonly commands: Commands,
    private readonly host: RenderHost,
  ) {
    this.scene.background = new THREE.Color(VIEW_BACKGROUND);
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(DEFAULT_CAMERA);
    this.camera.lookAt(0, 0, 0);
    this.scene.add(this.camera);

    this.scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x2a3140, 1.5));
    const key = new THREE.DirectionalLight(0xffffff, 2.2);
    key.position.set(3, -4, 7);
    this.scene.add(key);
    const rim = new THREE.DirectionalLight(0xbfd4ff, 0.8);
    rim.position.set(-5, 4, -2);
    this.scene.add(rim);

    for (let k = 0; k < 3; k++) this.rings.push(this.makeRing(k as 0 | 1 | 2));
    this.scene.add(this.rings[0]!.pivot);
    this.rings[0]!.pivot.add(this.rings[1]!.pivot);
    this.rings[1]!.pivot.add(this.rings[2]!.pivot);
    this.rings[2]!.pivot.add(this.body);
    this.makeStand();
    this.makeWeakAxis();
    this.makeGizmo();

    this.labels.domElement.className = 'rig-labels';
    element.append(this.labels.domElement);

    const overlay = document.createElement('div');
    overlay.className = 'rig-overlay';
    this.orderCaption = document.createElement('p');
    this.orderCaption.className = 'rig-order-caption';
    this.banner = document.createElement('p');
    this.banner.className = 'rig-banner';
    const reset = document.createElement('button');
    reset.type = 'button';
    reset.className = 'rig-reset';
    reset.textContent = 'Reset view';
    reset.addEventListener('click', () => this.resetView());
    // Overlay controls keep their pointer events from the orbit controls and ring drags.
    reset.addEventListener('pointerdown', (event) => event.stopPropagation());
    const legend = document.createElement('div');
    legend.className = 'rig-legend';
    for (let i = 0; i < 3; i++) {
      const line = document.createElement('p');
      line.className = 'rig-legend-line';
      legend.append(line);
      this.legend.push(line);
    }
    overlay.append(this.orderCaption, legend, this.banner, reset);
    element.append(overlay);

    // Registered before OrbitControls, so a press on a ring can keep the camera still.
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('pointermove', this.onPointerMove);
    element.addEventListener('pointerup', this.onPointerUp);
    element.addEventListener('pointercancel', this.onPointerUp);
    this.controls = new OrbitControls(this.camera, element);
    this.controls.enablePan = false;
    this.controls.minDistance = 4;
    this.controls.maxDistance = 18;
    this.controls.addEventListener('change', () => this.host.requestRender());
  }

  private makeRing(k: 0 | 1 | 2): Ring {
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
    const ringLabel = label('rig-label');
    pivot.add(ringLabel.object);
    return { pivot, hoop, pins, pinMaterial, axisLine, label: ringLabel };
  }

  /** Two grey bearings, fixed in the world, hold the outer ring's pins. */
  private makeStand(): void {
    const material = new THREE.MeshStandardMaterial({ color: 0x59636f, roughness: 0.7 });
    for (let i = 0; i < 2; i++) {
      const bearing = new THREE.Mesh(new THREE.SphereGeometry(0.09, 14, 10), material);
      this.bearings.push(bearing);
      this.scene.add(bearing);
    }
  }

  private makeWeakAxis(): void {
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
    this.scene.add(this.weakAxis);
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
      const tag = label(`rig-gizmo-label rig-gizmo-${AXIS_NAMES[axis]}`);
      tag.element.textContent = AXIS_NAMES[axis];
      tag.object.position.copy(axisVector(axis).multiplyScalar(length + 0.04));
      this.gizmo.add(arrow, tag.object);
    }
    this.camera.add(this.gizmo);
  }

  /** Keeps the gizmo in the bottom-right corner, one unit in front of the camera. */
  private placeGizmo(): void {
    const ray = new THREE.Vector3(GIZMO_NDC[0], GIZMO_NDC[1], 0.5).applyMatrix4(this.camera.projectionMatrixInverse);
    this.gizmo.position.copy(ray).divideScalar(-ray.z);
    this.gizmo.quaternion.copy(this.camera.quaternion).invert();
  }

  resetView(): void {
    this.camera.position.copy(DEFAULT_CAMERA);
    this.controls.target.set(0, 0, 0);
    this.controls.update();
    this.host.requestRender();
  }

  playTurn(path: readonly Degrees3[]): void {
    const { scene, time } = this.store.get();
    const reduced = window.matchMedia('(prefers-reduced-motion: reduce)').matches;
    this.turn = { path, started: performance.now(), scene, time, reduced };
    this.host.requestRender();
  }

  /** The angles the animation shows now, or null when it has ended (or the state moved on). */
  private turnAngles(state: AppState): Degrees3 | null {
    const turn = this.turn;
    if (!turn) return null;
    const elapsed = performance.now() - turn.started;
    const moving = turn.reduced ? 0 : TURN_MS;
    if (state.scene !== turn.scene || state.time !== turn.time || elapsed > moving + TURN_HOLD_MS) {
      // This frame goes on to draw the store's pose again.
      this.turn = null;
      this.lastScene = null;
      return null;
    }
    const u = turn.reduced ? 1 : Math.min(1, elapsed / TURN_MS);
    const index = Math.round(u * (turn.path.length - 1));
    // Draw every frame while the rings move; while the end pose holds, one frame when it ends.
    if (u < 1) requestAnimationFrame(() => this.host.requestRender());
    else setTimeout(() => this.host.requestRender(), moving + TURN_HOLD_MS - elapsed + 1);
    return turn.path[index]!;
  }

  update(state: AppState): void {
    const w = Math.max(1, this.element.clientWidth);
    const h = Math.max(1, this.element.clientHeight);
    const view = this.camera.view;
    if (this.camera.aspect !== w / h || !view || view.fullWidth !== w || view.fullHeight !== h) {
      this.camera.aspect = w / h;
      // The rig's centre moves right, clear of the legend on the left.
      this.camera.setViewOffset(w, h, -RIG_VIEW_SHIFT_PX, 0, w, h);
    }
    this.placeGizmo();

    const turning = this.turnAngles(state);
    const start = this.shown;
    if (turning && start) {
      this.show(rigStateOf(start.order, start.frame, { angles: turning, locked: false }), start);
      return;
    }
    if (state.scene === this.lastScene && state.time === this.lastTime) return;
    this.lastScene = state.scene;
    this.lastTime = state.time;
    const rig = rigState(state.scene, state.time);
    this.show(rig, rig);
    this.shown = rig;
  }

  /** Draws `rig`'s angles; the lock highlight, banner and weak axis come from `lockState`. */
  private show(rig: RigState, lockState: RigState): void {
    const orderKey = `${rig.frame} ${rig.order}`;
    if (orderKey !== this.lastOrderKey) {
      this.lastOrderKey = orderKey;
      this.orderCaption.textContent = `${rig.frame} ${rig.order}`;
    }
    const radians = [rig.angles[0] * DEG, rig.angles[1] * DEG, rig.angles[2] * DEG] as const;
    const rotations = ringRotations(radians, rig.order, rig.frame);
    const locked = lockState.locked;
    rig.rings.forEach((spec, k) => {
      const ring = this.rings[k]!;
      ring.pivot.quaternion.copy(toThreeQuat(rotations[k]!));
      const axis = axisVector(spec.axis);
      ring.hoop.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), axisVector(spec.hoopNormal));
      ring.pins.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis);
      ring.axisLine.quaternion.copy(ring.pins.quaternion);
      const lit = locked && k !== 1;
      const color = lit ? LOCK_COLOR : AXIS_HEX[spec.axis];
      ring.hoop.material.color.setHex(color);
      ring.hoop.material.emissive.setHex(lit ? LOCK_COLOR : 0x000000);
      ring.hoop.material.emissiveIntensity = lit ? 0.45 : 0;
      ring.pinMaterial.color.setHex(color);
      ring.axisLine.material.color.setHex(color);
      // The ring's letter sits on its hoop halfway between its own pins and its child's.
      const across = new THREE.Vector3(0, 0, 1).applyQuaternion(ring.hoop.quaternion).cross(axis);
      ring.label.object.position.copy(axis).addScaledVector(across, TAG_SIDE[k as 0 | 1 | 2]).setLength(RING_RADII[k as 0 | 1 | 2] + 0.2);
      const css = `#${color.toString(16).padStart(6, '0')}`;
      ring.label.element.textContent = `${ANGLE_NAMES[spec.angle]} ${fmt(rig.angles[spec.angle], 0)}°`;
      ring.label.element.style.color = css;
      ring.label.element.classList.toggle('is-locked', lit);
      const line = this.legend[spec.angle]!;
      line.textContent = `${ANGLE_NAMES[spec.angle]} = ${fmt(rig.angles[spec.angle], 1)}° (${AXIS_NAMES[spec.axis]})`;
      line.style.color = css;
      line.title = `${RING_NAMES[k]} ring, about ${AXIS_NAMES[spec.axis]}`;
      line.classList.toggle('is-locked', lit);
    });
    this.placeStand(rig);

    const measure = lockState.measure;
    this.weakAxis.visible = measure.span < WEAK_AXIS_SHOW_BELOW;
    if (this.weakAxis.visible) {
      const n = measure.weakAxis;
      this.weakAxis.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(n.x, n.y, n.z));
      this.weakMaterial.opacity = 0.45 + 0.55 * (1 - measure.span / WEAK_AXIS_SHOW_BELOW);
      this.weakLabel.element.textContent = locked ? 'lost axis' : 'weakest direction';
    }

    this.banner.classList.toggle('is-locked', locked);
    this.banner.textContent = locked
      ? `Gimbal lock: only ${combinationText(measure.combination)} counts, 3 → 2 degrees of freedom`
      : `Lock gauge ${formatSpan(measure.span)}`;
  }

  private placeStand(rig: RigState): void {
    const axis = axisVector(rig.rings[0].axis);
    const reach = RING_RADII[0] + STAND_PIN;
    this.bearings.forEach((bearing, i) => bearing.position.copy(axis).multiplyScalar(i === 0 ? reach : -reach));
  }

  afterRender(): void {
    const w = this.element.clientWidth;
    const h = this.element.clientHeight;
    if (w !== this.labelSize.w || h !== this.labelSize.h) {
      this.labelSize = { w, h };
      this.labels.setSize(w, h);
    }
    this.labels.render(this.scene, this.camera);
  }

  private pointer(event: PointerEvent): THREE.Vector2 {
    const rect = this.element.getBoundingClientRect();
    return new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
  }

  private hitRing(event: PointerEvent): { ring: 0 | 1 | 2; point: THREE.Vector3 } | null {
    this.raycaster.setFromCamera(this.pointer(event), this.camera);
    const hits = this.raycaster.intersectObjects(this.rings.map((r) => r.hoop), false);
    const first = hits[0];
    if (!first) return null;
    const ring = this.rings.findIndex((r) => r.hoop === first.object) as 0 | 1 | 2;
    return { ring, point: first.point };
  }

  private toScreen(point: THREE.Vector3): THREE.Vector2 {
    const p = point.clone().project(this.camera);
    return new THREE.Vector2(((p.x + 1) / 2) * this.element.clientWidth, ((1 - p.y) / 2) * this.element.clientHeight);
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    if (event.button !== 0 || this.drag || this.turn) return;
    const hit = this.hitRing(event);
    if (!hit) return;
    // The press turns a ring, so the camera stays still.
    event.stopImmediatePropagation();
    goToRigTarget(this.store, this.commands);
    const state = this.store.get();
    const rig = rigState(state.scene, state.time);
    const spec = rig.rings[hit.ring];
    const axisWorld = axisVector(spec.axis).applyQuaternion(this.rings[hit.ring]!.pivot.parent!.getWorldQuaternion(new THREE.Quaternion()));
    // Where the grabbed point would go for a small positive turn, in screen pixels.
    const epsilon = 0.01;
    const moved = hit.point.clone().applyAxisAngle(axisWorld, epsilon);
    const tangent = this.toScreen(moved).sub(this.toScreen(hit.point)).divideScalar(epsilon);
    let direction = tangent.clone().normalize();
    if (tangent.length() < 1e-6) {
      const a = this.toScreen(new THREE.Vector3());
      const b = this.toScreen(axisWorld.clone());
      direction = new THREE.Vector2(-(b.y - a.y), b.x - a.x).normalize();
    }
    this.drag = {
      pointerId: event.pointerId,
      ring: hit.ring,
      angleIndex: spec.angle,
      startAngle: rig.angles[spec.angle],
      startX: event.clientX,
      startY: event.clientY,
      direction,
      pxPerRad: Math.max(MIN_DRAG_PX_PER_RAD, tangent.length()),
      mergeKey: newRigGesture(),
    };
    this.element.setPointerCapture(event.pointerId);
    this.element.classList.add('is-dragging-ring');
  };

  private readonly onPointerMove = (event: PointerEvent): void => {
    const drag = this.drag;
    if (!drag) {
      if (event.pointerType === 'mouse' && event.buttons === 0) {
        this.element.classList.toggle('is-over-ring', this.hitRing(event) !== null);
      }
      return;
    }
    if (event.pointerId !== drag.pointerId) return;
    const along = (event.clientX - drag.startX) * drag.direction.x + (event.clientY - drag.startY) * drag.direction.y;
    const degrees = drag.startAngle + along / drag.pxPerRad / DEG;
    const { scene } = this.store.get();
    const fitted = fitAngle(degrees, angleRange(scene.order, drag.angleIndex)).value;
    setRigAngle(this.store, this.commands, drag.angleIndex, Number(fitted.toFixed(2)), drag.mergeKey);
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    if (!this.drag || event.pointerId !== this.drag.pointerId) return;
    this.drag = null;
    this.element.classList.remove('is-dragging-ring');
    if (this.element.hasPointerCapture(event.pointerId)) this.element.releasePointerCapture(event.pointerId);
  };
}

export interface GimbalRig {
  /** Plays a turn of the body (angle triples in degrees, start first) on the rig, if it is drawn. */
  playTurn(path: readonly Degrees3[]): void;
}

/**
 * Mounts the rig into its view region and keeps the region's aria-label telling the rig's
 * state in words; without WebGL (host null) that label is all there is.
 */
export function mountGimbalRig(element: HTMLElement, store: Store, commands: Commands, host: RenderHost | null): GimbalRig {
  let last = '';
  const describe = () => {
    const { scene, time } = store.get();
    const text = describeRig(rigState(scene, time));
    if (text !== last) element.setAttribute('aria-label', (last = text));
  };
  describe();
  store.subscribe(describe);
  if (!host) return { playTurn: () => undefined };
  const view = new GimbalRigView(element, store, commands, host);
  host.add(view);
  return { playTurn: (path) => view.playTurn(path) };
}
