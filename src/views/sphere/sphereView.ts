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
import { orientationAtPlayhead } from '../../model/sampling';
import type { Scene } from '../../model/scene';
import type { AppState, SphereMode } from '../../model/store';
import { colorName, METHOD_LABELS } from '../../text/methods';
import type { ViewIntents } from '../intents';
import { LABEL_PRIORITY, type MergeTag } from '../labelLayer';
import { unlitMaterial } from '../materials';
import { faint } from '../palette';
import { cooperativeTouch } from '../touchGestures';
import { View3D } from '../view3d';
import { addLights, axesLine, dot, expandByDot, label, LabelPool, lineVertices, orbitControls, paintAxes, setDotList, setLineColor, setLineParts, setSegments, setThickness, shellDisc, thickLines, wireSphere, worldAxes, type Dot } from '../viewKit';
import { keyRepresentatives, projectS3, s3Segments } from './s3Coordinates';
import { SphereLegend } from './sphereLegend';
import { sphereFull, sphereLive } from '../../text/viewText';
import { ViewNarrator } from '../viewNarrator';
import { t } from '../../i18n';
import { fmtSeconds } from '../../text/format';

/** Home camera direction: z up as in the other views, a three-quarter view. */
const HOME_DIRECTION = new THREE.Vector3(1.55, -3.3, 1.45).normalize();
/** Framing: the content's bounding sphere fills the view up to this fraction, so there is a margin around it. */
const FRAME_FILL = 0.86;
/** The framed region is never smaller than this radius around the content (the identity is always in it). */
const MIN_FRAME_RADIUS = 0.12;
/** Content smaller than this fraction of the framed radius is a speck: frame again, closer. */
const SPECK = 0.45;
/** The identity marker's arms: longer than a key dot's radius, so it shows around a key that sits on it. */
const IDENTITY_ARM = 0.085;
const KEY_RADIUS = 0.045;
/** The framed radius at which the markers have their nominal size; framed closer, they shrink with it, so they keep their size on screen. */
const MARKER_NOMINAL_RADIUS = 1;
/** The first method's playhead is the larger dot, so both stay visible where the paths meet. */
const PLAYHEAD_RADII = [0.07, 0.05] as const;
const PATH_WIDTH_PX = 3.5;
const ANTIPODE_WIDTH_PX = 2;
/** How strongly the faint parts show over the background (1 = the full colour). */
const ANTIPODE_STRENGTH = 0.45;
const ANTIPODE_DOT_STRENGTH = 0.55;
const ANTIPODE_KEY_STRENGTH = 0.7;
const REFERENCE_STRENGTH = 0.5;
const SHELL_STRENGTH = 0.06;
const WIRE_STRENGTH = 0.42;
/** Path samples per key-to-key segment: enough for smooth arcs even where the projection stretches them. */
const PATH_SAMPLES_PER_SEGMENT = 32;

/** A path drawn: the two compared methods', then SLERP's as the reference (its parts of `paths`: k, and k + 3 for its antipode). */
interface Track {
  method: Method;
  lifted: Quat[];
}

/** An antipode's playhead dot is this much smaller than its method's. */
const ANTIPODE_PLAYHEAD = 0.75;

