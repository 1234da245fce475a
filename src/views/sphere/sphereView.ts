// The S³ view: unit quaternions as points in 3D, either by stereographic projection from −1
// (identity at the centre, the 180° turns on the unit sphere) or as the w ≥ 0 ball (the
// coordinates are in ./s3Coordinates.ts). It shows the keyframes K1…Kn, each compared
// method's whole path (SLERP's arcs are projected great circles), the moving playhead points
// and, on demand, the antipodes −q. Paths are rebuilt when the scene or the view options
// change; a frame only moves the playhead points.
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { sameHemisphere, signContinuous, type Method, type Quat } from '../../math';
import { nearestSampleIndex, samplePath, samplesPerSegmentOf } from '../../model/paths';
import { orientationAt } from '../../model/sampling';
import type { Scene } from '../../model/scene';
import type { AppState, SphereMode } from '../../model/store';
import { colorName, METHOD_LABELS } from '../../text/methods';
import { LOCK_COLOR, METHOD_COLORS } from '../../theme';
import type { ViewIntents } from '../intents';
import { View3D } from '../view3d';
import { label, orbitControls, setSegments, thickSegments, wireSphere, worldAxes, type ThickLine } from '../viewKit';
import { keyRepresentatives, projectS3, s3Segments } from './s3Coordinates';
import { SphereLegend } from './sphereLegend';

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
  readonly dot: THREE.Mesh<THREE.SphereGeometry, THREE.MeshBasicMaterial>;
  readonly antipodeDot: THREE.Mesh<THREE.SphereGeometry, THREE.MeshBasicMaterial>;
}

function makePlayhead(radius: number): Playhead {
  const dot = new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  const antipodeDot = new THREE.Mesh(
    new THREE.SphereGeometry(radius * 0.75, 12, 8),
    new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.55 }),
  );
  antipodeDot.visible = false;
  return { dot, antipodeDot };
}

