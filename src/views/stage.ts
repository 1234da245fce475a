// The stage: one airplane per compared method (src/views/bodyModel.ts), side by side or
// overlaid as solid and ghost, each inside a translucent sphere on which its nose tip leaves
// the path it travels over the whole key range; the keys' nose directions are marked K1…Kn,
// so the geodesic (SLERP: great-circle arcs) and the detour (Euler angles) can be compared
// at a glance. Traces are rebuilt when the scene changes; a frame turns the bodies and moves
// the tip markers. World frame: z up, as in the rig (bodyModel's nose +x, top +z).
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { angleBetween, rotate, type Method, type Vec3 } from '../math';
import { noseTrace, pathLength, samplePath } from '../model/paths';
import { orientationAt } from '../model/sampling';
import { DEG, type Scene } from '../model/scene';
import { colorName, METHOD_LABELS } from '../text/methods';
import type { AppState } from '../model/store';
import { LOCK_COLOR, METHOD_COLORS, METHOD_CSS, VIEW_BACKGROUND } from '../theme';
import { BODY_COLORS, BODY_HALF_LENGTH, createBody } from './bodyModel';
import type { View } from './renderHost';
import {
  button, label, type ThickLine, labelLayer, orbitControls, polylineSegments, setSegments, thickSegments, toolbar, ViewSize, wireSphere,
  worldAxes,
} from './viewKit';

type StageLayout = 'side' | 'overlay';

/** Radius of the sphere the nose tips trace (the body is scaled to sit just inside it). */
const TRACE_RADIUS = 1.1;
const NOSE: Vec3 = { x: TRACE_RADIUS, y: 0, z: 0 };
/** The top (fin side, body +z) also leaves a trace: a roll about the nose moves only the top. */
const TOP: Vec3 = { x: 0, y: 0, z: TRACE_RADIUS };
const TOP_DASH: [number, number] = [0.07, 0.05];
/** The nose cone's tip is at about 1.12 body units; this scale puts it at ~0.9 stage units. */
const BODY_SCALE = 0.8 / BODY_HALF_LENGTH;
/** Centre distance of each body from the middle when side by side. */
const SIDE_OFFSET = 1.3;
const TRACE_WIDTH_PX = 4;
const OTHER_TRACE_WIDTH_PX = 2;
const GHOST_OPACITY = 0.38;
const VIEW_DIRECTION = new THREE.Vector3(0.42, -1, 0.5).normalize();
const CAMERA_DISTANCE: Readonly<Record<StageLayout, number>> = { side: 6.4, overlay: 4.4 };
/** Distance × aspect that keeps the spheres' full width in view (fov 35°): narrow views back off. */
const FIT_WIDTH: Readonly<Record<StageLayout, number>> = { side: 9.8, overlay: 5.6 };

function fitDistance(layout: StageLayout, aspect: number): number {
  return Math.max(CAMERA_DISTANCE[layout], FIT_WIDTH[layout] / Math.max(aspect, 0.1));
}

interface Rig {
  readonly group: THREE.Group;
  readonly body: THREE.Group;
  readonly materials: THREE.MeshLambertMaterial[];
  readonly shell: THREE.Mesh;
  readonly wire: THREE.LineSegments;
  readonly trace: ThickLine;
  /** The other method's trace, thin and faint, for comparison when side by side. */
  readonly otherTrace: ThickLine;
  readonly tip: THREE.Mesh;
  /** The top's path (dashed) and where the top points now. */
  readonly topTrace: ThickLine;
  readonly topTip: THREE.Mesh;
  readonly keyDots: THREE.Group;
  readonly name: CSS2DObject;
}


function tintBody(materials: THREE.MeshLambertMaterial[], color: number): void {
  const method = new THREE.Color(color);
  for (const material of materials) {
    const hex = material.userData.baseColor as number;
    // The fuselage and fin take the method's colour; nose, canopy and wings keep theirs, so
    // nose and top stay recognisable.
    if (hex === BODY_COLORS.fuselage || hex === BODY_COLORS.fin) material.color.copy(method);
    else material.color.setHex(hex);
  }
}