class SphereView extends View3D {
  readonly camera = new THREE.PerspectiveCamera(40, 1.5, 0.05, 100);
  private readonly controls: OrbitControls;
  private readonly legend: SphereLegend;
  private readonly narrator: ViewNarrator;
  private readonly shell = shellDisc(1);
  private readonly wire = wireSphere(1);
  /** The axes, and (their line's part ORIGIN_PART) the identity, the centre of the stereographic view, as a small cross unlike any key's dot. */
  private readonly axes = worldAxes(0, 1.35, ['x (i)', 'y (j)', 'z (k)'], [{ widthPx: 2.5 }]);
  /** The region the camera frames: centre and radius. */
  private framed = new THREE.Sphere(new THREE.Vector3(), 0);
  /**
   * The keys' dots, their antipodes', the selected key's larger yellow dot, then the playheads
   * (where the compared methods are now, and their antipodes): one mesh (one draw call),
   * written each frame from the playheads on (`markDots`: the keys' dots, then the playheads').
   */
  private readonly marks = new THREE.Mesh(new THREE.BufferGeometry(), unlitMaterial());
  private readonly markDots: Dot[] = [];
  /** How many of `markDots` are the keys' (and whether the mesh holds them as they are now). */
  private keyDotCount = 0;
  private keyDotsWritten = false;
  /** The selected key's dot, where there is one. */
  private selectedPoint: readonly [number, number, number] | null = null;
  private keyPoints: (readonly [number, number, number] | null)[] = [];
  private readonly keyLabels = new THREE.Group();
  private readonly keyLabelPool = new LabelPool(this.keyLabels);
  /** The two compared methods, and SLERP's arcs as a thin reference when SLERP is not compared. */
  private readonly tracks: [Track, Track, Track] = [{ method: 'slerp', lifted: [] }, { method: 'slerp', lifted: [] }, { method: 'slerp', lifted: [] }];
  /** Every path in one mesh (one draw call): the tracks' lines (parts 0–2), then their antipodes' (3–5). */
  private readonly paths = thickLines([
    { widthPx: PATH_WIDTH_PX }, { widthPx: PATH_WIDTH_PX }, { widthPx: 2 },
    { widthPx: ANTIPODE_WIDTH_PX }, { widthPx: ANTIPODE_WIDTH_PX }, { widthPx: ANTIPODE_WIDTH_PX },
  ]);
  /** The playheads' dots (method, method, antipode, antipode), kept so that a frame makes none. */
  private readonly playheadDots: Dot[] = [dot(0, 0, 0, 0, null, true), dot(0, 0, 0, 0, null, true), dot(0, 0, 0, 0), dot(0, 0, 0, 0)];
  private built: { scene: Scene; mode: SphereMode; antipodes: boolean } | null = null;
  private builtSelected: number | null | undefined;
  private antipodesShown = false;
  private readonly point = new Float32Array(3);
  /** The key dots' centres (keys, then antipodes), kept to redraw the dots at a new marker size or colour. */
  private keyDots: [number, number, number][][] = [[], []];
  private markerScale = 1;

  constructor(element: HTMLElement, intents: ViewIntents, requestRender: () => void) {
    super(element, requestRender);
    this.camera.up.set(0, 0, 1);
    this.camera.position.copy(HOME_DIRECTION).multiplyScalar(3.9);
    this.camera.lookAt(0, 0, 0);
    setSegments(axesLine(this.axes), identityCross(1), ORIGIN_PART);
    const identity = label(t('sphere.identity'), 'view-label-note', [-0.2, -0.2], LABEL_PRIORITY.note);
    this.controls = orbitControls(this.camera, element, 1.2, 14, this.cameraMoved);
    cooperativeTouch(element, this.controls);
    // The unit sphere: in stereographic mode the 180° turns (w = 0); in the ball its boundary.
    this.scene.add(this.shell, this.wire, this.axes, identity);
    // Nothing here is lit, but three keys its shader programs on the scene's lights: with the
    // same lights as the other views, the S³ view reuses their programs instead of compiling its own.
    addLights(this.scene);
    this.scene.add(this.marks, this.keyLabels, this.paths);
    this.narrator = new ViewNarrator(element, 'sphere', {
      live: (state) => sphereLive(state.scene, state.time),
      full: (state) => sphereFull(state.scene, state.time, state.view.sphereMode, state.view.antipodes),
    }, ['path-measures', 'interpolation', 'quaternion']);
    this.legend = new SphereLegend(element, {
      setView: (patch) => intents.setView(patch),
      antipodesShown: () => this.antipodesShown,
      resetView: () => this.frame(HOME_DIRECTION),
      folded: () => this.legendFolded(),
      extra: [this.narrator.toggle],
    });
  }

  /** The legend folded or unfolded: frame the content again in the space it leaves, and keep the labels clear of it. */
  private legendFolded(): void {
    this.relabel();
    if (this.framed.radius > 0) this.frame(this.camera.position.clone().sub(this.controls.target).normalize(), this.framed);
  }

  protected paint(state: AppState): void {
    const p = this.palette;
    this.shell.material.color.setHex(faint(p, p.shell, SHELL_STRENGTH));
    this.wire.material.color.setHex(faint(p, p.wire, WIRE_STRENGTH));
    paintAxes(this.axes, p);
    setLineColor(axesLine(this.axes), ORIGIN_PART, p.wire);
    this.drawKeyDots();
    this.paintTracks(state.scene);
  }

