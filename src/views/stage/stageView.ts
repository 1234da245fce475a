// The stage: one airplane per compared method (./stageBody.ts), side by side or overlaid as
// solid and ghost, each inside a translucent sphere on which its nose tip leaves the path it
// travels over the whole key range; the keys' nose directions are marked K1…Kn, so the
// geodesic (SLERP: great-circle arcs) and the detour (Euler angles) can be compared at a
// glance. Traces are rebuilt when the scene changes; a frame turns the bodies and moves the
// tip markers. World frame: z up, as in the rig (bodyModel's nose +x, top +z).
import * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { angleBetween, type Method } from '../../math';
import { noseTrace, pathLength, samplePath, samplesPerSegmentOf } from '../../model/paths';
import { orientationAtPlayhead } from '../../model/sampling';
import { betweenKeysHeld, isWithheld, WITHHELD_TEXT } from '../../model/lessonSession';
import { DEG, type Scene } from '../../model/scene';
import type { AppState } from '../../model/store';
import { button, el } from '../../dom/el';
import { t } from '../../i18n';
import { fmt, fmtSeconds } from '../../text/format';
import { colorName, METHOD_LABELS } from '../../text/methods';
import { methodVar } from '../../theme';
import { stageFull, stageLive } from '../../text/viewText';
import { cooperativeTouch } from '../touchGestures';
import { View3D } from '../view3d';
import { ViewNarrator } from '../viewNarrator';
import { addLights, orbitControls, toolbar } from '../viewKit';
import { FOV_DEG, SIDE_OFFSET, stageFit, type StageLayout } from './stageFit';
import { NOSE, StageBody, TOP } from './stageBody';


/** Trace samples per key-to-key segment: on a sphere a few hundred pixels across, 24 chords are within a tenth of a pixel of the curve. */
const TRACE_SAMPLES_PER_SEGMENT = 24;
const VIEW_DIRECTION = new THREE.Vector3(0.42, -1, 0.5).normalize();

function legendItem(className: string, color: string, text: string): HTMLLIElement {
  const li = el('li');
  const span = el('span', className);
  span.style.setProperty('--mark', color);
  span.setAttribute('aria-hidden', 'true');
  li.append(span, document.createTextNode(text));
  return li;
}

class StageView extends View3D {
  readonly camera = new THREE.PerspectiveCamera(FOV_DEG, 1.5, 0.1, 100);
  private readonly controls: OrbitControls;
  private readonly bodies: [StageBody, StageBody];
  private readonly legend = el('ul', 'view-legend view-legend-bottom');
  private readonly layoutButton: HTMLButtonElement;
  private layout: StageLayout = 'side';
  private built: Scene | null = null;
  private builtLayout: StageLayout | null = null;
  private builtSelected: number | null | undefined;
  private lengths: [number, number] = [0, 0];
  private readonly narrator: ViewNarrator;

  constructor(element: HTMLElement, requestRender: () => void) {
    super(element, requestRender);
    addLights(this.scene);
    this.camera.up.set(0, 0, 1);
    this.controls = orbitControls(this.camera, element, 2, 16, this.cameraMoved);
    cooperativeTouch(element, this.controls);
    this.bodies = [new StageBody(true), new StageBody(false)];
    for (const body of this.bodies) this.scene.add(body.group);
    element.append(this.legend);
    const bar = toolbar(element, t('stage.options'));
    this.layoutButton = button(t('stage.overlay'), () => this.setLayout(this.layout === 'side' ? 'overlay' : 'side'), {
      pressed: false, label: t('stage.overlayLabel'),
    });
    this.narrator = new ViewNarrator(element, 'stage', {
      live: (state) => stageLive(state.scene, state.time, NOSE),
      full: (state) => stageFull(state.scene, state.time, NOSE, this.layout),
    }, ['quaternion', 'path-measures', 'interpolation', 'lock-combination']);
    bar.append(this.layoutButton, button(t('view.reset'), () => this.placeCamera(), { label: t('stage.resetLabel') }), this.narrator.toggle);
    this.placeCamera();
    this.controls.saveState();
  }

  /** The camera home and the bodies side by side, as on a fresh page. */
  resetView(): void {
    if (this.layout !== 'side') this.setLayout('side');
    else this.placeCamera();
  }

  private placeCamera(): void {
    this.controls.target.set(0, 0, 0);
    this.camera.position.copy(VIEW_DIRECTION).multiplyScalar(stageFit(this.layout, this.size.width, this.size.height).distance);
    this.camera.lookAt(0, 0, 0);
    this.controls.update();
    this.cameraMoved();
  }

  private setLayout(next: StageLayout): void {
    this.layout = next;
    this.layoutButton.setAttribute('aria-pressed', String(next === 'overlay'));
    this.placeCamera();
    this.narrator.refresh();
  }

  /** A new shape (presenter mode, a resized window): keep the orbit, refit the distance. */
  protected override resized(width: number, height: number): void {
    this.camera.position.setLength(stageFit(this.layout, width, height).distance);
    this.controls.update();
    // The bodies' line apart follows the view's shape.
    this.builtLayout = null;
  }

  protected paint(): void {
    for (const body of this.bodies) body.paint(this.palette);
  }

