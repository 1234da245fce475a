// Small pieces shared by the stage and the S³ view: the size of a view region (kept by a
// ResizeObserver, so frames read no layout), a CSS2D label layer, labels, a toolbar whose
// clicks do not start an orbit, toggle buttons, thick lines in pixels and world axes.
import * as THREE from 'three';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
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

export function labelLayer(element: HTMLElement): CSS2DRenderer {
  const renderer = new CSS2DRenderer();
  renderer.domElement.className = 'view-labels';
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

export function button(text: string, onClick: () => void, pressed?: boolean): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  if (pressed !== undefined) b.setAttribute('aria-pressed', String(pressed));
  b.addEventListener('click', onClick);
  return b;
}

/**
 * Line segments drawn `widthPx` CSS pixels thick whatever the zoom; positions are x,y,z pairs.
 * `dash` = [dash, gap] in world units makes it dashed.
 */
export function thickSegments(color: number, widthPx: number, opacity = 1, dash?: [number, number]): LineSegments2 {
  const material = new LineMaterial({ color, linewidth: widthPx, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 });
  if (dash) {
    material.dashed = true;
    material.dashSize = dash[0];
    material.gapSize = dash[1];
  }
  const line = new LineSegments2(new LineSegmentsGeometry(), material);
  line.visible = false;
  return line;
}

export function setSegments(line: LineSegments2, positions: Float32Array): void {
  line.geometry.dispose();
  const geometry = new LineSegmentsGeometry();
  if (positions.length >= 6) geometry.setPositions(positions);
  line.geometry = geometry;
  if (positions.length >= 6 && (line.material as LineMaterial).dashed) line.computeLineDistances();
  line.visible = positions.length >= 6;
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

export function setLineResolution(root: THREE.Object3D, width: number, height: number): void {
  root.traverse((object) => {
    if (object instanceof LineSegments2) (object.material as LineMaterial).resolution.set(width, height);
  });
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