  /** The compared methods' colours on their paths (the playheads take theirs when placed); SLERP's reference arcs faint. */
  private paintTracks(scene: Scene): void {
    const p = this.palette;
    const withReference = scene.compare[0] !== 'slerp' && scene.compare[1] !== 'slerp';
    this.tracks.forEach((track, i) => {
      const color = p.methods[track.method];
      setLineColor(this.paths, i, i === 2 && withReference ? faint(p, color, REFERENCE_STRENGTH) : color);
      setLineColor(this.paths, 3 + i, faint(p, color, ANTIPODE_STRENGTH));
    });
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
    this.narrator.update(state);
  }

  private rebuild(scene: Scene, mode: SphereMode, antipodes: boolean): void {
    const reps = keyRepresentatives(scene);
    const withReference = scene.compare[0] !== 'slerp' && scene.compare[1] !== 'slerp';
    this.rebuildTracks(scene, reps[0]!, mode, antipodes, withReference);
    this.paintTracks(scene);
    const reachedAsAntipode = this.rebuildKeys(scene, reps, mode, antipodes);
    this.shell.visible = mode === 'ball';
    this.legend.show({ scene, mode, antipodes, withReference, reachedAsAntipode: reachedAsAntipode.some(Boolean) });
    // A scene put in whole (a lesson, a preset, a link, an import) shares no key with the last one: frame it afresh.
    const previous = this.built?.scene.keyframes;
    this.frameContent(previous === undefined || !scene.keyframes.some((key) => previous.includes(key)));
    this.built = { scene, mode, antipodes };
    this.builtSelected = undefined;
    this.labelsDirty = true;
  }

  private rebuildTracks(scene: Scene, start: Quat, mode: SphereMode, antipodes: boolean, withReference: boolean): void {
    const methods: Method[] = [scene.compare[0], scene.compare[1], 'slerp'];
    const lines: Float32Array[] = [];
    const antipodeLines: Float32Array[] = [];
    this.tracks.forEach((track, i) => {
      const method = methods[i]!;
      const shown = i < 2 || withReference;
      track.method = method;
      track.lifted = signContinuous(samplePath(scene, method, pathSamples(scene)).quats, start);
      lines.push(shown ? s3Segments(track.lifted, mode, false) : NO_SEGMENTS);
      antipodeLines.push(shown && antipodes ? s3Segments(track.lifted, mode, true) : NO_SEGMENTS);
    });
    setLineParts(this.paths, [...lines, ...antipodeLines], false);
  }

  /**
   * The keyframes, and their antipodes when asked for. A path that reaches a key as −K (the
   * same rotation, the other sign) gets −K marked even with the antipodes hidden, so the curve
   * never ends in an unexplained point; in the ball K and −K are one point anyway. Returns,
   * per key, whether a path reaches it as −K.
   */
  private rebuildKeys(scene: Scene, reps: readonly Quat[], mode: SphereMode, antipodes: boolean): boolean[] {
    this.keyLabelPool.begin();
    const perSegment = pathSamples(scene);
    const reachedAsAntipode = reps.map((q, i) =>
      this.tracks.slice(0, 2).some((track) => {
        const p = track.lifted[i * perSegment]!;
        return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < 0;
      }),
    );
    const point = this.point;
    const dots: [number, number, number][][] = [[], []];
    this.keyPoints = reps.map(() => null);
    reps.forEach((q, i) => {
      for (const antipode of [false, true]) {
        const shown = !antipode || antipodes || (mode === 'stereographic' && reachedAsAntipode[i]!);
        if (!shown || !projectS3(q, mode, antipode, point)) continue;
        const p = [point[0]!, point[1]!, point[2]!] as [number, number, number];
        dots[antipode ? 1 : 0]!.push(p);
        if (!antipode) this.keyPoints[i] = p;
        const tag = antipode
          ? this.keyLabelPool.take(`−K${i + 1}`, 'view-label-antipode', [-0.15, 1.1], LABEL_PRIORITY.antipode)
          : this.keyLabelPool.take(`K${i + 1}`, 'view-label-key', [-0.15, 1.1], LABEL_PRIORITY.key);
        tag.position.set(...p);
        tag.userData.key = i;
        // Keys whose marks coincide on screen (a double cover, a still stretch) share one label.
        tag.userData.merge = { group: antipode ? 'antipode' : 'key', prefix: antipode ? '−K' : 'K', index: i } satisfies MergeTag;
      }
    });
    this.keyLabelPool.end();
    this.keyDots = dots;
    this.drawKeyDots();
    return reachedAsAntipode;
  }

