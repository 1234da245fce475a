// The S³ view: unit quaternions as points in 3D, either by stereographic projection from −1
// (identity at the centre, the 180° turns on the unit sphere) or as the w ≥ 0 ball (the
// coordinates are in src/model/paths.ts, "Coordinates for the S³ view"). It shows the
// keyframes K1…Kn, each compared method's whole path (SLERP's arcs are projected great
// circles), the moving playhead points and, on demand, the antipodes −q. Paths are rebuilt
// when the scene or the view options change; a frame only moves the playhead points.
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Method, Quat } from '../math';
import type { Commands } from '../model/commands';
import {
  keyRepresentatives, projectS3, s3Segments, samplePath, samplesPerSegmentOf, signContinuous, type S3Mode,
} from '../model/paths';
import { orientationAt } from '../model/sampling';
import type { Scene } from '../model/scene';
import { colorName, METHOD_LABELS } from '../text/methods';
import type { AppState } from '../model/store';
import { LOCK_COLOR, METHOD_COLORS, METHOD_CSS, VIEW_BACKGROUND } from '../theme';
import type { View } from './renderHost';
import {
  button, label, type ThickLine, labelLayer, orbitControls, setSegments, thickSegments, toolbar, ViewSize, wireSphere, worldAxes,
} from './viewKit';

/** Home camera: z up as in the other views, the unit sphere filling most of the height. */
const HOME = new THREE.Vector3(1.55, -3.3, 1.45);
/** The picture is shifted right a little, clear of the legend down the left side. */
const VIEW_SHIFT = { x: -0.08, y: 0 } as const;
const KEY_RADIUS = 0.045;
/** The first method's playhead is the larger dot, so both stay visible where the paths meet. */
const PLAYHEAD_RADII = [0.07, 0.05] as const;
const PATH_WIDTH_PX = 3.5;
const ANTIPODE_WIDTH_PX = 2;
const ANTIPODE_OPACITY = 0.45;

interface Track {
  method: Method;
  lifted: Quat[];
  readonly line: ThickLine;
  readonly antipodeLine: ThickLine;
}

/** Where a compared method is now, and its antipode. */
interface Playhead {
  readonly dot: THREE.Mesh;
  readonly antipodeDot: THREE.Mesh;
}