/** The layout starts 'side' (by side); the toggle button inside the view switches it to 'overlay'. */
export function createStage(element: HTMLElement, requestRender: () => void): View {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(VIEW_BACKGROUND);
  scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x2a3140, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  const camera = new THREE.PerspectiveCamera(35, 1.5, 0.1, 100);
  camera.up.set(0, 0, 1);
  const size = new ViewSize(element, requestRender);
  const labels = labelLayer(element);
  // Labels are placed only when something moves them (camera, layout, scene, size), not per frame.
  let labelsDirty = true;
  const controls = orbitControls(camera, element, 2, 16, () => {
    labelsDirty = true;
    requestRender();
  });

  const keyGeometry = new THREE.SphereGeometry(0.04, 10, 8);
  const keyMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff });
  const selectedKeyMaterial = new THREE.MeshBasicMaterial({ color: LOCK_COLOR });

  /** Axis names only on the first sphere, to keep the labels few. */
  const makeRig = (axisNames: boolean): Rig => {
    const group = new THREE.Group();
    const body = createBody();
    body.scale.setScalar(BODY_SCALE);
    // Lambert shading instead of the body's standard (physically based) materials: two bodies
    // lit per pixel in software GL must stay within the frame budget.
    const materials: THREE.MeshLambertMaterial[] = [];
    body.traverse((object) => {
      if (object instanceof THREE.Mesh && object.material instanceof THREE.MeshStandardMaterial) {
        const lambert = new THREE.MeshLambertMaterial({ color: object.material.color });
        lambert.userData.baseColor = object.material.color.getHex();
        object.material.dispose();
        object.material = lambert;
        materials.push(lambert);
      }
    });
    const shell = new THREE.Mesh(
      new THREE.SphereGeometry(TRACE_RADIUS, 32, 16),
      new THREE.MeshBasicMaterial({ color: 0x9fb4cc, transparent: true, opacity: 0.1, depthWrite: false, side: THREE.BackSide }),
    );
    const wire = wireSphere(TRACE_RADIUS, 0x8b98a8, 0.3);
    const trace = thickSegments(0xffffff, TRACE_WIDTH_PX);
    const otherTrace = thickSegments(0xffffff, OTHER_TRACE_WIDTH_PX, 0.45);
    const tip = new THREE.Mesh(new THREE.SphereGeometry(0.075, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    const topTrace = thickSegments(0xffffff, OTHER_TRACE_WIDTH_PX + 0.5, 0.85, TOP_DASH);
    const topTip = new THREE.Mesh(new THREE.SphereGeometry(0.045, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    const keyDots = new THREE.Group();
    const name = label('', 'view-label-method', [0.5, 1]);
    name.position.set(0, 0, TRACE_RADIUS + 0.2);
    const axes = worldAxes(TRACE_RADIUS, TRACE_RADIUS + 0.35, axisNames ? ['x', 'y', 'z'] : null);
    group.add(shell, wire, axes, body, trace, otherTrace, tip, topTrace, topTip, keyDots, name);
    scene.add(group);
    return { group, body, materials, shell, wire, trace, otherTrace, tip, topTrace, topTip, keyDots, name };
  };
  const rigs: [Rig, Rig] = [makeRig(true), makeRig(false)];

  let layout: StageLayout = 'side';
  const legend = document.createElement('ul');
  legend.className = 'view-legend view-legend-bottom';
  let legendNames: [string, string] = ['', ''];
  let legendMethods: [Method, Method] = ['euler', 'slerp'];
  /** Side by side, each sphere carries its method's name; overlaid, the legend also says which body is which. */
  function fillLegend(overlay: boolean): void {
    const item = (mark: string, color: string, text: string) => {
      const li = document.createElement('li');
      const span = document.createElement('span');
      span.className = mark;
      span.style.setProperty('--mark', color);
      span.setAttribute('aria-hidden', 'true');
      li.append(span, document.createTextNode(text));
      return li;
    };
    legend.replaceChildren(
      ...(overlay
        ? [
            item('legend-mark', METHOD_CSS[legendMethods[0]], `solid: ${legendNames[0]}`),
            item('legend-mark', METHOD_CSS[legendMethods[1]], `ghost: ${legendNames[1]}`),
          ]
        : []),
      item('legend-mark', '#e6edf3', 'nose path'),
      item('legend-mark legend-mark-faint legend-mark-dashed', '#e6edf3', 'top (fin) path'),
    );
  }
  element.append(legend);
  const bar = toolbar(element, 'Stage options');
  const layoutButton = button('Overlay', () => setLayout(layout === 'side' ? 'overlay' : 'side'), false);
  layoutButton.setAttribute('aria-label', 'Overlay the two bodies (solid and ghost)');
  const resetButton = button('Reset view', () => {
    placeCamera();
    requestRender();
  });
  resetButton.setAttribute('aria-label', 'Reset the stage camera');
  bar.append(layoutButton, resetButton);

  let built: Scene | null = null;
  let builtLayout: StageLayout | null = null;
  let builtSelected: number | null | undefined;
  let sizeVersion = -1;
  let lastLabel = '';
  let lengths: [number, number] = [0, 0];
  const q3 = new THREE.Quaternion();

  function placeCamera(): void {
    controls.target.set(0, 0, 0);
    camera.position.copy(VIEW_DIRECTION).multiplyScalar(fitDistance(layout, size.width / Math.max(1, size.height)));
    camera.lookAt(0, 0, 0);
    controls.update();
    labelsDirty = true;
  }

  function setLayout(next: StageLayout): void {
    layout = next;
    layoutButton.setAttribute('aria-pressed', String(layout === 'overlay'));
    placeCamera();
    requestRender();
  }

  /** Side by side along the camera's right-hand direction at home, so the two sit left and right. */
  function arrange(): void {
    const right = new THREE.Vector3().crossVectors(VIEW_DIRECTION, camera.up).normalize().negate();
    rigs.forEach((rig, i) => {
      if (layout === 'side') rig.group.position.copy(right).multiplyScalar(i === 0 ? -SIDE_OFFSET : SIDE_OFFSET);
      else rig.group.position.set(0, 0, 0);
    });
    const overlay = layout === 'overlay';
    const ghost = rigs[1];
    for (const material of ghost.materials) {
      material.transparent = overlay;
      material.opacity = overlay ? GHOST_OPACITY : 1;
      material.depthWrite = !overlay;
      material.needsUpdate = true;
    }
    ghost.shell.visible = !overlay;
    ghost.wire.visible = !overlay;
    ghost.keyDots.visible = !overlay;
    fillLegend(overlay);
    for (const rig of rigs) {
      rig.otherTrace.visible = !overlay;
      rig.name.visible = !overlay;
    }
    builtLayout = layout;
    labelsDirty = true;
  }

  function rebuild(state: AppState): void {
    const s = state.scene;
    const paths = s.compare.map((m) => samplePath(s, m));
    const traces = paths.map((p) => polylineSegments(noseTrace(p, NOSE)));
    const topTraces = paths.map((p) => polylineSegments(noseTrace(p, TOP)));
    lengths = [pathLength(paths[0]!), pathLength(paths[1]!)];
    rigs.forEach((rig, i) => {
      const method: Method = s.compare[i]!;
      const other: Method = s.compare[1 - i]!;
      tintBody(rig.materials, METHOD_COLORS[method]);
      (rig.trace.material as THREE.Material & { color: THREE.Color }).color.setHex(METHOD_COLORS[method]);
      (rig.otherTrace.material as THREE.Material & { color: THREE.Color }).color.setHex(METHOD_COLORS[other]);
      ((rig.tip.material as THREE.MeshBasicMaterial).color).setHex(METHOD_COLORS[method]);
      (rig.topTrace.material as THREE.Material & { color: THREE.Color }).color.setHex(METHOD_COLORS[method]);
      ((rig.topTip.material as THREE.MeshBasicMaterial).color).setHex(METHOD_COLORS[method]);
      setSegments(rig.trace, traces[i]!);
      setSegments(rig.topTrace, topTraces[i]!);
      setSegments(rig.otherTrace, traces[1 - i]!);
      rig.name.element.textContent = METHOD_LABELS[method];
      rig.name.element.style.color = METHOD_CSS[method];
      rig.keyDots.clear();
      s.keyframes.forEach((key, k) => {
        const p = rotate(key.q, NOSE);
        const dot = new THREE.Mesh(keyGeometry, keyMaterial);
        dot.userData.key = k;
        dot.position.set(p.x, p.y, p.z);
        rig.keyDots.add(dot);
        const tag = label(`K${k + 1}`, 'view-label-key', [-0.2, 1.1]);
        tag.position.copy(dot.position);
        tag.userData.key = k;
        rig.keyDots.add(tag);
      });
    });
    legendNames = s.compare.map((m) => METHOD_LABELS[m]) as [string, string];
    legendMethods = [s.compare[0], s.compare[1]];
    built = s;
    builtLayout = null;
    builtSelected = undefined;
  }

  /** The selected keyframe (editor, timeline) lights up on both spheres. */
  function highlightSelected(selected: number | null): void {
    for (const rig of rigs) {
      for (const child of rig.keyDots.children) {
        const on = child.userData.key === selected;
        if (child instanceof THREE.Mesh) {
          child.material = on ? selectedKeyMaterial : keyMaterial;
          child.scale.setScalar(on ? 1.6 : 1);
        } else {
          (child as CSS2DObject).element.classList.toggle('view-label-key-selected', on);
        }
      }
    }
    builtSelected = selected;
  }

  function pose(state: AppState): number {
    const s = state.scene;
    const qs = s.compare.map((m) => orientationAt(s, m, state.time));
    rigs.forEach((rig, i) => {
      const q = qs[i]!;
      rig.body.quaternion.copy(q3.set(q.x, q.y, q.z, q.w));
      const p = rotate(q, NOSE);
      rig.tip.position.set(p.x, p.y, p.z);
      const top = rotate(q, TOP);
      rig.topTip.position.set(top.x, top.y, top.z);
    });
    return angleBetween(qs[0]!, qs[1]!);
  }

  function describe(state: AppState, apart: number): void {
    const s = state.scene;
    const [a, b] = s.compare;
    const text =
      `Stage: ${METHOD_LABELS[a]} (${colorName(a)}) and ${METHOD_LABELS[b]} (${colorName(b)}) bodies ` +
      `${layout === 'side' ? 'side by side' : `overlaid, ${METHOD_LABELS[b]} as a ghost`} at t = ${state.time.toFixed(2)} s, ` +
      `${(apart / DEG).toFixed(0)}° apart; nose paths on a sphere: ${METHOD_LABELS[a]} turns ${(lengths[0] / DEG).toFixed(0)}°, ` +
      `${METHOD_LABELS[b]} ${(lengths[1] / DEG).toFixed(0)}°`;
    if (text !== lastLabel) {
      element.setAttribute('aria-label', text);
      lastLabel = text;
    }
  }

  placeCamera();
  controls.saveState();

  return {
    element,
    scene,
    camera,
    update(state) {
      if (built !== state.scene) rebuild(state);
      if (builtSelected !== state.selected) highlightSelected(state.selected);
      if (builtLayout !== layout) arrange();
      describe(state, pose(state));
      if (size.version !== sizeVersion) {
        // A new shape (presenter mode, a resized window): keep the orbit, refit the distance.
        camera.position.setLength(fitDistance(layout, size.width / Math.max(1, size.height)));
        controls.update();
        labels.setSize(size.width, size.height);
        sizeVersion = size.version;
        labelsDirty = true;
      }
    },
    afterRender() {
      if (!labelsDirty) return;
      labels.render(scene, camera);
      labelsDirty = false;
    },
  };
}
