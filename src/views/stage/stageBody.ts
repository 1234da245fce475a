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
import { label, LabelPool, paintAxes, setDots, setPolyline, shellDisc, thickSegments, wireSphere, worldAxes, type ThickLine } from '../viewKit';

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

/** Dots at the keys' nose directions, merged into one mesh per sphere; the selected key gets a larger yellow dot. */
export interface KeyMarks {
  readonly radius: number;
  readonly material: THREE.MeshBasicMaterial;
  readonly selected: THREE.MeshBasicMaterial;
}

export class StageBody {
  readonly group = new THREE.Group();
  private readonly body = createBody();
  private readonly shell = shellDisc(TRACE_RADIUS);
  private readonly wire = wireSphere(TRACE_RADIUS);
  private readonly axes: THREE.Group;
  private readonly trace: ThickLine = thickSegments(TRACE_WIDTH_PX);
  /** The other method's trace, thin and faint, for comparison when side by side. */
  private readonly otherTrace: ThickLine = thickSegments(OTHER_TRACE_WIDTH_PX);
  private readonly tip = new THREE.Mesh(new THREE.SphereGeometry(0.075, 10, 6), unlitMaterial());
  /** The top's path (dashed) and where the top points now. */
  private readonly topTrace: ThickLine = thickSegments(OTHER_TRACE_WIDTH_PX + 0.5, TOP_DASH);
  private readonly topTip = new THREE.Mesh(new THREE.SphereGeometry(0.045, 8, 5), unlitMaterial());
  private methods: [Method, Method] = ['euler', 'slerp'];
  /** The method the name label says (null: not written yet). */
  private named: Method | null = null;
  /** The key dots (one mesh, written in place) and their labels. */
  private readonly keyDots = new THREE.Group();
  private readonly keyDotMesh: THREE.Mesh;
  private readonly keyLabels = new LabelPool(this.keyDots);
  private readonly selectedDot: THREE.Mesh;
  private keyPoints: Vec3[] = [];
  private readonly name: CSS2DObject = label('', 'view-label-method', [0.5, 1], LABEL_PRIORITY.method);
  private readonly q3 = new THREE.Quaternion();

  /** Axis names only on the first sphere, to keep the labels few. */
  constructor(axisNames: boolean, private readonly marks: KeyMarks) {
    this.body.scale.setScalar(BODY_SCALE);
    this.selectedDot = new THREE.Mesh(new THREE.SphereGeometry(marks.radius * 1.6, 10, 6), marks.selected);
    this.selectedDot.visible = false;
    this.keyDotMesh = new THREE.Mesh(new THREE.BufferGeometry(), marks.material);
    this.keyDots.add(this.keyDotMesh);
    this.name.position.set(0, 0, TRACE_RADIUS + 0.2);
    this.axes = worldAxes(TRACE_RADIUS, TRACE_RADIUS + 0.35, axisNames ? ['x', 'y', 'z'] : null);
    this.group.add(this.shell, this.wire, this.axes, this.body, this.trace, this.otherTrace, this.tip, this.topTrace, this.topTip, this.keyDots, this.selectedDot, this.name);
  }

  /** Traces (polylines of x,y,z points) of this method's nose and top, and of the other method's nose. */
  setPaths(scene: Scene, method: Method, other: Method, traces: { nose: Float32Array; top: Float32Array; otherNose: Float32Array }): void {
    setPolyline(this.trace, traces.nose);
    setPolyline(this.topTrace, traces.top);
    setPolyline(this.otherTrace, traces.otherNose);
    // A drag sets the paths every step; the name (a DOM write, and its layout) only changes with the method.
    if (this.named !== method) {
      this.name.element.textContent = METHOD_LABELS[method];
      this.name.element.style.setProperty('--method-color', methodVar(method));
      this.named = method;
    }
    this.methods = [method, other];
    const points = scene.keyframes.map((key) => rotate(key.q, NOSE));
    setDots(this.keyDotMesh, points.map((p) => [p.x, p.y, p.z] as const), this.marks.radius);
    this.keyLabels.begin();
    points.forEach((p, k) => {
      const tag = this.keyLabels.take(`K${k + 1}`, 'view-label-key', [-0.2, 1.1], LABEL_PRIORITY.key);
      tag.position.set(p.x, p.y, p.z);
      tag.userData.key = k;
    });
    this.keyLabels.end();
    this.keyPoints = points;
  }


  /** The methods the body and traces are painted for (setPaths may change them; then paint again). */
  get paintedFor(): readonly [Method, Method] {
    return this.methods;
  }

  /** Every colour from the palette: the method's for its body and traces, the other's faint beside them. */
  paint(palette: ViewPalette): void {
    const [method, other] = this.methods;
    const color = palette.methods[method];
    paintBody(this.body, color);
    for (const part of [this.trace.material, this.tip.material, this.topTip.material]) part.color.setHex(color);
    this.topTrace.material.color.setHex(faint(palette, color, TOP_TRACE_STRENGTH));
    this.otherTrace.material.color.setHex(faint(palette, palette.methods[other], OTHER_TRACE_STRENGTH));
    this.shell.material.color.setHex(faint(palette, palette.shell, SHELL_STRENGTH));
    this.wire.material.color.setHex(faint(palette, palette.wire, WIRE_STRENGTH));
    paintAxes(this.axes, palette);
  }

  /** The selected keyframe (editor, timeline) lights up. */
  highlight(selected: number | null): void {
    const p = selected === null ? undefined : this.keyPoints[selected];
    this.selectedDot.visible = p !== undefined && this.keyDots.visible;
    if (p) this.selectedDot.position.set(p.x, p.y, p.z);
    for (const child of this.keyDots.children) {
      if (!(child instanceof THREE.Mesh)) (child as CSS2DObject).element.classList.toggle('view-label-key-selected', child.userData.key === selected);
    }
  }

  pose(q: Quat): void {
    this.body.quaternion.copy(this.q3.set(q.x, q.y, q.z, q.w));
    const p = rotate(q, NOSE);
    this.tip.position.set(p.x, p.y, p.z);
    const top = rotate(q, TOP);
    this.topTip.position.set(top.x, top.y, top.z);
  }

  /** As the ghost of an overlay (translucent, no sphere or keys of its own), or solid. */
  setGhost(ghost: boolean): void {
    const material = this.body.material;
    material.transparent = ghost;
    material.opacity = ghost ? GHOST_OPACITY : 1;
    material.depthWrite = !ghost;
    material.needsUpdate = true;
    this.selectedDot.visible = this.selectedDot.visible && !ghost;
    this.shell.visible = !ghost;
    this.wire.visible = !ghost;
    this.keyDots.visible = !ghost;
  }

  /** Side by side, each sphere carries its method's name and the other's faint trace. */
  setSideBySide(side: boolean): void {
    this.otherTrace.visible = side;
    this.name.visible = side;
  }
}
