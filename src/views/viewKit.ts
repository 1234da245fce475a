// Small pieces shared by the 3D views: the size of a view region (kept by a ResizeObserver,
// so frames read no layout), a CSS2D label layer, labels, a toolbar whose clicks do not
// start an orbit, thick lines, world axes and wire spheres.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { AXIS_COLORS } from '../theme';
import './views.css';

export class ViewSize {
  width = 0;
  height = 0;
  /** Bumped on every change, so views can tell cheaply that line resolutions need updating. */
  version = 0;

  constructor(element: HTMLElement, onChange: () => void) {
    new ResizeObserver(([entry]) => {
      if (!entry) return;
      this.width = Math.max(1, Math.round(entry.contentRect.width));
      this.height = Math.max(1, Math.round(entry.contentRect.height));
      this.version++;
      onChange();
    }).observe(element);
    const rect = element.getBoundingClientRect();
    this.width = Math.max(1, Math.round(rect.width));
    this.height = Math.max(1, Math.round(rect.height));
  }
}

/** Orbit and zoom (no pan, no damping, so nothing moves once the pointer stops); `onChange` on every move. */
export function orbitControls(
  camera: THREE.Camera, element: HTMLElement, minDistance: number, maxDistance: number, onChange: () => void,
): OrbitControls {
  const controls = new OrbitControls(camera, element);
  controls.enableDamping = false;
  controls.enablePan = false;
  controls.minDistance = minDistance;
  controls.maxDistance = maxDistance;
  controls.addEventListener('change', onChange);
  return controls;
}

export function labelLayer(element: HTMLElement, className = 'view-labels'): CSS2DRenderer {
  const renderer = new CSS2DRenderer();
  renderer.domElement.className = className;
  renderer.domElement.setAttribute('aria-hidden', 'true');
  element.append(renderer.domElement);
  return renderer;
}

/** A text label in the 3D scene; `center` is the anchor within the label (0..1, y down). */
export function label(text: string, className: string, center: [number, number] = [0.5, 0.5]): CSS2DObject {
  const element = document.createElement('div');
  element.className = `view-label ${className}`;
  element.textContent = text;
  const object = new CSS2DObject(element);
  object.center.set(center[0], center[1]);
  return object;
}

/** A toolbar inside a view: pointer and wheel events stop here, so pressing a button does not orbit. */
export function toolbar(element: HTMLElement, name: string): HTMLElement {
  const bar = document.createElement('div');
  bar.className = 'view-toolbar';
  bar.setAttribute('role', 'toolbar');
  bar.setAttribute('aria-label', name);
  for (const type of ['pointerdown', 'wheel', 'dblclick'] as const) bar.addEventListener(type, (event) => event.stopPropagation());
  element.append(bar);
  return bar;
}

/**
 * A thick line: each segment a thin square prism, all merged into one static mesh. Not
 * Line2: with the software GL of headless Chromium (SwiftShader) instanced draws are
 * emulated one instance at a time, and Line2's instanced segments cost a third of a frame;
 * a plain mesh built once per scene change costs almost nothing to draw.
 */
export type ThickLine = THREE.Mesh<THREE.BufferGeometry, THREE.MeshBasicMaterial>;

/** Line widths are given in CSS pixels at the views' home zoom: world units per pixel there. */
const WORLD_PER_PX = 0.013;

interface ThickLineData {
  radius: number;
  dash?: [number, number];
}

/**
 * Line segments about `widthPx` CSS pixels thick at the home zoom; positions are x,y,z pairs.
 * `dash` = [dash, gap] in world units makes it dashed.
 */
export function thickSegments(color: number, widthPx: number, opacity = 1, dash?: [number, number]): ThickLine {
  const material = new THREE.MeshBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 });
  const line = new THREE.Mesh(new THREE.BufferGeometry(), material);
  const data: ThickLineData = { radius: (widthPx * WORLD_PER_PX) / 2 };
  if (dash) data.dash = dash;
  line.userData.thickLine = data;
  line.visible = false;
  return line;
}

export function setSegments(line: ThickLine, positions: Float32Array): void {
  const data = line.userData.thickLine as ThickLineData;
  line.geometry.dispose();
  line.geometry = prismGeometry(positions, data.radius, data.dash);
  line.visible = line.geometry.index !== null && line.geometry.index.count > 0;
}

