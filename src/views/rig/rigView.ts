// The gimbal rig view: three nested rings for the scene's Euler order and frame, the airplane
// on the inner ring, a world-axes gizmo, the locked rings lit in lock and the weak (in lock:
// lost) axis as a double arrow (./rigParts.ts), an overlay with the order, the angles and the
// lock banner, ring dragging (./rigDrag.ts), and the "turn about the lost axis" animation. It
// draws exactly the angles of getState().gimbal (gimbalAt).
import * as THREE from 'three';
import './rigView.css';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { t } from '../../i18n';
import { ANGLE_NAMES, AXIS_NAMES } from '../../model/rigRings';
import { rigState, rigStateOf, type RigState } from '../../model/rigState';
import type { Degrees3, Scene } from '../../model/scene';
import type { AppState } from '../../model/store';
import { button, el, setAttr, setStyle, setText } from '../../dom/el';
import { fmt } from '../../text/format';
import { combinationText, describeRig, formatSpan } from '../../text/rigText';
import { isWithheld, rigAnglesHeld } from '../../model/lessonSession';
import { lockPassStep, lockPassText, rigFull, rigLive, ringGapDeg } from '../../text/viewText';
import { ViewNarrator, type Narration } from '../viewNarrator';
import { afterFrame } from '../afterFrame';
import type { StateSource, ViewIntents } from '../intents';
import type { RenderHost } from '../renderHost';
import { cooperativeTouch } from '../touchGestures';
import { View3D } from '../view3d';
import { orbitControls } from '../viewKit';
import { RingDrag } from './rigDrag';
import { RingKeys } from './rigKeys';
import { rigCameraDistance, rigViewOffset, RIG_CAMERA_FOV_DEG, RIG_CAMERA_POSITION } from './rigLayout';
import type { ViewPalette } from '../palette';
import { axisColor, cssColor, RigParts } from './rigParts';

const DEFAULT_CAMERA = new THREE.Vector3(...RIG_CAMERA_POSITION);

/** Duration of the "turn about the lost axis" animation, and how long its end pose stays. */
const TURN_MS = 1600;
const TURN_HOLD_MS = 1200;
/** The banner's distance from the view's foot and from the rig above it. */
const BANNER_GAP_PX = 14;

interface TurnAnimation {
  readonly path: readonly Degrees3[];
  readonly started: number;
  readonly scene: Scene;
  readonly time: number;
  readonly reduced: boolean;
}

/** Room kept between the words at the top left and the buttons at the top right (px). */
const HEADER_GAP_PX = 12;
/** The gap between Reset view and Describe (rigView.css, .rig-actions). */
const ACTIONS_GAP_PX = 4;

/**
 * Where Reset view and Describe go so they lie on none of the view's words at its top left (the
 * title, the order caption, then the legend), in any language and at any width: in a row at the
 * top right when the title and caption leave room for both; else one above the other there, when
 * the title, caption and legend leave room for the wider; else in a row, with the words moved
 * down below them. The view gets `rig-head-stacked` or `rig-head-below` (rigView.css).
 */
export function fitRigHeader(element: HTMLElement, actions: HTMLElement, head: readonly HTMLElement[], legend: HTMLElement): void {
  const title = element.querySelector<HTMLElement>(':scope > .view-title');
  const buttons = Array.from(actions.children) as HTMLElement[];
  if (element.clientWidth === 0 || buttons.length === 0) return;
  const left = element.getBoundingClientRect().left + element.clientLeft;
  // How far right each run of words reaches, from the view's left edge.
  const widest = (els: readonly (HTMLElement | null)[]) => Math.max(0, ...els.map((e) => (e ? e.getBoundingClientRect().right - left : 0)));
  const margin = left + element.clientWidth - actions.getBoundingClientRect().right;
  const room = element.clientWidth - margin - HEADER_GAP_PX;
  const widths = buttons.map((b) => b.getBoundingClientRect().width);
  const row = widths.reduce((sum, w) => sum + w, 0) + ACTIONS_GAP_PX * (buttons.length - 1);
  const column = Math.max(...widths);
  const top = widest([title, ...head]);
  const stacked = top + row > room && top + column <= room && widest([title, ...head, ...(Array.from(legend.children) as HTMLElement[])]) + column <= room;
  const below = top + row > room && !stacked;
  element.classList.toggle('rig-head-stacked', stacked);
  element.classList.toggle('rig-head-below', below);
  element.style.setProperty('--rig-head-drop', below ? `${actions.offsetHeight + ACTIONS_GAP_PX}px` : '0px');
}

/** The DOM over the rig: order caption, one legend line per angle (also its ring's keyboard slider), the lock banner, Reset view and Describe. */
class RigOverlay {
  private readonly caption = el('p', 'rig-order-caption');
  readonly banner = el('p', 'rig-banner');
  private readonly legend: HTMLElement[] = [];
  private readonly keys: RingKeys;
  private orderKey = '';

