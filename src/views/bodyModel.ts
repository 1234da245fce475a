// The asymmetric body every view turns: a small airplane whose nose, top and wings cannot be
// mistaken for one another, so a student always sees which way it faces.
//
// Body frame (x forward, y left, z up; right-handed, as REP-103's "FLU"):
//   nose along +x (a pink cone, with the cockpit canopy just behind it, on top),
//   top along +z (the tall tail fin points there),
//   left wing along +y, right wing along −y.
// At the identity orientation the airplane flies along world +x with its fin up world +z.
// Size: about 2 units nose to tail (x from −1 to +1), 1.7 units wingspan.
//
// The airplane is one mesh with vertex colours (one draw call, the views' one lit shader):
// software GL pays per triangle and per draw, so its parts are baked together, with just
// the segments the eye needs at a view's size.
import * as THREE from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { litMaterial } from './materials';
import { hexColor } from '../theme';

/** Half the body's length along x, for placing it inside rings or on a stage. */
export const BODY_HALF_LENGTH = 1;

/** The body's paint (the same in both schemes), from the colour table. */
export const BODY_COLORS = {
  fuselage: hexColor('dark', 'body-fuselage'),
  nose: hexColor('dark', 'body-nose'),
  wing: hexColor('dark', 'body-wing'),
  canopy: hexColor('dark', 'body-canopy'),
  fin: hexColor('dark', 'body-fin'),
} as const;

/** Round parts: segments around (enough for a smooth outline at a few hundred pixels). */
const ROUND_SEGMENTS = 14;

/** A flat plate from an outline in the x–y plane, `thickness` thick, centred on z = 0. */
function plate(outline: readonly [number, number][], thickness: number): THREE.BufferGeometry {
  const shape = new THREE.Shape(outline.map(([x, y]) => new THREE.Vector2(x, y)));
  const geometry = new THREE.ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
  geometry.translate(0, 0, -thickness / 2);
  return geometry;
}

interface Part {
  readonly geometry: THREE.BufferGeometry;
  readonly color: number;
  /** Painted parts take the method's colour on the stage. */
  readonly painted: boolean;
}

function parts(): Part[] {
  const fuselage = new THREE.CylinderGeometry(0.15, 0.1, 1.45, ROUND_SEGMENTS);
  fuselage.rotateZ(-Math.PI / 2); // cylinder axis y → x, wide end forward
  fuselage.translate(-0.1, 0, 0);
  const nose = new THREE.ConeGeometry(0.15, 0.5, ROUND_SEGMENTS);
  nose.rotateZ(-Math.PI / 2); // tip along +x
  nose.translate(0.87, 0, 0);
  const canopy = new THREE.SphereGeometry(0.12, 12, 7);
  canopy.scale(2.1, 0.9, 0.9);
  canopy.translate(0.38, 0, 0.12);
  // A swept wing across both sides, and the tailplane.
  const wing = plate([[0.3, 0], [-0.05, 0.85], [-0.28, 0.85], [-0.18, 0], [-0.28, -0.85], [-0.05, -0.85]], 0.045);
  const tailplane = plate([[-0.58, 0], [-0.82, 0.36], [-0.94, 0.36], [-0.86, 0], [-0.94, -0.36], [-0.82, -0.36]], 0.035);
  tailplane.translate(0, 0, 0.02);
  // The fin: drawn in x–y, then stood up so its height runs along +z.
  const fin = plate([[-0.5, 0.05], [-0.85, 0.52], [-0.98, 0.52], [-0.9, 0.05]], 0.04);
  fin.rotateX(Math.PI / 2);
  const finTip = new THREE.BoxGeometry(0.16, 0.05, 0.07);
  finTip.translate(-0.915, 0, 0.5);
  return [
    { geometry: fuselage, color: BODY_COLORS.fuselage, painted: true },
    { geometry: nose, color: BODY_COLORS.nose, painted: false },
    { geometry: canopy, color: BODY_COLORS.canopy, painted: false },
    { geometry: wing, color: BODY_COLORS.wing, painted: false },
    { geometry: tailplane, color: BODY_COLORS.wing, painted: false },
    { geometry: fin, color: BODY_COLORS.fin, painted: true },
    { geometry: finTip, color: BODY_COLORS.nose, painted: false },
  ];
}

/** The parts merged into one geometry with a colour per vertex; `painted` marks the vertices of the painted parts. */
function bodyGeometry(): { geometry: THREE.BufferGeometry; painted: Uint8Array } {
  const pieces = parts().map(({ geometry, color, painted }) => {
    const flat = geometry.index ? geometry.toNonIndexed() : geometry;
    const count = flat.getAttribute('position').count;
    const c = new THREE.Color(color);
    const colors = new Float32Array(count * 3);
    for (let i = 0; i < count; i++) colors.set([c.r, c.g, c.b], 3 * i);
    flat.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    return { flat, painted, count };
  });
  const geometry = mergeGeometries(pieces.map((p) => p.flat))!;
  const painted = new Uint8Array(geometry.getAttribute('position').count);
  let at = 0;
  for (const piece of pieces) {
    if (piece.painted) painted.fill(1, at, at + piece.count);
    at += piece.count;
  }
  return { geometry, painted };
}

export type Body = THREE.Mesh<THREE.BufferGeometry, THREE.MeshLambertMaterial>;

/** The airplane's geometry, built once: every body is a copy (building it costs far more than copying it). */
let built: { geometry: THREE.BufferGeometry; painted: Uint8Array } | null = null;

/** A new airplane (its own geometry, so it can be painted on its own), in the body frame documented above. */
export function createBody(): Body {
  built ??= bodyGeometry();
  const geometry = built.geometry.clone();
  const painted = built.painted;
  const body = new THREE.Mesh(geometry, litMaterial(0xffffff));
  body.name = 'body';
  body.userData.painted = painted;
  return body;
}

/** Paints the fuselage and fin (nose, canopy and wings keep their colours, so nose and top stay recognisable). */
export function paintBody(body: Body, color: number): void {
  const painted = body.userData.painted as Uint8Array;
  const colors = body.geometry.getAttribute('color') as THREE.BufferAttribute;
  const c = new THREE.Color(color);
  for (let i = 0; i < painted.length; i++) if (painted[i]) colors.setXYZ(i, c.r, c.g, c.b);
  colors.needsUpdate = true;
}