/** Four corners around each segment (a square cross-section), eight triangles per segment. */
function prismGeometry(positions: Float32Array, radius: number, dash?: [number, number]): THREE.BufferGeometry {
  const count = Math.floor(positions.length / 6);
  const vertices: number[] = [];
  const indices: number[] = [];
  const a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3();
  const u = new THREE.Vector3(), v = new THREE.Vector3(), helper = new THREE.Vector3();
  let travelled = 0;
  for (let i = 0; i < count; i++) {
    a.fromArray(positions, 6 * i);
    b.fromArray(positions, 6 * i + 3);
    d.subVectors(b, a);
    const length = d.length();
    const middle = travelled + length / 2;
    travelled += length;
    if (length === 0 || !Number.isFinite(length)) continue;
    if (dash && middle % (dash[0] + dash[1]) > dash[0]) continue;
    d.divideScalar(length);
    helper.set(Math.abs(d.x) < 0.9 ? 1 : 0, Math.abs(d.x) < 0.9 ? 0 : 1, 0);
    u.crossVectors(d, helper).normalize().multiplyScalar(radius);
    v.crossVectors(d, u);
    const base = vertices.length / 3;
    for (const p of [a, b]) {
      vertices.push(p.x + u.x, p.y + u.y, p.z + u.z, p.x + v.x, p.y + v.y, p.z + v.z);
      vertices.push(p.x - u.x, p.y - u.y, p.z - u.z, p.x - v.x, p.y - v.y, p.z - v.z);
    }
    for (let k = 0; k < 4; k++) {
      const k1 = (k + 1) % 4;
      indices.push(base + k, base + 4 + k, base + 4 + k1, base + k, base + 4 + k1, base + k1);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(vertices, 3));
  geometry.setIndex(indices);
  return geometry;
}

/** A polyline (x,y,z triples) as segment pairs for setSegments. */
export function polylineSegments(points: Float32Array): Float32Array {
  const n = points.length / 3;
  const out = new Float32Array(Math.max(0, n - 1) * 6);
  for (let i = 0; i + 1 < n; i++) {
    out.set(points.subarray(3 * i, 3 * i + 6), 6 * i);
  }
  return out;
}

/** World axes x red, y green, z blue from `from` to `to` (radii), labelled at the ends unless names is null. One draw call. */
export function worldAxes(from: number, to: number, names: [string, string, string] | null = ['x', 'y', 'z']): THREE.Group {
  const group = new THREE.Group();
  const positions: number[] = [];
  const colors: number[] = [];
  const axes = [
    [1, 0, 0, AXIS_COLORS.x],
    [0, 1, 0, AXIS_COLORS.y],
    [0, 0, 1, AXIS_COLORS.z],
  ] as const;
  axes.forEach(([x, y, z, hex], i) => {
    positions.push(x * from, y * from, z * from, x * to, y * to, z * to);
    const c = new THREE.Color(hex);
    colors.push(c.r, c.g, c.b, c.r, c.g, c.b);
    if (names) {
      const tag = label(names[i]!, `view-label-axis view-label-axis-${'xyz'[i]}`);
      tag.position.set(x * (to + 0.08), y * (to + 0.08), z * (to + 0.08));
      group.add(tag);
    }
  });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  group.add(new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true })));
  return group;
}

/** A sphere of radius r as three great circles and two latitude rings: light to draw, easy to read. */
export function wireSphere(radius: number, color: number, opacity: number): THREE.LineSegments {
  const positions: number[] = [];
  const STEPS = 72;
  const ring = (point: (a: number) => [number, number, number]) => {
    for (let i = 0; i < STEPS; i++) {
      positions.push(...point((2 * Math.PI * i) / STEPS), ...point((2 * Math.PI * (i + 1)) / STEPS));
    }
  };
  ring((a) => [radius * Math.cos(a), radius * Math.sin(a), 0]);
  ring((a) => [0, radius * Math.cos(a), radius * Math.sin(a)]);
  ring((a) => [radius * Math.cos(a), 0, radius * Math.sin(a)]);
  for (const lat of [-Math.PI / 4, Math.PI / 4]) {
    const r = radius * Math.cos(lat);
    const y = radius * Math.sin(lat);
    ring((a) => [r * Math.cos(a), y, r * Math.sin(a)]);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color, transparent: true, opacity, depthWrite: false }));
}