  constructor(element: HTMLElement, resetView: () => void, describe: HTMLButtonElement, keys: (lines: HTMLElement[], hint: HTMLElement) => RingKeys) {
    const overlay = el('div', 'rig-overlay');
    const reset = button(t('view.reset'), resetView, { className: 'rig-reset' });
    const actions = el('div', 'rig-actions');
    actions.append(reset, describe);
    // Overlay controls keep their pointer events from the orbit controls and ring drags.
    actions.addEventListener('pointerdown', (event) => event.stopPropagation());
    const legend = el('div', 'rig-legend');
    for (let i = 0; i < 3; i++) this.legend.push(legend.appendChild(el('p', 'rig-legend-line')));
    const hint = el('p', 'visually-hidden');
    this.keys = keys(this.legend, hint);
    overlay.append(this.caption, legend, hint, this.banner, actions);
    element.append(overlay);
    const fit = () => fitRigHeader(element, actions, [this.caption], legend);
    this.fitHeader = fit;
    const resizes = new ResizeObserver(fit);
    resizes.observe(element);
    resizes.observe(actions);
  }

  /** Keeps the title, caption and legend clear of Reset view and Describe (fitRigHeader). */
  private readonly fitHeader: () => void;

  show(rig: RigState, locked: boolean, lockState: RigState, palette: ViewPalette, held = false, anglesHeld = false): void {
    const orderKey = `${rig.frame} ${rig.order}`;
    if (orderKey !== this.orderKey) {
      this.caption.textContent = t('order.caption', { frame: rig.frame, order: rig.order });
      this.fitHeader();
    }
    this.orderKey = orderKey;
    // A drag redraws this every frame: only what changed is written.
    rig.rings.forEach((spec, k) => {
      const lit = locked && k !== 1;
      const line = this.legend[spec.angle]!;
      setText(line, `${ANGLE_NAMES[spec.angle]} = ${anglesHeld ? '?' : `${fmt(rig.angles[spec.angle], 1)}°`} (${AXIS_NAMES[spec.axis]})`);
      setStyle(line, 'color', cssColor(lit ? palette.lock : axisColor(palette, spec.axis)));
      setAttr(line, 'title', t('rig.ringTitle', { ring: String(k), axis: AXIS_NAMES[spec.axis] }));
      line.classList.toggle('is-locked', lit);
    });
    this.keys.show(rig, anglesHeld);
    this.banner.classList.toggle('is-locked', locked);
    setText(this.banner, locked
      ? held ? t('rig.bannerHeld') : t('rig.banner', { combination: combinationText(lockState.measure.combination) })
      : t('rig.gauge', { span: formatSpan(lockState.measure.span) }));
  }
}

class RigView extends View3D {
  readonly camera = new THREE.PerspectiveCamera(RIG_CAMERA_FOV_DEG, 1.5, 0.1, 100);
  private readonly controls: OrbitControls;
  private readonly parts: RigParts;
  private readonly overlay: RigOverlay;
  private lastScene: Scene | null = null;
  /** Pixels kept at the foot for the lock banner (its height and its gaps). */
  private band = 0;
  private lastTime = NaN;
  /** Whether the open question asks which combination survives a lock (then the banner does not say). */
  private held = false;
  private anglesHeld = false;
  /** The lesson session last drawn: an open question decides what the labels and banner may say. */
  private lastSession: AppState['session'] | null = null;
  private shown: RigState | null = null;
  private turn: TurnAnimation | null = null;

  constructor(element: HTMLElement, private readonly state: StateSource, intents: ViewIntents, requestRender: () => void, describe: HTMLButtonElement, drawNow: () => void) {
    super(element, requestRender, 'rig-labels');
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(DEFAULT_CAMERA);
    this.camera.lookAt(0, 0, 0);
    this.scene.add(this.camera);
    this.parts = new RigParts(this.scene, this.camera);
    const free = () => this.turn === null;
    this.overlay = new RigOverlay(element, () => this.resetView(), describe, (lines, hint) => new RingKeys(lines, hint, state, intents, free, drawNow));
    const drag = new RingDrag(element, this.camera, this.parts.rings, state, intents, free, drawNow);
    this.controls = orbitControls(this.camera, element, 4, 18, this.cameraMoved);
    // The lock banner has a band of its own at the foot: the rig is drawn in the room above.
    new ResizeObserver(() => {
      const band = Math.ceil(this.overlay.banner.offsetHeight) + BANNER_GAP_PX;
      if (band === this.band) return;
      this.band = band;
      element.dataset.band = String(band);
      this.resized(this.size.width, this.size.height);
      this.cameraMoved();
    }).observe(this.overlay.banner);
    cooperativeTouch(element, this.controls, 'rig', { grab: (pointerId, at) => drag.grab(pointerId, at) });
  }