  /** The key dots, their antipodes' and the selected key's, at the marker size, in the palette's colours (drawn with the playheads). */
  private drawKeyDots(): void {
    const p = this.palette;
    const radius = KEY_RADIUS * this.markerScale;
    const antipodeColor = faint(p, p.antipodeKey, ANTIPODE_KEY_STRENGTH);
    const dots = this.markDots;
    dots.length = 0;
    for (const [x, y, z] of this.keyDots[0]!) dots.push(dot(x, y, z, radius, p.key));
    for (const [x, y, z] of this.keyDots[1]!) dots.push(dot(x, y, z, radius, antipodeColor));
    const selected = this.selectedPoint;
    if (selected) dots.push(dot(selected[0], selected[1], selected[2], radius * 1.5, p.lock, true));
    this.keyDotCount = dots.length;
    this.keyDotsWritten = false;
  }

  /** Key dots, playheads and the identity marker keep their size on screen however close the content is framed. */
  private scaleMarkers(framedRadius: number): void {
    const scale = Math.min(1, framedRadius / MARKER_NOMINAL_RADIUS);
    if (scale === this.markerScale) return;
    this.markerScale = scale;
    setThickness(this.paths, scale);
    setThickness(axesLine(this.axes), scale);
    setSegments(axesLine(this.axes), identityCross(scale), ORIGIN_PART);
    this.drawKeyDots();
  }

  /**
   * The bounding sphere of the paths, the keys, their antipodes −K and the identity. The
   * antipodes' paths run out towards infinity near −1 and are left to run off the view.
   */
  private contentSphere(): THREE.Sphere {
    const box = new THREE.Box3().expandByPoint(new THREE.Vector3());
    const p = new THREE.Vector3();
    const expand = (mesh: THREE.Mesh, first: number, count: number) => {
      const position = mesh.geometry.getAttribute('position');
      if (!mesh.visible || !position) return;
      for (let i = first; i < first + count; i++) box.expandByPoint(p.fromBufferAttribute(position, i));
    };
    // The tracks' lines (not their antipodes'), and the key dots and their antipodes' (not the selected key's larger dot).
    for (let part = 0; part < 3; part++) {
      const { first, count } = lineVertices(this.paths, part);
      expand(this.paths, first, count);
    }
    const keyDots = this.keyDots[0]!.length + this.keyDots[1]!.length;
    for (let k = 0; k < keyDots; k++) expandByDot(box, this.markDots[k]!);
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    sphere.radius = Math.max(sphere.radius, MIN_FRAME_RADIUS);
    return sphere;
  }

  /**
   * On a scene change: frames the content again when it no longer fits the framed region, or
   * has become a speck in it; small edits (a drag) leave the camera where it is. A new scene is always framed.
   */
  private frameContent(newScene: boolean): void {
    const content = this.contentSphere();
    const f = this.framed;
    const fits = f.radius > 0 && content.center.distanceTo(f.center) + content.radius <= f.radius * 1.02;
    if (!newScene && fits && content.radius >= SPECK * f.radius) return;
    this.frame(this.camera.position.clone().sub(this.controls.target).normalize(), content);
  }

  /**
   * The part of the view the picture may use: right of the legend, below the title, above
   * the toolbar (on a view too narrow for that, the whole width).
   */
  private freeRect(): { left: number; top: number; right: number; bottom: number } {
    const { width, height } = this.size;
    const origin = this.element.getBoundingClientRect();
    const rect = (selector: string) => this.element.querySelector(selector)?.getBoundingClientRect();
    const legend = rect('.view-legend');
    const title = rect('.view-title');
    const bar = rect('.view-toolbar');
    const legendRight = legend && legend.width > 0 ? legend.right - origin.left : 0;
    const left = legendRight < width * 0.45 ? legendRight : 0;
    const top = title && title.height > 0 ? title.bottom - origin.top : 0;
    const bottom = bar && bar.height > 0 ? bar.top - origin.top : height;
    return bottom - top > height * 0.4 ? { left, top, right: width, bottom } : { left, top: 0, right: width, bottom: height };
  }

  /** Looks along `direction` at the content's bounding sphere, centred in the free part of the view and filling FRAME_FILL of it. */
  resetView(): void {
    this.legend.reset();
    this.frame(HOME_DIRECTION);
  }

