// The views' materials. Every lit surface uses one Lambert shader with vertex colours (a
// uniform colour multiplies them), every unlit one MeshBasic, also with vertex colours (so
// unlit parts of several colours can be one mesh, one draw call), every thin line LineBasic, all
// opaque (faint colours are mixed with the background instead: see palette.ts): three shader
// programs in all, because each program costs a compile at start-up in software GL, and
// Lambert is cheap per pixel where the physically based shader is not.
import * as THREE from 'three';

/** A lit surface: vertex colours times `color` (meshes without a colour attribute need one: see solidColors). */
export function litMaterial(color: number): THREE.MeshLambertMaterial {
  return new THREE.MeshLambertMaterial({ color, vertexColors: true });
}

/** An unlit surface: vertex colours times `color` (every geometry drawn with it needs a colour attribute: see solidColors). */
export function unlitMaterial(color = 0xffffff): THREE.MeshBasicMaterial {
  return new THREE.MeshBasicMaterial({ color, vertexColors: true });
}

/** Thin lines (1 px). */
export function lineMaterial(color = 0xffffff): THREE.LineBasicMaterial {
  return new THREE.LineBasicMaterial({ color });
}

/** Gives a geometry white vertex colours, so a litMaterial or unlitMaterial shows its plain colour. */
export function solidColors<T extends THREE.BufferGeometry>(geometry: T): T {
  const count = geometry.getAttribute('position').count;
  geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(count * 3).fill(1), 3));
  return geometry;
}
