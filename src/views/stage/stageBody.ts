// One body of the stage: an airplane (../bodyModel.ts) inside a translucent sphere on which
// its nose tip, and dashed its top, leave the paths they travel over the whole key range, the
// other method's nose path faint beside it, and the keys' nose directions marked K1…Kn.
// Built once; `setPaths` redraws the traces for a scene, `pose` turns the body for a moment.
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { rotate, type Method, type Quat, type Vec3 } from '../../math';
import type { Scene } from '../../model/scene';
import { METHOD_LABELS } from '../../text/methods';
import { methodVar } from '../../theme';
import { BODY_HALF_LENGTH, createBody, paintBody } from '../bodyModel';
import { LABEL_PRIORITY } from '../labelLayer';
import { unlitMaterial } from '../materials';
import { faint, type ViewPalette } from '../palette';
import { dot, label, LabelPool, paintAxes, setDotList, setLineColor, setLineParts, shellDisc, thickLines, wireSphere, worldAxes, type Dot, type ThickLine } from '../viewKit';

/** Radius of the sphere the nose tips trace (the body is scaled to sit just inside it). */
export const TRACE_RADIUS = 1.1;
export const NOSE: Vec3 = { x: TRACE_RADIUS, y: 0, z: 0 };
/** The top (fin side, body +z) also leaves a trace: a roll about the nose moves only the top. */
export const TOP: Vec3 = { x: 0, y: 0, z: TRACE_RADIUS };
const TOP_DASH: [number, number] = [0.07, 0.05];
/** The nose cone's tip is at about 1.12 body units; this scale puts it at ~0.9 stage units. */
const BODY_SCALE = 0.8 / BODY_HALF_LENGTH;
const TRACE_WIDTH_PX = 4;
const OTHER_TRACE_WIDTH_PX = 2;
const GHOST_OPACITY = 0.38;
/** How strongly the faint parts show over the background (1 = the full colour). */
const SHELL_STRENGTH = 0.1;
const WIRE_STRENGTH = 0.3;
const OTHER_TRACE_STRENGTH = 0.45;
const TOP_TRACE_STRENGTH = 0.85;
/** The wire sphere's rings are 48-gons: at most 300 px across on a projector, within a third of a pixel of a circle. */
const WIRE_STEPS = 48;

/** The radius of the dots at the keys' nose directions (the selected key's is larger). */
const KEY_DOT_RADIUS = 0.04;

/** The parts of a body's traces (one mesh): its nose's, the other method's nose's, its top's. */
const NOSE_PART = 0;
const OTHER_PART = 1;
const TOP_PART = 2;
const NO_POINTS = new Float32Array();

export class StageBody {
  readonly group = new THREE.Group();
  private readonly body = createBody();
  private readonly shell = shellDisc(TRACE_RADIUS);
  private readonly wire = wireSphere(TRACE_RADIUS, WIRE_STEPS);
  private readonly axes: THREE.Group;
  /**
   * The traces, one mesh (one draw call): the nose's path, the other method's (thin and faint,
   * for comparison when side by side) and the top's (dashed).
   */
  private readonly traces: ThickLine = thickLines([
    { widthPx: TRACE_WIDTH_PX }, { widthPx: OTHER_TRACE_WIDTH_PX }, { widthPx: OTHER_TRACE_WIDTH_PX + 0.5, dash: TOP_DASH },
  ]);
  private traceParts: [Float32Array, Float32Array, Float32Array] = [NO_POINTS, NO_POINTS, NO_POINTS];
  private sideBySide = true;
  /**
   * The key dots, the selected key's larger yellow one, then where the nose and the top point
   * now: one mesh (one draw call), written by pose from the tips on (`markDots`: the keys' dots, then the tips).
   */
  private readonly marks = new THREE.Mesh(new THREE.BufferGeometry(), unlitMaterial());
  private readonly markDots: Dot[] = [];
  private readonly tipDots: [Dot, Dot] = [dot(0, 0, 0, 0.075, null, true), dot(0, 0, 0, 0.045)];
  /** How many of `markDots` are the keys' (and whether the mesh holds them as they are now). */
  private keyDotCount = 0;
  private keyDotsWritten = false;
  /** The ghost of an overlay shows no keys of its own. */
  private ghost = false;
  private methods: [Method, Method] = ['euler', 'slerp'];
  /** The method the name label says (null: not written yet). */
  private named: Method | null = null;
  /** The key labels (the key dots are drawn in `marks`). */
  private readonly keyTags = new THREE.Group();
  private readonly keyLabels = new LabelPool(this.keyTags);
  private keyPoints: Vec3[] = [];
  private selected: number | null = null;
  private palette: ViewPalette | null = null;
  private readonly name: CSS2DObject = label('', 'view-label-method', [0.5, 1], LABEL_PRIORITY.method);
  private readonly q3 = new THREE.Quaternion();

  /** Axis names only on the first sphere, to keep the labels few. */
  constructor(axisNames: boolean) {
    this.body.scale.setScalar(BODY_SCALE);
    this.name.position.set(0, 0, TRACE_RADIUS + 0.2);
    this.axes = worldAxes(TRACE_RADIUS, TRACE_RADIUS + 0.35, axisNames ? ['x', 'y', 'z'] : null);
    this.group.add(this.shell, this.wire, this.axes, this.body, this.traces, this.marks, this.keyTags, this.name);
  }

