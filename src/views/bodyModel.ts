// The asymmetric body every view turns: a small airplane whose nose, top and wings cannot be
// mistaken for one another, so a student always sees which way it faces.
//
// Body frame (x forward, y left, z up; right-handed, as REP-103's "FLU"):
//   nose along +x (a pink cone, with the cockpit canopy just behind it, on top),
//   top along +z (the tall tail fin points there),
//   left wing along +y, right wing along −y.
// At the identity orientation the airplane flies along world +x with its fin up world +z.
// Size: about 2 units nose to tail (x from −1 to +1), 1.7 units wingspan.
import * as THREE from 'three';

/** Half the body's length along x, for placing it inside rings or on a stage. */
export const BODY_HALF_LENGTH = 1;

export const BODY_COLORS = {
  fuselage: 0xe8ecf1,
  nose: 0xff6fa5,
  wing: 0xb3bfcc,
  canopy: 0x1d3550,
  fin: 0xe8ecf1,
} as const;

function material(color: number): THREE.MeshStandardMaterial {
  return new THREE.MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.05 });
}

/** A flat plate from an outline in the x–y plane, `thickness` thick, centred on z = 0. */
function plate(outline: readonly [number, number][], thickness: number): THREE.ExtrudeGeometry {
  const shape = new THREE.Shape(outline.map(([x, y]) => new THREE.Vector2(x, y)));
  const geometry = new THREE.ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
  geometry.translate(0, 0, -thickness / 2);
  return geometry;
}

/** A new airplane (its own geometries and materials), in the body frame documented above. */
export function createBody(): THREE.Group {
  const body = new THREE.Group();
  body.name = 'body';

  const fuselage = new THREE.Mesh(new THREE.CylinderGeometry(0.15, 0.1, 1.45, 20), material(BODY_COLORS.fuselage));
  fuselage.geometry.rotateZ(-Math.PI / 2); // cylinder axis y → x, wide end forward
  fuselage.position.x = -0.1;

  const nose = new THREE.Mesh(new THREE.ConeGeometry(0.15, 0.5, 20), material(BODY_COLORS.nose));
  nose.geometry.rotateZ(-Math.PI / 2); // tip along +x
  nose.position.x = 0.87;

  const canopy = new THREE.Mesh(new THREE.SphereGeometry(0.12, 16, 10), material(BODY_COLORS.canopy));
  canopy.scale.set(2.1, 0.9, 0.9);
  canopy.position.set(0.38, 0, 0.12);

  // A swept wing across both sides, and the tailplane.
  const wing = new THREE.Mesh(
    plate([[0.3, 0], [-0.05, 0.85], [-0.28, 0.85], [-0.18, 0], [-0.28, -0.85], [-0.05, -0.85]], 0.045),
    material(BODY_COLORS.wing),
  );
  const tailplane = new THREE.Mesh(
    plate([[-0.58, 0], [-0.82, 0.36], [-0.94, 0.36], [-0.86, 0], [-0.94, -0.36], [-0.82, -0.36]], 0.035),
    material(BODY_COLORS.wing),
  );
  tailplane.position.z = 0.02;

  // The fin: drawn in x–y, then stood up so its height runs along +z.
  const finGeometry = plate([[-0.5, 0.05], [-0.85, 0.52], [-0.98, 0.52], [-0.9, 0.05]], 0.04);
  finGeometry.rotateX(Math.PI / 2);
  const fin = new THREE.Mesh(finGeometry, material(BODY_COLORS.fin));
  const finTip = new THREE.Mesh(new THREE.BoxGeometry(0.16, 0.05, 0.07), material(BODY_COLORS.nose));
  finTip.position.set(-0.915, 0, 0.5);

  body.add(fuselage, nose, canopy, wing, tailplane, fin, finTip);
  return body;
}