export function createSphereProjection(element: HTMLElement, commands: Commands, requestRender: () => void): View {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(VIEW_BACKGROUND);
  const camera = new THREE.PerspectiveCamera(40, 1.5, 0.05, 100);
  camera.up.set(0, 0, 1);
  camera.setViewOffset(1, 1, VIEW_SHIFT.x, VIEW_SHIFT.y, 1, 1);
  camera.position.copy(HOME);
  camera.lookAt(0, 0, 0);

  const size = new ViewSize(element, requestRender);
  const labels = labelLayer(element);
  // Labels are placed only when something moves them (camera, scene, options, size), not per frame.
  let labelsDirty = true;
  const controls = orbitControls(camera, element, 1.2, 14, () => {
    labelsDirty = true;
    requestRender();
  });

  // The unit sphere: in stereographic mode the 180° turns (w = 0); in the ball its boundary.
  const sphereLines = wireSphere(1, 0x8b98a8, 0.42);
  const shell = new THREE.Mesh(
    new THREE.SphereGeometry(1, 32, 16),
    new THREE.MeshBasicMaterial({ color: 0x6cb6ff, transparent: true, opacity: 0.06, depthWrite: false, side: THREE.BackSide }),
  );
  const axes = worldAxes(0, 1.35, ['x (i)', 'y (j)', 'z (k)']);
  const origin = new THREE.Mesh(new THREE.SphereGeometry(0.025, 8, 6), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  scene.add(shell, sphereLines, axes, origin);

  const keyGeometry = new THREE.SphereGeometry(KEY_RADIUS, 12, 8);
  const keyMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff });
  const antipodeKeyMaterial = new THREE.MeshBasicMaterial({ color: 0xa8b3bf, transparent: true, opacity: 0.7 });
  let keyMesh = new THREE.InstancedMesh(keyGeometry, keyMaterial, 1);
  let antipodeKeyMesh = new THREE.InstancedMesh(keyGeometry, antipodeKeyMaterial, 1);
  const keyLabels = new THREE.Group();
  scene.add(keyMesh, antipodeKeyMesh, keyLabels);

  const makeTrack = (reference: boolean): Track => {
    const line = thickSegments(0xffffff, reference ? 2 : PATH_WIDTH_PX, reference ? 0.5 : 1);
    const antipodeLine = thickSegments(0xffffff, ANTIPODE_WIDTH_PX, ANTIPODE_OPACITY);
    scene.add(line, antipodeLine);
    return { method: 'slerp', lifted: [], line, antipodeLine };
  };
  // Two compared methods, and SLERP's arcs as a thin reference when SLERP is not compared.
  const tracks: [Track, Track, Track] = [makeTrack(false), makeTrack(false), makeTrack(true)];
  const makePlayhead = (radius: number): Playhead => {
    const dot = new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    const antipodeDot = new THREE.Mesh(
      new THREE.SphereGeometry(radius * 0.75, 12, 8),
      new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.55 }),
    );
    antipodeDot.visible = false;
    scene.add(dot, antipodeDot);
    return { dot, antipodeDot };
  };
  const playheads: [Playhead, Playhead] = [makePlayhead(PLAYHEAD_RADII[0]), makePlayhead(PLAYHEAD_RADII[1])];

  // ── DOM: legend and toolbar ──
  const legend = document.createElement('ul');
  legend.className = 'view-legend view-legend-left';
  element.append(legend);
  const bar = toolbar(element, 'S³ view options');
  let current: AppState | null = null;
  const stereoButton = button('Stereographic', () => commands.setView({ sphereMode: 'stereographic' }), true);
  const ballButton = button('Ball w ≥ 0', () => commands.setView({ sphereMode: 'ball' }), false);
  const antipodeButton = button('Show −q', () => commands.setView({ antipodes: !(current?.view.antipodes ?? false) }), false);
  const resetButton = button('Reset view', () => {
    controls.reset();
    requestRender();
  });
  stereoButton.setAttribute('aria-label', 'Stereographic projection from −1');
  ballButton.setAttribute('aria-label', 'The w ≥ 0 ball');
  antipodeButton.setAttribute('aria-label', 'Show the antipodes −q');
  resetButton.setAttribute('aria-label', 'Reset the S³ camera');
  bar.append(stereoButton, ballButton, antipodeButton, resetButton);
  controls.saveState();

  let built: { scene: Scene; mode: S3Mode; antipodes: boolean } | null = null;
  let builtSelected: number | null | undefined;
  let sizeVersion = -1;
  let lastLabel = '';
  const point = new Float32Array(3);
  const matrix = new THREE.Matrix4();

  function legendItem(mark: HTMLElement, text: string): HTMLLIElement {
    const li = document.createElement('li');
    li.append(mark, document.createTextNode(text));
    return li;
  }
  function mark(kind: 'line' | 'faint' | 'dot' | 'ring', color = '#ffffff'): HTMLElement {
    const span = document.createElement('span');
    span.className = { line: 'legend-mark', faint: 'legend-mark legend-mark-faint', dot: 'legend-dot', ring: 'legend-ring' }[kind];
    span.style.setProperty('--mark', color);
    span.setAttribute('aria-hidden', 'true');
    return span;
  }

  function rebuild(state: AppState): void {
    const s = state.scene;
    const mode = state.view.sphereMode;
    const antipodes = state.view.antipodes;
    const reps = keyRepresentatives(s);
    const start = reps[0]!;
    const methods: Method[] = [s.compare[0], s.compare[1], 'slerp'];
    const withReference = s.compare[0] !== 'slerp' && s.compare[1] !== 'slerp';
    tracks.forEach((track, i) => {
      const method = methods[i]!;
      const shown = i < 2 || withReference;
      track.method = method;
      track.lifted = signContinuous(samplePath(s, method).quats, start);
      const color = METHOD_COLORS[method];
      const playhead = playheads[i];
      for (const object of [track.line, track.antipodeLine, ...(playhead ? [playhead.dot, playhead.antipodeDot] : [])]) {
        ((object as THREE.Mesh).material as THREE.MeshBasicMaterial).color.setHex(color);
      }
      setSegments(track.line, shown ? s3Segments(track.lifted, mode, false) : new Float32Array());
      setSegments(track.antipodeLine, shown && antipodes ? s3Segments(track.lifted, mode, true) : new Float32Array());
    });

    // Keyframes, and their antipodes when asked for.
    scene.remove(keyMesh, antipodeKeyMesh);
    keyMesh.dispose();
    antipodeKeyMesh.dispose();
    keyMesh = new THREE.InstancedMesh(keyGeometry, keyMaterial, reps.length);
    antipodeKeyMesh = new THREE.InstancedMesh(keyGeometry, antipodeKeyMaterial, reps.length);
    keyLabels.clear();
    // A path that reaches a key as −K (the same rotation, the other sign) gets −K marked even
    // with the antipodes hidden, so the curve never ends in an unexplained point. In the ball,
    // K and −K are one point anyway.
    const perSegment = samplesPerSegmentOf(s);
    const reachedAsAntipode = reps.map((q, i) =>
      tracks.slice(0, 2).some((track) => {
        const p = track.lifted[i * perSegment]!;
        return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0;
      }),
    );
    reps.forEach((q, i) => {
      for (const [mesh, antipode] of [[keyMesh, false], [antipodeKeyMesh, true]] as const) {
        const shown = !antipode || antipodes || (mode === 'stereographic' && reachedAsAntipode[i]!);
        const ok = projectS3(q, mode, antipode, point) && shown;
        matrix.makeTranslation(point[0]!, point[1]!, point[2]!);
        if (!ok) matrix.makeScale(0, 0, 0);
        mesh.setMatrixAt(i, matrix);
        if (ok) {
          const tag = label(antipode ? `−K${i + 1}` : `K${i + 1}`, antipode ? 'view-label-antipode' : 'view-label-key', [-0.15, 1.1]);
          tag.position.set(point[0]!, point[1]!, point[2]!);
          tag.userData.key = i;
          keyLabels.add(tag);
        }
      }
    });
    antipodeKeyMesh.visible = antipodes || reachedAsAntipode.some(Boolean);
    scene.add(keyMesh, antipodeKeyMesh);
    builtSelected = undefined;

    shell.visible = mode === 'ball';
    const names = [METHOD_LABELS[s.compare[0]], METHOD_LABELS[s.compare[1]]];
    legend.replaceChildren(
      legendItem(mark('line', METHOD_CSS[s.compare[0]]), `${names[0]} path`),
      legendItem(mark('line', METHOD_CSS[s.compare[1]]), `${names[1]} path`),
      ...(withReference ? [legendItem(mark('faint', METHOD_CSS.slerp), 'SLERP arcs')] : []),
      legendItem(mark('dot'), `K1…K${reps.length} keyframes`),
      legendItem(mark('dot', METHOD_CSS[s.compare[0]]), 'now (playhead)'),
      ...(mode === 'stereographic'
        ? [legendItem(mark('ring'), 'sphere: 180° turns'), legendItem(mark('dot', '#ffffff'), 'centre: identity')]
        : [legendItem(mark('ring'), 'ball: w ≥ 0 halves'), legendItem(mark('ring'), 'rim: 180° turns')]),
      ...(antipodes ? [legendItem(mark('faint', '#c9d1d9'), mode === 'stereographic' ? 'faint: −q, same turns' : 'faint: −q, reflected')] : []),
      ...(!antipodes && mode === 'stereographic' && reachedAsAntipode.some(Boolean)
        ? [legendItem(mark('dot', '#a8b3bf'), '−K: reached as −q')]
        : []),
    );
    stereoButton.setAttribute('aria-pressed', String(mode === 'stereographic'));
    ballButton.setAttribute('aria-pressed', String(mode === 'ball'));
    antipodeButton.setAttribute('aria-pressed', String(antipodes));
    built = { scene: s, mode, antipodes };
    labelsDirty = true;
  }

  function highlightSelected(selected: number | null): void {
    const white = new THREE.Color(0xffffff);
    const lock = new THREE.Color(LOCK_COLOR);
    for (let i = 0; i < keyMesh.count; i++) keyMesh.setColorAt(i, i === selected ? lock : white);
    if (keyMesh.instanceColor) keyMesh.instanceColor.needsUpdate = true;
    for (const tag of keyLabels.children as CSS2DObject[]) {
      tag.element.classList.toggle('view-label-key-selected', tag.userData.key === selected && tag.element.classList.contains('view-label-key'));
    }
    builtSelected = selected;
  }

  /** The sample nearest `time` on the shared grid (binary search; no allocation). */
  function nearestIndex(times: Float64Array, time: number): number {
    let lo = 0;
    let hi = times.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (times[mid]! <= time) lo = mid;
      else hi = mid;
    }
    return time - times[lo]! < times[hi]! - time ? lo : hi;
  }

  function placePlayheads(state: AppState): void {
    const s = state.scene;
    const times = samplePath(s, s.compare[0]).times;
    const index = nearestIndex(times, state.time);
    playheads.forEach((playhead, i) => {
      const track = tracks[i]!;
      const raw = orientationAt(s, track.method, state.time);
      const near = track.lifted[index]!;
      // Same sign as the drawn path, so the dot sits on its curve.
      const sign = near.w * raw.w + near.x * raw.x + near.y * raw.y + near.z * raw.z < 0 ? -1 : 1;
      const q = { w: sign * raw.w, x: sign * raw.x, y: sign * raw.y, z: sign * raw.z };
      playhead.dot.visible = projectS3(q, state.view.sphereMode, false, point);
      playhead.dot.position.set(point[0]!, point[1]!, point[2]!);
      playhead.antipodeDot.visible = state.view.antipodes && projectS3(q, state.view.sphereMode, true, point);
      playhead.antipodeDot.position.set(point[0]!, point[1]!, point[2]!);
    });
  }

  function describe(state: AppState): void {
    const s = state.scene;
    const mode =
      state.view.sphereMode === 'stereographic'
        ? 'stereographic projection from −1 (identity at the centre, 180° turns on the unit sphere)'
        : 'the w ≥ 0 ball (180° turns on its rim)';
    const text =
      `S³ projection, ${mode}: ${s.keyframes.length} keyframes; ${METHOD_LABELS[s.compare[0]]} path (${colorName(s.compare[0])}) and ` +
      `${METHOD_LABELS[s.compare[1]]} path (${colorName(s.compare[1])}); playhead at t = ${state.time.toFixed(2)} s; ` +
      `antipodes −q ${state.view.antipodes ? 'shown' : 'hidden'}`;
    if (text !== lastLabel) {
      element.setAttribute('aria-label', text);
      lastLabel = text;
    }
  }

  return {
    element,
    scene,
    camera,
    update(state) {
      current = state;
      if (!built || built.scene !== state.scene || built.mode !== state.view.sphereMode || built.antipodes !== state.view.antipodes) {
        rebuild(state);
      }
      if (builtSelected !== state.selected) highlightSelected(state.selected);
      placePlayheads(state);
      describe(state);
      if (size.version !== sizeVersion) {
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
