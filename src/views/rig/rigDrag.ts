// Turning a ring by dragging it: a press on a hoop starts a gesture (one undo step), the
// pointer's travel along the hoop's on-screen direction of motion becomes the ring's angle,
// and the release ends the gesture. Where one finger scrolls the page (./touchGestures.ts),
// a ring turns under two fingers (the drag follows the finger that is on it), or under one
// finger held still on it for a moment (grab). The angle goes through ViewIntents.setRigAngle, like the
// rig panel's sliders; the camera stays still while a ring is held. Where the browser reports
// moves as they happen (pointerrawupdate), the ring follows those and is drawn at once
// (RAW_MOVES below), so its picture is ready when the browser's next frame begins.
import * as THREE from 'three';
import { rigState } from '../../model/rigState';
import { DEG } from '../../model/scene';
import type { GestureId } from '../../model/store';
import type { StateSource, ViewIntents } from '../intents';
import { fingerScrolls } from '../touchGestures';
import { axisVector, type Ring } from './rigParts';

/** Ring drags: screen pixels per radian never fall below this, so a hoop seen edge-on still turns. */
const MIN_DRAG_PX_PER_RAD = 90;
/** Angles from a drag are stored to this many decimals: finer than a pixel, tidy in the fields. */
const DRAG_DECIMALS = 2;

interface ScreenPoint { readonly clientX: number; readonly clientY: number }

/**
 * Whether the browser reports a pointer's moves as they happen (pointerrawupdate, Chromium),
 * besides pointermove. Chromium holds pointermove until the start of the next frame (half a
 * refresh interval on average) and only then does the frame's work, so a move's picture comes
 * that wait plus a frame after the move. A drag that follows the raw moves turns the ring and
 * draws it at once (RenderHost.drawNow), while the browser waits for the frame: the first raw
 * move after each frame is drawn so; later ones in the same interval (a fast mouse reports
 * several) are kept, and the next raw move carries on from them, or, when the hand has
 * stopped, the latest is drawn at the frame after next. So a drag draws at most once a frame,
 * however fast the moves come.
 */
const RAW_MOVES = typeof window !== 'undefined' && 'onpointerrawupdate' in window;

interface Drag {
  readonly pointerId: number;
  readonly angleIndex: 0 | 1 | 2;
  readonly startAngle: number;
  readonly startX: number;
  readonly startY: number;
  readonly direction: THREE.Vector2;
  readonly pxPerRad: number;
  readonly gesture: GestureId;
  /** Whether a raw move of this drag's pointer has come (then its pointermoves are late copies). */
  raw: boolean;
}

export class RingDrag {
  private drag: Drag | null = null;
  /** Fingers on the view where one finger scrolls the page: where each is now. */
  private readonly fingers = new Map<number, ScreenPoint>();
  private readonly raycaster = new THREE.Raycaster();
  /** A raw move was drawn since the last animation frame (RAW_MOVES). */
  private drawnEarly = false;
  /** The latest raw move not drawn yet: it came after one drawn in the same frame interval. */
  private latest: ScreenPoint | null = null;

  constructor(
    private readonly element: HTMLElement,
    private readonly camera: THREE.PerspectiveCamera,
    private readonly rings: readonly Ring[],
    private readonly state: StateSource,
    private readonly intents: ViewIntents,
    /** False while something else (the lost-axis animation) owns the rig. */
    private readonly enabled: () => boolean,
    /** Draws the frame asked for at once, not at the next animation frame (RenderHost.drawNow). */
    private readonly drawNow: () => void = () => undefined,
  ) {
    // Registered before the orbit controls, so a press on a ring can keep the camera still.
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('pointermove', this.onPointerMove);
    if (RAW_MOVES) element.addEventListener('pointerrawupdate', this.onRawMove as EventListener);
    element.addEventListener('pointerup', this.onPointerUp);
    element.addEventListener('pointercancel', this.onPointerUp);
  }

  private pointer(event: ScreenPoint): THREE.Vector2 {
    const rect = this.element.getBoundingClientRect();
    return new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
  }

  private hitRing(event: ScreenPoint): { ring: 0 | 1 | 2; point: THREE.Vector3 } | null {
    this.raycaster.setFromCamera(this.pointer(event), this.camera);
    const hits = this.raycaster.intersectObjects(this.rings.map((r) => r.mesh), false);
    const first = hits[0];
    if (!first) return null;
    return { ring: this.rings.findIndex((r) => r.mesh === first.object) as 0 | 1 | 2, point: first.point };
  }

  private toScreen(point: THREE.Vector3): THREE.Vector2 {
    const p = point.clone().project(this.camera);
    return new THREE.Vector2(((p.x + 1) / 2) * this.element.clientWidth, ((1 - p.y) / 2) * this.element.clientHeight);
  }

