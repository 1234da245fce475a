// One body of the stage: an airplane (../bodyModel.ts) inside a translucent sphere on which
// its nose tip, and dashed its top, leave the paths they travel over the whole key range, the
// other method's nose path faint beside it, and the keys' nose directions marked K1…Kn.
// Built once; `setPaths` redraws the traces for a scene, `pose` turns the body for a moment.
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { rotate, type Method, type Quat, type Vec3 } from '../../math';
import type { Scene } from '../../model/scene';
import { METHOD_LABELS } from '../../text/methods';
import { METHOD_COLORS, METHOD_CSS } from '../../theme';
import { BODY_COLORS, BODY_HALF_LENGTH, createBody } from '../bodyModel';
import { label, setSegments, thickSegments, wireSphere, worldAxes, type ThickLine } from '../viewKit';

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

export interface KeyMarks {
  readonly geometry: THREE.SphereGeometry;
  readonly material: THREE.MeshBasicMaterial;
  readonly selected: THREE.MeshBasicMaterial;
}

/**
 * Lambert shading instead of the body's standard (physically based) materials: two bodies
 * lit per pixel in software GL must stay within the frame budget.
 */
function lambertBody(body: THREE.Group): THREE.MeshLambertMaterial[] {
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
  return materials;
}

export class StageBody {
  readonly group = new THREE.Group();
  private readonly body = createBody();
  private readonly materials: THREE.MeshLambertMaterial[];
  private readonly shell = new THREE.Mesh(
    new THREE.SphereGeometry(TRACE_RADIUS, 32, 16),
    new THREE.MeshBasicMaterial({ color: 0x9fb4cc, transparent: true, opacity: 0.1, depthWrite: false, side: THREE.BackSide }),
  );
  private readonly wire = wireSphere(TRACE_RADIUS, 0x8b98a8, 0.3);
  private readonly trace: ThickLine = thickSegments(0xffffff, TRACE_WIDTH_PX);
  /** The other method's trace, thin and faint, for comparison when side by side. */
  private readonly otherTrace: ThickLine = thickSegments(0xffffff, OTHER_TRACE_WIDTH_PX, 0.45);
  private readonly tip = new THREE.Mesh(new THREE.SphereGeometry(0.075, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  /** The top's path (dashed) and where the top points now. */
  private readonly topTrace: ThickLine = thickSegments(0xffffff, OTHER_TRACE_WIDTH_PX + 0.5, 0.85, TOP_DASH);
  private readonly topTip = new THREE.Mesh(new THREE.SphereGeometry(0.045, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  private readonly keyDots = new THREE.Group();
  private readonly name: CSS2DObject = label('', 'view-label-method', [0.5, 1]);
  private readonly q3 = new THREE.Quaternion();

  /** Axis names only on the first sphere, to keep the labels few. */
  constructor(axisNames: boolean, private readonly marks: KeyMarks) {
    this.body.scale.setScalar(BODY_SCALE);
    this.materials = lambertBody(this.body);
    this.name.position.set(0, 0, TRACE_RADIUS + 0.2);
    const axes = worldAxes(TRACE_RADIUS, TRACE_RADIUS + 0.35, axisNames ? ['x', 'y', 'z'] : null);
    this.group.add(this.shell, this.wire, axes, this.body, this.trace, this.otherTrace, this.tip, this.topTrace, this.topTip, this.keyDots, this.name);
  }

  /** The fuselage and fin take the method's colour; nose, canopy and wings keep theirs, so nose and top stay recognisable. */
  private tint(color: number): void {
    const method = new THREE.Color(color);
    for (const material of this.materials) {
      const hex = material.userData.baseColor as number;
      if (hex === BODY_COLORS.fuselage || hex === BODY_COLORS.fin) material.color.copy(method);
      else material.color.setHex(hex);
    }
  }

  /** Traces (x,y,z pairs) of this method's nose and top, and of the other method's nose. */
  setPaths(scene: Scene, method: Method, other: Method, traces: { nose: Float32Array; top: Float32Array; otherNose: Float32Array }): void {
    this.tint(METHOD_COLORS[method]);
    this.trace.material.color.setHex(METHOD_COLORS[method]);
    this.otherTrace.material.color.setHex(METHOD_COLORS[other]);
    this.tip.material.color.setHex(METHOD_COLORS[method]);
    this.topTrace.material.color.setHex(METHOD_COLORS[method]);
    this.topTip.material.color.setHex(METHOD_COLORS[method]);
    setSegments(this.trace, traces.nose);
    setSegments(this.topTrace, traces.top);
    setSegments(this.otherTrace, traces.otherNose);
    this.name.element.textContent = METHOD_LABELS[method];
    this.name.element.style.color = METHOD_CSS[method];
    this.keyDots.clear();
    scene.keyframes.forEach((key, k) => {
      const p = rotate(key.q, NOSE);
      const dot = new THREE.Mesh(this.marks.geometry, this.marks.material);
      dot.userData.key = k;
      dot.position.set(p.x, p.y, p.z);
      const tag = label(`K${k + 1}`, 'view-label-key', [-0.2, 1.1]);
      tag.position.copy(dot.position);
      tag.userData.key = k;
      this.keyDots.add(dot, tag);
    });
  }

  /** The selected keyframe (editor, timeline) lights up. */
  highlight(selected: number | null): void {
    for (const child of this.keyDots.children) {
      const on = child.userData.key === selected;
      if (child instanceof THREE.Mesh) {
        child.material = on ? this.marks.selected : this.marks.material;
        child.scale.setScalar(on ? 1.6 : 1);
      } else {
        (child as CSS2DObject).element.classList.toggle('view-label-key-selected', on);
      }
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
    for (const material of this.materials) {
      material.transparent = ghost;
      material.opacity = ghost ? GHOST_OPACITY : 1;
      material.depthWrite = !ghost;
      material.needsUpdate = true;
    }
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