  /** Traces (polylines of x,y,z points) of this method's nose and top, and of the other method's nose. */
  setPaths(scene: Scene, method: Method, other: Method, traces: { nose: Float32Array; top: Float32Array; otherNose: Float32Array }): void {
    this.traceParts = [traces.nose, traces.otherNose, traces.top];
    this.writeTraces();
    // A drag sets the paths every step; the name (a DOM write, and its layout) only changes with the method.
    if (this.named !== method) {
      this.name.element.textContent = METHOD_LABELS[method];
      this.name.element.style.setProperty('--method-color', methodVar(method));
      this.named = method;
    }
    this.methods = [method, other];
    const points = scene.keyframes.map((key) => rotate(key.q, NOSE));
    this.keyPoints = points;
    this.drawKeyDots();
    this.keyLabels.begin();
    points.forEach((p, k) => {
      const tag = this.keyLabels.take(`K${k + 1}`, 'view-label-key', [-0.2, 1.1], LABEL_PRIORITY.key);
      tag.position.set(p.x, p.y, p.z);
      tag.userData.key = k;
    });
    this.keyLabels.end();
  }

  private writeTraces(): void {
    const [nose, other, top] = this.traceParts;
    setLineParts(this.traces, [nose, this.sideBySide ? other : NO_POINTS, top], true);
  }

  /** The key dots, and the selected key's larger yellow one (drawn with the tips, by pose). */
  private drawKeyDots(): void {
    const palette = this.palette;
    const dots = this.markDots;
    dots.length = 0;
    if (palette && !this.ghost) {
      const r = KEY_DOT_RADIUS;
      for (const p of this.keyPoints) dots.push(dot(p.x, p.y, p.z, r, palette.key));
      const s = this.selected === null ? undefined : this.keyPoints[this.selected];
      if (s) dots.push(dot(s.x, s.y, s.z, r * 1.6, palette.lock, true));
    }
    this.keyDotCount = dots.length;
    this.keyDotsWritten = false;
  }


  /** The methods the body and traces are painted for (setPaths may change them; then paint again). */
  get paintedFor(): readonly [Method, Method] {
    return this.methods;
  }

  /** Every colour from the palette: the method's for its body and traces, the other's faint beside them. */
  paint(palette: ViewPalette): void {
    const [method, other] = this.methods;
    const color = palette.methods[method];
    this.palette = palette;
    paintBody(this.body, color);
    this.tipDots[0].color = this.tipDots[1].color = color;
    setLineColor(this.traces, NOSE_PART, color);
    setLineColor(this.traces, TOP_PART, faint(palette, color, TOP_TRACE_STRENGTH));
    setLineColor(this.traces, OTHER_PART, faint(palette, palette.methods[other], OTHER_TRACE_STRENGTH));
    this.drawKeyDots();
    this.shell.material.color.setHex(faint(palette, palette.shell, SHELL_STRENGTH));
    this.wire.material.color.setHex(faint(palette, palette.wire, WIRE_STRENGTH));
    paintAxes(this.axes, palette);
  }

  /** The selected keyframe (editor, timeline) lights up. */
  highlight(selected: number | null): void {
    if (selected !== this.selected) {
      this.selected = selected;
      this.drawKeyDots();
    }
    for (const child of this.keyTags.children) {
      (child as CSS2DObject).element.classList.toggle('view-label-key-selected', child.userData.key === selected);
    }
  }

  pose(q: Quat): void {
    this.body.quaternion.copy(this.q3.set(q.x, q.y, q.z, q.w));
    const [tip, topTip] = this.tipDots;
    const p = rotate(q, NOSE);
    tip.x = p.x;
    tip.y = p.y;
    tip.z = p.z;
    const top = rotate(q, TOP);
    topTip.x = top.x;
    topTip.y = top.y;
    topTip.z = top.z;
    const dots = this.markDots;
    dots.length = this.keyDotCount;
    dots.push(tip, topTip);
    setDotList(this.marks, dots, this.keyDotsWritten ? this.keyDotCount : 0);
    this.keyDotsWritten = true;
  }

  /** As the ghost of an overlay (translucent, no sphere or keys of its own), or solid. */
  setGhost(ghost: boolean): void {
    const material = this.body.material;
    material.transparent = ghost;
    material.opacity = ghost ? GHOST_OPACITY : 1;
    material.depthWrite = !ghost;
    material.needsUpdate = true;
    if (ghost !== this.ghost) {
      this.ghost = ghost;
      this.drawKeyDots();
    }
    this.shell.visible = !ghost;
    this.wire.visible = !ghost;
    this.keyTags.visible = !ghost;
  }

  /** Side by side, each sphere carries its method's name and the other's faint trace. */
  setSideBySide(side: boolean): void {
    if (side !== this.sideBySide) {
      this.sideBySide = side;
      this.writeTraces();
    }
    this.name.visible = side;
  }
}