  /** Screen direction (and pixels per radian) in which the grabbed point moves for a positive turn. */
  private screenMotion(ring: 0 | 1 | 2, point: THREE.Vector3, axis: THREE.Vector3): { direction: THREE.Vector2; pxPerRad: number } {
    const axisWorld = axis.applyQuaternion(this.rings[ring]!.pivot.parent!.getWorldQuaternion(new THREE.Quaternion()));
    const epsilon = 0.01;
    const moved = point.clone().applyAxisAngle(axisWorld, epsilon);
    const tangent = this.toScreen(moved).sub(this.toScreen(point)).divideScalar(epsilon);
    let direction = tangent.clone().normalize();
    if (tangent.length() < 1e-6) {
      const a = this.toScreen(new THREE.Vector3());
      const b = this.toScreen(axisWorld.clone());
      direction = new THREE.Vector2(-(b.y - a.y), b.x - a.x).normalize();
    }
    return { direction, pxPerRad: Math.max(MIN_DRAG_PX_PER_RAD, tangent.length()) };
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    if (event.button !== 0 || this.drag || !this.enabled()) return;
    let grab: { pointerId: number; at: ScreenPoint } = { pointerId: event.pointerId, at: event };
    if (event.pointerType === 'touch' && fingerScrolls(this.element)) {
      // One finger is the page's: the second finger decides, and the finger on a ring drags it.
      this.fingers.set(event.pointerId, { clientX: event.clientX, clientY: event.clientY });
      if (this.fingers.size !== 2) return;
      const onRing = [...this.fingers].find(([, at]) => this.hitRing(at) !== null);
      if (!onRing) return;
      grab = { pointerId: onRing[0], at: onRing[1] };
    }
    const hit = this.hitRing(grab.at);
    if (!hit) return;
    // The press turns a ring, so the camera stays still; and it selects no text (nor does the drag).
    event.stopImmediatePropagation();
    if (event.cancelable) event.preventDefault();
    this.start(grab.pointerId, grab.at, hit);
  };

  /**
   * A finger held still on the view (../touchGestures.ts, press and hold): when it rests on a
   * ring, the ring is dragged by it from here on (true); else false, and the camera is the finger's.
   */
  grab(pointerId: number, at: ScreenPoint): boolean {
    if (this.drag || !this.enabled()) return false;
    const hit = this.hitRing(at);
    if (!hit) return false;
    this.start(pointerId, at, hit);
    return true;
  }

  private start(pointerId: number, at: ScreenPoint, hit: { ring: 0 | 1 | 2; point: THREE.Vector3 }): void {
    // The drag starts from the edited key's own pose.
    this.intents.focusRigKey();
    const { scene, time } = this.state.get();
    const rig = rigState(scene, time);
    const spec = rig.rings[hit.ring];
    const { direction, pxPerRad } = this.screenMotion(hit.ring, hit.point, axisVector(spec.axis));
    const gesture = this.intents.beginGesture();
    const startAngle = rig.angles[spec.angle];
    this.drag = {
      pointerId, angleIndex: spec.angle, startAngle, startX: at.clientX, startY: at.clientY,
      direction, pxPerRad, gesture, raw: false,
    };
    this.latest = null;
    this.element.setPointerCapture(pointerId);
    this.element.classList.add('is-dragging-ring');
  }

  private readonly onPointerMove = (event: PointerEvent): void => {
    if (this.fingers.has(event.pointerId)) this.fingers.set(event.pointerId, { clientX: event.clientX, clientY: event.clientY });
    const drag = this.drag;
    if (!drag) {
      if (event.pointerType === 'mouse' && event.buttons === 0) this.element.classList.toggle('is-over-ring', this.hitRing(event) !== null);
      return;
    }
    if (event.pointerId !== drag.pointerId || drag.raw) return;
    this.turnTo(drag, event);
  };

  /** The ring at the angle the pointer's travel from the press gives. */
  private turnTo(drag: Drag, at: ScreenPoint): void {
    const along = (at.clientX - drag.startX) * drag.direction.x + (at.clientY - drag.startY) * drag.direction.y;
    const degrees = drag.startAngle + along / drag.pxPerRad / DEG;
    this.intents.setRigAngle(drag.angleIndex, Number(degrees.toFixed(DRAG_DECIMALS)));
  }

  private readonly onRawMove = (event: PointerEvent): void => {
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    drag.raw = true;
    const at = { clientX: event.clientX, clientY: event.clientY };
    if (this.drawnEarly) {
      this.latest = at;
      return;
    }
    this.latest = null;
    this.turnTo(drag, at);
    this.drawNow();
    this.drawnEarly = true;
    requestAnimationFrame(this.frameBegan);
  };

  /** A frame began after a raw move was drawn: the next raw move is drawn at once again. */
  private readonly frameBegan = (): void => {
    this.drawnEarly = false;
    const kept = this.latest;
    if (!kept) return;
    // No raw move in the whole interval since: the hand stopped, and the latest is drawn now.
    requestAnimationFrame(() => {
      if (this.latest !== kept || !this.drag || this.drawnEarly) return;
      this.latest = null;
      this.turnTo(this.drag, kept);
      this.drawNow();
    });
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    this.fingers.delete(event.pointerId);
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    if (this.latest) this.turnTo(drag, this.latest);
    this.latest = null;
    this.drag = null;
    this.intents.endGesture(drag.gesture);
    this.element.classList.remove('is-dragging-ring');
    if (this.element.hasPointerCapture(event.pointerId)) this.element.releasePointerCapture(event.pointerId);
  };
}