  protected draw(state: AppState): void {
    if (this.built !== state.scene) this.rebuild(state.scene);
    if (this.builtSelected !== state.selected) {
      for (const body of this.bodies) body.highlight(state.selected);
      this.builtSelected = state.selected;
    }
    if (this.builtLayout !== this.layout) this.arrange(state.scene.compare);
    this.describe(this.words(state, this.pose(state)));
    this.narrator.update(state);
  }

  private rebuild(scene: Scene): void {
    const traceSamples = Math.min(TRACE_SAMPLES_PER_SEGMENT, samplesPerSegmentOf(scene));
    const paths = scene.compare.map((m) => samplePath(scene, m, traceSamples));
    const noses = paths.map((p) => noseTrace(p, NOSE));
    const tops = paths.map((p) => noseTrace(p, TOP));
    this.lengths = [pathLength(samplePath(scene, scene.compare[0])), pathLength(samplePath(scene, scene.compare[1]))];
    this.bodies.forEach((body, i) => {
      const [method, other] = [scene.compare[i]!, scene.compare[1 - i]!];
      // Colours follow the compared methods (and the palette, paint()), not every scene: a drag rebuilds every step.
      const repaint = this.built === null || body.paintedFor[0] !== method || body.paintedFor[1] !== other;
      body.setPaths(scene, method, other, { nose: noses[i]!, top: tops[i]!, otherNose: noses[1 - i]! });
      if (repaint) body.paint(this.palette);
    });
    // The bodies' places and the legend follow the compared methods (and the layout), not every scene.
    if (scene.compare[0] !== this.built?.compare[0] || scene.compare[1] !== this.built.compare[1]) this.builtLayout = null;
    this.built = scene;
    this.builtSelected = undefined;
    this.labelsDirty = true;
  }

  /** Side by side along the camera's right-hand direction at home, so the two sit left and right. */
  private arrange(compare: readonly [Method, Method]): void {
    const right = new THREE.Vector3().crossVectors(VIEW_DIRECTION, this.camera.up).normalize().negate();
    const up = new THREE.Vector3().crossVectors(right, VIEW_DIRECTION.clone().negate()).normalize();
    const { angle } = stageFit(this.layout, this.size.width, this.size.height);
    // From the first body to the second: rightwards, and down by `angle`.
    const apart = right.multiplyScalar(Math.cos(angle)).addScaledVector(up, -Math.sin(angle));
    const overlay = this.layout === 'overlay';
    this.bodies.forEach((body, i) => {
      if (overlay) body.group.position.set(0, 0, 0);
      else body.group.position.copy(apart).multiplyScalar(i === 0 ? -SIDE_OFFSET : SIDE_OFFSET);
      body.setSideBySide(!overlay);
    });
    this.bodies[1].setGhost(overlay);
    // Side by side, each sphere carries its method's name; overlaid, the legend also says which body is which.
    this.legend.replaceChildren(
      ...(overlay
        ? [
            legendItem('legend-mark', methodVar(compare[0]), t('stage.solid', { method: METHOD_LABELS[compare[0]] })),
            legendItem('legend-mark', methodVar(compare[1]), t('stage.ghost', { method: METHOD_LABELS[compare[1]] })),
          ]
        : []),
      legendItem('legend-mark', 'var(--view-ink)', t('stage.nosePath')),
      legendItem('legend-mark legend-mark-faint legend-mark-dashed', 'var(--view-ink)', t('stage.topPath')),
    );
    this.builtLayout = this.layout;
    this.labelsDirty = true;
  }

  /** Turns both bodies to the playhead; returns the angle between them. */
  private pose(state: AppState): number {
    const s = state.scene;
    const qs = s.compare.map((m) => orientationAtPlayhead(s, m, state.time));
    this.bodies.forEach((body, i) => body.pose(qs[i]!));
    return angleBetween(qs[0]!, qs[1]!);
  }

  private words(state: AppState, apart: number): string {
    const [a, b] = state.scene.compare;
    // An open question about the paths (their lengths, or where the bodies are between keys) holds those numbers back.
    const apartText = betweenKeysHeld(state.session, state.scene, state.time)
      ? t('stage.apartHeld', { held: WITHHELD_TEXT })
      : t('stage.apart', { angle: fmt(apart / DEG, 0) });
    const lengths = isWithheld(state.session, 'path-measures')
      ? t('stage.lengthsHeld', { first: METHOD_LABELS[a], second: METHOD_LABELS[b], held: WITHHELD_TEXT })
      : t('stage.lengths', { first: METHOD_LABELS[a], second: METHOD_LABELS[b], firstTurns: fmt(this.lengths[0] / DEG, 0), secondTurns: fmt(this.lengths[1] / DEG, 0) });
    return t('stage.words', {
      first: METHOD_LABELS[a], firstColor: colorName(a), second: METHOD_LABELS[b], secondColor: colorName(b),
      overlaid: this.layout === 'side' ? 'no' : 'yes', time: fmtSeconds(state.time), apart: apartText, lengths,
    });
  }
}

/** The layout starts 'side' (by side); the toggle button inside the view switches it to 'overlay'. */
export function createStage(element: HTMLElement, requestRender: () => void): View3D {
  return new StageView(element, requestRender);
}