  private frame(direction: THREE.Vector3, content = this.contentSphere()): void {
    this.framed = content;
    this.scaleMarkers(content.radius);
    const { width, height } = this.size;
    const free = this.freeRect();
    // Move the picture's centre to the free rectangle's centre.
    this.camera.setViewOffset(width, height, width / 2 - (free.left + free.right) / 2, height / 2 - (free.top + free.bottom) / 2, width, height);
    const tanV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const tanH = tanV * (width / Math.max(1, height));
    const half = Math.min(Math.atan((tanV * (free.bottom - free.top)) / height), Math.atan((tanH * (free.right - free.left)) / width));
    const distance = content.radius / Math.sin(half) / FRAME_FILL;
    this.controls.target.copy(content.center);
    this.camera.position.copy(content.center).addScaledVector(direction, distance);
    this.controls.minDistance = Math.min(1.2, distance * 0.3);
    this.controls.maxDistance = Math.max(14, distance * 3);
    this.controls.update();
    this.cameraMoved();
  }

  protected override resized(): void {
    if (this.framed.radius > 0) this.frame(this.camera.position.clone().sub(this.controls.target).normalize(), this.framed);
  }

  private highlightSelected(selected: number | null): void {
    const p = selected === null ? null : this.keyPoints[selected] ?? null;
    if (p !== this.selectedPoint) {
      this.selectedPoint = p;
      this.drawKeyDots();
    }
    for (const tag of this.keyLabels.children as CSS2DObject[]) {
      tag.element.classList.toggle('view-label-key-selected', tag.userData.key === selected && tag.element.classList.contains('view-label-key'));
    }
    this.builtSelected = selected;
  }

  private placePlayheads(state: AppState): void {
    const s = state.scene;
    const index = nearestSampleIndex(s, state.time, pathSamples(s));
    const point = this.point;
    const p = this.palette;
    const shown = this.markDots;
    shown.length = this.keyDotCount;
    for (let i = 0; i < 2; i++) {
      const track = this.tracks[i]!;
      // Same sign as the drawn path, so the dot sits on its curve.
      const q = sameHemisphere(track.lifted[index]!, orientationAtPlayhead(s, track.method, state.time));
      const color = p.methods[track.method];
      const radius = PLAYHEAD_RADII[i as 0 | 1] * this.markerScale;
      if (projectS3(q, state.view.sphereMode, false, point)) shown.push(place(this.playheadDots[i]!, point, radius, color));
      if (state.view.antipodes && projectS3(q, state.view.sphereMode, true, point)) {
        shown.push(place(this.playheadDots[2 + i]!, point, radius * ANTIPODE_PLAYHEAD, faint(p, color, ANTIPODE_DOT_STRENGTH)));
      }
    }
    setDotList(this.marks, shown, this.keyDotsWritten ? this.keyDotCount : 0);
    this.keyDotsWritten = true;
  }
}

const NO_SEGMENTS = new Float32Array();
/** The identity cross's part of the axes' line. */
const ORIGIN_PART = 3;

/** The identity marker's three arms, at `scale` times their nominal length. */
function identityCross(scale: number): Float32Array {
  const a = IDENTITY_ARM * scale;
  return new Float32Array([-a, 0, 0, a, 0, 0, 0, -a, 0, 0, a, 0, 0, 0, -a, 0, 0, a]);
}

/** Moves a kept dot to `point`, with a radius and colour. */
function place(d: Dot, point: Float32Array, radius: number, color: number): Dot {
  d.x = point[0]!;
  d.y = point[1]!;
  d.z = point[2]!;
  d.radius = radius;
  d.color = color;
  return d;
}

/** Samples per segment of the drawn paths (the same grid for the tracks, their playheads and the keys on them). */
function pathSamples(scene: Scene): number {
  return Math.min(PATH_SAMPLES_PER_SEGMENT, samplesPerSegmentOf(scene));
}

function describeSphere(state: AppState): string {
  const s = state.scene;
  return t('sphere.words', {
    mode: state.view.sphereMode, count: s.keyframes.length, first: METHOD_LABELS[s.compare[0]], firstColor: colorName(s.compare[0]),
    second: METHOD_LABELS[s.compare[1]], secondColor: colorName(s.compare[1]), time: fmtSeconds(state.time), antipodes: state.view.antipodes ? 'yes' : 'no',
  });
}

export function createSphereProjection(element: HTMLElement, intents: ViewIntents, requestRender: () => void): View3D {
  return new SphereView(element, intents, requestRender);
}