  protected override resized(width: number, height: number): void {
    this.camera.aspect = width / height;
    // The rig's centre moves right, clear of the legend on the left.
    const offset = rigViewOffset(this.band);
    this.camera.setViewOffset(width, height, offset.x, offset.y, width, height);
    // A tall, narrow view (presenter mode) moves the camera back until the outer ring fits its width.
    this.camera.position.setLength(this.fitDistance());
    this.controls.update();
  }

  private fitDistance(): number {
    return rigCameraDistance(this.size.width, this.size.height, this.band);
  }

  resetView(): void {
    this.camera.position.copy(DEFAULT_CAMERA).setLength(this.fitDistance());
    this.controls.target.set(0, 0, 0);
    this.controls.update();
    this.cameraMoved();
  }

  playTurn(path: readonly Degrees3[]): void {
    const { scene, time } = this.state.get();
    const reduced = window.matchMedia('(prefers-reduced-motion: reduce)').matches;
    this.turn = { path, started: performance.now(), scene, time, reduced };
    this.requestRender();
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
    // Draw every frame while the rings move; while the end pose holds, one frame when it ends.
    if (u < 1) requestAnimationFrame(() => this.requestRender());
    else setTimeout(() => this.requestRender(), moving + TURN_HOLD_MS - elapsed + 1);
    return turn.path[Math.round(u * (turn.path.length - 1))]!;
  }

  protected draw(state: AppState): void {
    this.parts.placeGizmo();
    const turning = this.turnAngles(state);
    const start = this.shown;
    if (turning && start) {
      this.show(rigStateOf(start.order, start.frame, { angles: turning, locked: false }), start);
      return;
    }
    if (state.scene === this.lastScene && state.time === this.lastTime && state.session === this.lastSession) return;
    this.lastScene = state.scene;
    this.lastTime = state.time;
    this.lastSession = state.session;
    const rig = rigState(state.scene, state.time);
    this.held = isWithheld(state.session, 'lock-combination');
    this.anglesHeld = rigAnglesHeld(state.session, state.scene, rig.locked, state.time);
    this.show(rig, rig);
    this.shown = rig;
  }

  protected paint(): void {
    this.parts.paint(this.palette);
    // The rings take their colours from the palette when they are posed.
    this.lastScene = null;
  }

  /** Draws `rig`'s angles; the lock highlight, banner and weak axis come from `lockState`. */
  private show(rig: RigState, lockState: RigState): void {
    this.parts.pose(rig, lockState, this.anglesHeld);
    this.overlay.show(rig, lockState.locked, lockState, this.palette, this.held, this.anglesHeld);
    this.labelsDirty = true;
  }
}

export interface GimbalRig {
  /** Plays a turn of the body (angle triples in degrees, start first) on the rig, if it is drawn. */
  playTurn(path: readonly Degrees3[]): void;
}

/** The rig's words: its live description, the full one, and a pass near the lock said once while playing. */
function rigNarration(): Narration {
  let near = false;
  return {
    live: ({ scene, time }) => rigLive(rigState(scene, time)),
    full: ({ scene, time }) => rigFull(rigState(scene, time)),
    alert: ({ scene, time, playing }) => {
      const rig = rigState(scene, time);
      const step = lockPassStep(near, ringGapDeg(rig));
      near = step.near;
      return playing && step.entered ? lockPassText(rig, time) : null;
    },
  };
}

/**
 * Mounts the rig into its view region and keeps the region's aria-label telling the rig's
 * state in words, and its live description; without WebGL (host null) those words are all there is.
 */
export function mountGimbalRig(
  element: HTMLElement,
  state: StateSource & { subscribe(listener: () => void): unknown; readonly gestureOpen?: boolean },
  intents: ViewIntents,
  host: RenderHost | null,
): GimbalRig {
  let last = '';
  const narrator = new ViewNarrator(element, 'rig', rigNarration(), ['lock-combination', 'euler-angles', 'interpolation'], true);
  const describe = () => {
    const { scene, time, session } = state.get();
    const rig = rigState(scene, time);
    const text = describeRig(rig, isWithheld(session, 'lock-combination'), rigAnglesHeld(session, scene, rig.locked, time));
    if (text !== last) element.setAttribute('aria-label', (last = text));
    narrator.update(state.get());
  };
  describe();
  // In a drag, the words follow right after the frame that shows the rings (../afterFrame.ts).
  state.subscribe(() => (state.gestureOpen ? afterFrame(describe) : describe()));
  if (!host) {
    // No drawing, but the words: Describe sits where it sits over a drawn rig.
    const actions = el('div', 'rig-actions');
    actions.append(narrator.toggle);
    element.append(actions);
    return { playTurn: () => undefined };
  }
  const view = new RigView(element, state, intents, host.requestRender, narrator.toggle, host.drawNow);
  host.add(view);
  return { playTurn: (path) => view.playTurn(path) };
}