class SphereView extends View3D {
  readonly camera = new THREE.PerspectiveCamera(40, 1.5, 0.05, 100);
  private readonly controls: OrbitControls;
  private readonly legend: SphereLegend;
  private readonly shell = new THREE.Mesh(
    new THREE.SphereGeometry(1, 32, 16),
    new THREE.MeshBasicMaterial({ color: 0x6cb6ff, transparent: true, opacity: 0.06, depthWrite: false, side: THREE.BackSide }),
  );
  private readonly keyGeometry = new THREE.SphereGeometry(KEY_RADIUS, 12, 8);
  private readonly keyMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff });
  private readonly antipodeKeyMaterial = new THREE.MeshBasicMaterial({ color: 0xa8b3bf, transparent: true, opacity: 0.7 });
  private keyMesh = new THREE.InstancedMesh(this.keyGeometry, this.keyMaterial, 1);
  private antipodeKeyMesh = new THREE.InstancedMesh(this.keyGeometry, this.antipodeKeyMaterial, 1);
  private readonly keyLabels = new THREE.Group();
  /** The two compared methods, and SLERP's arcs as a thin reference when SLERP is not compared. */
  private readonly tracks: [Track, Track, Track];
  private readonly playheads: [Playhead, Playhead] = [makePlayhead(PLAYHEAD_RADII[0]), makePlayhead(PLAYHEAD_RADII[1])];
  private built: { scene: Scene; mode: SphereMode; antipodes: boolean } | null = null;
  private builtSelected: number | null | undefined;
  private antipodesShown = false;
  private readonly point = new Float32Array(3);

  constructor(element: HTMLElement, intents: ViewIntents, requestRender: () => void) {
    super(element, requestRender);
    this.camera.up.set(0, 0, 1);
    this.camera.setViewOffset(1, 1, VIEW_SHIFT.x, VIEW_SHIFT.y, 1, 1);
    this.camera.position.copy(HOME);
    this.camera.lookAt(0, 0, 0);
    this.controls = orbitControls(this.camera, element, 1.2, 14, this.cameraMoved);
    const origin = new THREE.Mesh(new THREE.SphereGeometry(0.025, 8, 6), new THREE.MeshBasicMaterial({ color: 0xffffff }));
    // The unit sphere: in stereographic mode the 180° turns (w = 0); in the ball its boundary.
    this.scene.add(this.shell, wireSphere(1, 0x8b98a8, 0.42), worldAxes(0, 1.35, ['x (i)', 'y (j)', 'z (k)']), origin);
    this.scene.add(this.keyMesh, this.antipodeKeyMesh, this.keyLabels);
    this.tracks = [this.makeTrack(false), this.makeTrack(false), this.makeTrack(true)];
    for (const p of this.playheads) this.scene.add(p.dot, p.antipodeDot);
    this.legend = new SphereLegend(element, (patch) => intents.setView(patch), () => this.antipodesShown, () => {
      this.controls.reset();
      this.cameraMoved();
    });
    this.controls.saveState();
  }

  private makeTrack(reference: boolean): Track {
    const line = thickSegments(0xffffff, reference ? 2 : PATH_WIDTH_PX, reference ? 0.5 : 1);
    const antipodeLine = thickSegments(0xffffff, ANTIPODE_WIDTH_PX, ANTIPODE_OPACITY);
    this.scene.add(line, antipodeLine);
    return { method: 'slerp', lifted: [], line, antipodeLine };
  }

  protected draw(state: AppState): void {
    this.antipodesShown = state.view.antipodes;
    const built = this.built;
    if (!built || built.scene !== state.scene || built.mode !== state.view.sphereMode || built.antipodes !== state.view.antipodes) {
      this.rebuild(state.scene, state.view.sphereMode, state.view.antipodes);
    }
    if (this.builtSelected !== state.selected) this.highlightSelected(state.selected);
    this.placePlayheads(state);
    this.describe(describeSphere(state));
  }

  private rebuild(scene: Scene, mode: SphereMode, antipodes: boolean): void {
    const reps = keyRepresentatives(scene);
    const withReference = scene.compare[0] !== 'slerp' && scene.compare[1] !== 'slerp';
    this.rebuildTracks(scene, reps[0]!, mode, antipodes, withReference);
    const reachedAsAntipode = this.rebuildKeys(scene, reps, mode, antipodes);
    this.shell.visible = mode === 'ball';
    this.legend.show({ scene, mode, antipodes, withReference, reachedAsAntipode: reachedAsAntipode.some(Boolean) });
    this.built = { scene, mode, antipodes };
    this.builtSelected = undefined;
    this.labelsDirty = true;
  }

  private rebuildTracks(scene: Scene, start: Quat, mode: SphereMode, antipodes: boolean, withReference: boolean): void {
    const methods: Method[] = [scene.compare[0], scene.compare[1], 'slerp'];
    this.tracks.forEach((track, i) => {
      const method = methods[i]!;
      const shown = i < 2 || withReference;
      track.method = method;
      track.lifted = signContinuous(samplePath(scene, method).quats, start);
      const color = METHOD_COLORS[method];
      const playhead = this.playheads[i];
      for (const object of [track.line, track.antipodeLine, ...(playhead ? [playhead.dot, playhead.antipodeDot] : [])]) {
        object.material.color.setHex(color);
      }
      setSegments(track.line, shown ? s3Segments(track.lifted, mode, false) : new Float32Array());
      setSegments(track.antipodeLine, shown && antipodes ? s3Segments(track.lifted, mode, true) : new Float32Array());
    });
  }

  /**
   * The keyframes, and their antipodes when asked for. A path that reaches a key as −K (the
   * same rotation, the other sign) gets −K marked even with the antipodes hidden, so the curve
   * never ends in an unexplained point; in the ball K and −K are one point anyway. Returns,
   * per key, whether a path reaches it as −K.
   */
  private rebuildKeys(scene: Scene, reps: readonly Quat[], mode: SphereMode, antipodes: boolean): boolean[] {
    this.scene.remove(this.keyMesh, this.antipodeKeyMesh);
    this.keyMesh.dispose();
    this.antipodeKeyMesh.dispose();
    this.keyMesh = new THREE.InstancedMesh(this.keyGeometry, this.keyMaterial, reps.length);
    this.antipodeKeyMesh = new THREE.InstancedMesh(this.keyGeometry, this.antipodeKeyMaterial, reps.length);
    this.keyLabels.clear();
    const perSegment = samplesPerSegmentOf(scene);
    const reachedAsAntipode = reps.map((q, i) =>
      this.tracks.slice(0, 2).some((track) => {
        const p = track.lifted[i * perSegment]!;
        return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0;
      }),
    );
    const matrix = new THREE.Matrix4();
    const point = this.point;
    reps.forEach((q, i) => {
      for (const [mesh, antipode] of [[this.keyMesh, false], [this.antipodeKeyMesh, true]] as const) {
        const shown = !antipode || antipodes || (mode === 'stereographic' && reachedAsAntipode[i]!);
        const ok = projectS3(q, mode, antipode, point) && shown;
        if (ok) matrix.makeTranslation(point[0]!, point[1]!, point[2]!);
        else matrix.makeScale(0, 0, 0);
        mesh.setMatrixAt(i, matrix);
        if (!ok) continue;
        const tag = label(antipode ? `−K${i + 1}` : `K${i + 1}`, antipode ? 'view-label-antipode' : 'view-label-key', [-0.15, 1.1]);
        tag.position.set(point[0]!, point[1]!, point[2]!);
        tag.userData.key = i;
        this.keyLabels.add(tag);
      }
    });
    this.antipodeKeyMesh.visible = antipodes || reachedAsAntipode.some(Boolean);
    this.scene.add(this.keyMesh, this.antipodeKeyMesh);
    return reachedAsAntipode;
  }

  private highlightSelected(selected: number | null): void {
    const white = new THREE.Color(0xffffff);
    const lock = new THREE.Color(LOCK_COLOR);
    for (let i = 0; i < this.keyMesh.count; i++) this.keyMesh.setColorAt(i, i === selected ? lock : white);
    if (this.keyMesh.instanceColor) this.keyMesh.instanceColor.needsUpdate = true;
    for (const tag of this.keyLabels.children as CSS2DObject[]) {
      tag.element.classList.toggle('view-label-key-selected', tag.userData.key === selected && tag.element.classList.contains('view-label-key'));
    }
    this.builtSelected = selected;
  }

  private placePlayheads(state: AppState): void {
    const s = state.scene;
    const index = nearestSampleIndex(s, state.time);
    const point = this.point;
    this.playheads.forEach((playhead, i) => {
      const track = this.tracks[i]!;
      // Same sign as the drawn path, so the dot sits on its curve.
      const q = sameHemisphere(track.lifted[index]!, orientationAt(s, track.method, state.time));
      playhead.dot.visible = projectS3(q, state.view.sphereMode, false, point);
      playhead.dot.position.set(point[0]!, point[1]!, point[2]!);
      playhead.antipodeDot.visible = state.view.antipodes && projectS3(q, state.view.sphereMode, true, point);
      playhead.antipodeDot.position.set(point[0]!, point[1]!, point[2]!);
    });
  }
}

function describeSphere(state: AppState): string {
  const s = state.scene;
  const mode =
    state.view.sphereMode === 'stereographic'
      ? 'stereographic projection from −1 (identity at the centre, 180° turns on the unit sphere)'
      : 'the w ≥ 0 ball (180° turns on its rim)';
  return (
    `S³ projection, ${mode}: ${s.keyframes.length} keyframes; ${METHOD_LABELS[s.compare[0]]} path (${colorName(s.compare[0])}) and ` +
    `${METHOD_LABELS[s.compare[1]]} path (${colorName(s.compare[1])}); playhead at t = ${state.time.toFixed(2)} s; ` +
    `antipodes −q ${state.view.antipodes ? 'shown' : 'hidden'}`
  );
}

export function createSphereProjection(element: HTMLElement, intents: ViewIntents, requestRender: () => void): View3D {
  return new SphereView(element, intents, requestRender);
}
