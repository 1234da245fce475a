// Small pieces shared by the 3D views: the size of a view region (kept by a ResizeObserver,
// so frames read no layout), a CSS2D label layer, labels, a toolbar whose clicks do not
// start an orbit, thick lines (of several parts, one draw call), world axes, wire spheres and
// meshes of dots.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { lineMaterial, solidColors, unlitMaterial } from './materials';
import { LABEL_PRIORITY } from './labelLayer';
import type { ViewPalette } from './palette';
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

/**
 * A text label in the 3D scene; `center` is where its anchor prefers to sit within the label
 * (0..1, y down), `priority` how much it matters when labels compete for space (see
 * labelLayer.ts, LABEL_PRIORITY).
 */
export function label(text: string, className: string, center: [number, number] = [0.5, 0.5], priority = 0): CSS2DObject {
  const element = document.createElement('div');
  element.className = `view-label ${className}`;
  element.textContent = text;
  const object = new CSS2DObject(element);
  object.center.set(center[0], center[1]);
  object.userData.priority = priority;
  return object;
}

/**
 * The labels of a rebuilt set (the keys K1…Kn, say), kept in `group` by class and text: a
 * rebuild takes the labels it needs, moving those it had, and `end` drops the rest. A drag
 * rebuilds every step; new labels each time meant new DOM elements and their layout each step.
 */
export class LabelPool {
  private readonly labels = new Map<string, CSS2DObject>();
  private readonly taken = new Set<string>();

  constructor(private readonly group: THREE.Object3D) {}

  /** Starts a rebuild: every label is up for dropping until taken again. */
  begin(): void {
    this.taken.clear();
  }

  /** The label with this text and class (made as `label` makes it, the first time). */
  take(text: string, className: string, center: [number, number], priority: number): CSS2DObject {
    const key = `${className}\n${text}`;
    let tag = this.labels.get(key);
    if (!tag) {
      tag = label(text, className, center, priority);
      this.labels.set(key, tag);
      this.group.add(tag);
    }
    this.taken.add(key);
    return tag;
  }

  /** Ends a rebuild: labels not taken since `begin` leave the group (and the page). */
  end(): void {
    for (const [key, tag] of this.labels) {
      if (this.taken.has(key)) continue;
      this.group.remove(tag);
      this.labels.delete(key);
    }
  }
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
 * A thick line: each segment a thin triangular prism, all merged into one mesh. Not Line2:
 * with the software GL of headless Chromium (SwiftShader) instanced draws are emulated one
 * instance at a time, and Line2's instanced segments cost a third of a frame. A line may
 * have several parts (thickLines), each with its own width, dashes and colour, drawn in one
 * call: software GL pays per draw call, so lines that change together are one mesh.
 */
export type ThickLine = THREE.Mesh<THREE.BufferGeometry, THREE.MeshBasicMaterial>;

/** Line widths are given in CSS pixels at the views' home zoom: world units per pixel there. */
const WORLD_PER_PX = 0.013;

interface LinePart {
  readonly radius: number;
  readonly dash: [number, number] | undefined;
  /** The segments (or polyline) last set, kept so that the line can be drawn again at another width. */
  positions: Float32Array;
  /** `positions` is a polyline (each point joined to the next), not segment pairs. */
  polyline: boolean;
  /** The part's vertex colour (linear RGB; white: the material's colour alone), and as last set (hex). */
  readonly color: THREE.Color;
  hex: number;
  /** Where the last write put the part's vertices in the geometry. */
  first: number;
  count: number;
}

interface ThickLineData {
  readonly parts: LinePart[];
  /** Width factor: a view framed closer than its home zoom draws its lines thinner in world units. */
  scale: number;
}

const EMPTY = new Float32Array();

function lineData(line: ThickLine): ThickLineData {
  return line.userData.thickLine as ThickLineData;
}

/**
 * A line of several parts, each about `widthPx` CSS pixels thick at the home zoom (`dash` =
 * [dash, gap] in world units makes it dashed), coloured by setLineColor, drawn in one call.
 */
export function thickLines(parts: readonly { widthPx: number; dash?: [number, number] }[]): ThickLine {
  const line = new THREE.Mesh(new THREE.BufferGeometry(), unlitMaterial());
  const data: ThickLineData = {
    parts: parts.map(({ widthPx, dash }) => ({ radius: (widthPx * WORLD_PER_PX) / 2, dash, positions: EMPTY, polyline: false, color: new THREE.Color(1, 1, 1), hex: 0xffffff, first: 0, count: 0 })),
    scale: 1,
  };
  line.userData.thickLine = data;
  line.visible = false;
  return line;
}

/** Sets a part's segments (x,y,z pairs) and writes the line again. */
export function setSegments(line: ThickLine, positions: Float32Array, part = 0): void {
  const p = lineData(line).parts[part]!;
  p.positions = positions;
  p.polyline = false;
  writeLine(line);
}

/** Sets every part at once (segment pairs, or polylines: each point joined to the next), with one write. */
export function setLineParts(line: ThickLine, positions: readonly Float32Array[], polyline: boolean): void {
  lineData(line).parts.forEach((p, k) => {
    p.positions = positions[k] ?? EMPTY;
    p.polyline = polyline;
  });
  writeLine(line);
}

/** A part's colour, written in place into the drawn vertices (when it changes). */
export function setLineColor(line: ThickLine, part: number, hex: number): void {
  const p = lineData(line).parts[part]!;
  if (p.hex === hex) return;
  p.hex = hex;
  p.color.setHex(hex);
  const color = line.geometry.getAttribute('color') as THREE.BufferAttribute | undefined;
  if (!color || p.count === 0) return;
  fillColor(color.array as Float32Array, p.first, p.count, p.color);
  color.clearUpdateRanges();
  color.addUpdateRange(0, drawnVertexCount(line.geometry) * 3);
  color.needsUpdate = true;
}

/** The vertices a part was drawn with (first, count), as the line's geometry holds them. */
export function lineVertices(line: ThickLine, part: number): { first: number; count: number } {
  const { first, count } = lineData(line).parts[part]!;
  return { first, count };
}

/**
 * Draws the line again `scale` times as thick in world units as its width says (for a view
 * that frames its content closer than the home zoom, so lines keep their width on screen).
 */
export function setThickness(line: ThickLine, scale: number): void {
  const data = lineData(line);
  if (data.scale === scale) return;
  data.scale = scale;
  writeLine(line);
}

function fillColor(colors: Float32Array, first: number, count: number, c: THREE.Color): void {
  for (let i = 3 * first, end = 3 * (first + count); i < end; i += 3) {
    colors[i] = c.r;
    colors[i + 1] = c.g;
    colors[i + 2] = c.b;
  }
}

/** Segments in a part's positions. */
function segmentCount(p: LinePart): number {
  return p.polyline ? Math.max(0, p.positions.length / 3 - 1) : Math.floor(p.positions.length / 6);
}

/** Writes every part's prisms into the line's geometry in place (a drag rebuilds paths every step). */
function writeLine(line: ThickLine): void {
  const data = lineData(line);
  let count = 0;
  for (const p of data.parts) count += segmentCount(p);
  const geometry = geometryWithRoom(line, count, PRISM_VERTICES, PRISM_INDICES);
  const vertices = geometry.getAttribute('position').array as Float32Array;
  const colors = geometry.getAttribute('color').array as Float32Array;
  const indices = geometry.index!.array as Uint32Array;
  let drawn = 0;
  for (const p of data.parts) {
    const before = drawn;
    drawn = writePrisms(p, p.radius * data.scale, vertices, indices, drawn);
    p.first = before * PRISM_VERTICES;
    p.count = (drawn - before) * PRISM_VERTICES;
    fillColor(colors, p.first, p.count, p.color);
  }
  finishWrite(geometry, drawn * PRISM_VERTICES * 3, drawn * PRISM_INDICES, ['position', 'color']);
  line.visible = drawn > 0;
}

/** Vertices and indices of one segment's prism. */
const PRISM_VERTICES = 6;
const PRISM_INDICES = 18;
/** The prism's three edges around its axis: (cos, sin) of 0°, 120°, 240°. */
const PRISM_CORNERS = [0, 1, 2].map((k) => [Math.cos((2 * Math.PI * k) / 3), Math.sin((2 * Math.PI * k) / 3)] as const);

/**
 * A geometry with room for `capacity` items of `vertices` vertices and `indices` indices:
 * position, normal, colour and index buffers that later writes fill in place (three cannot
 * resize a buffer, so a write that needs more room makes a new geometry, with room to spare).
 */
function roomyGeometry(capacity: number, vertices: number, indices: number, uv: boolean): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(capacity * vertices * 3), 3));
  // Unlit, but with normals like every other unlit mesh: three compiles a program per set of attributes.
  geometry.setAttribute('normal', new THREE.BufferAttribute(new Float32Array(capacity * vertices * 3), 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(capacity * vertices * 3).fill(1), 3));
  if (uv) geometry.setAttribute('uv', new THREE.BufferAttribute(new Float32Array(capacity * vertices * 2), 2));
  geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(capacity * indices), 1));
  geometry.userData.capacity = capacity;
  return geometry;
}

/** The mesh's geometry if it has room for `count` items, else a new one with twice the room. */
function geometryWithRoom(mesh: THREE.Mesh, count: number, vertices: number, indices: number, uv = false): THREE.BufferGeometry {
  const capacity = (mesh.geometry.userData.capacity as number | undefined) ?? -1;
  if (count <= capacity && mesh.geometry.getAttribute('color') !== undefined) return mesh.geometry;
  mesh.geometry.dispose();
  mesh.geometry = roomyGeometry(Math.max(4, 2 * count), vertices, indices, uv);
  return mesh.geometry;
}

/** How many of the geometry's vertices are drawn: those written last, for one written in place. */
function drawnVertexCount(geometry: THREE.BufferGeometry): number {
  return (geometry.userData.vertexCount as number | undefined) ?? geometry.getAttribute('position')?.count ?? 0;
}

/**
 * After an in-place write: upload just the part written of the `written` attributes (from
 * vertex `fromVertex` and index `fromIndex` on), draw everything written, fit the bounds to it.
 */
function finishWrite(geometry: THREE.BufferGeometry, vertexFloats: number, indexCount: number, written: readonly string[], fromVertex = 0, fromIndex = 0): void {
  const position = geometry.getAttribute('position') as THREE.BufferAttribute;
  const index = geometry.index!;
  const vertices = vertexFloats / 3;
  for (const name of written) {
    const attribute = geometry.getAttribute(name) as THREE.BufferAttribute | undefined;
    if (!attribute) continue;
    attribute.clearUpdateRanges();
    attribute.addUpdateRange(fromVertex * attribute.itemSize, (vertices - fromVertex) * attribute.itemSize);
    attribute.needsUpdate = true;
  }
  index.clearUpdateRanges();
  index.addUpdateRange(fromIndex, indexCount - fromIndex);
  index.needsUpdate = true;
  geometry.setDrawRange(0, indexCount);
  geometry.userData.vertexCount = vertexFloats / 3;
  geometry.boundingSphere = boundsOf(position.array as Float32Array, vertexFloats, geometry.boundingSphere ?? new THREE.Sphere());
  geometry.boundingBox = null;
}

/** The bounding sphere of the first `floats` / 3 points (centre of their box), into `out`. */
function boundsOf(points: Float32Array, floats: number, out: THREE.Sphere): THREE.Sphere {
  if (floats === 0) return out.set(out.center.set(0, 0, 0), 0);
  let minX = Infinity, minY = Infinity, minZ = Infinity, maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i < floats; i += 3) {
    const x = points[i]!, y = points[i + 1]!, z = points[i + 2]!;
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  out.center.set((minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2);
  let r2 = 0;
  for (let i = 0; i < floats; i += 3) {
    const dx = points[i]! - out.center.x, dy = points[i + 1]! - out.center.y, dz = points[i + 2]! - out.center.z;
    r2 = Math.max(r2, dx * dx + dy * dy + dz * dz);
  }
  out.radius = Math.sqrt(r2);
  return out;
}

const prismA = new THREE.Vector3(), prismB = new THREE.Vector3(), prismD = new THREE.Vector3();
const prismU = new THREE.Vector3(), prismV = new THREE.Vector3(), prismHelper = new THREE.Vector3();

/**
 * A triangular prism around each of the part's segments (six triangles): seen from any side
 * it is between 1.5 and 1.7 radii wide, and it costs three quarters of a square prism in
 * software GL. Written from prism number `at` on; returns the number after the last one
 * written (zero-length segments and dash gaps are not drawn).
 */
function writePrisms(part: LinePart, radius: number, vertices: Float32Array, indices: Uint32Array, at: number): number {
  const { positions, dash } = part;
  // Segment pairs (stride 6: a, b, a, b…) or a polyline (stride 3: each point to the next).
  const stride = part.polyline ? 3 : 6;
  const count = segmentCount(part);
  const a = prismA, b = prismB, d = prismD, u = prismU, v = prismV, helper = prismHelper;
  let travelled = 0, drawn = at;
  for (let i = 0; i < count; i++) {
    a.fromArray(positions, stride * i);
    b.fromArray(positions, stride * i + 3);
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
    const base = drawn * PRISM_VERTICES;
    let o = base * 3;
    for (let end = 0; end < 2; end++) {
      const p = end === 0 ? a : b;
      for (let k = 0; k < 3; k++) {
        const [c, s] = PRISM_CORNERS[k]!;
        vertices[o++] = p.x + c * u.x + s * v.x;
        vertices[o++] = p.y + c * u.y + s * v.y;
        vertices[o++] = p.z + c * u.z + s * v.z;
      }
    }
    let n = drawn * PRISM_INDICES;
    for (let k = 0; k < 3; k++) {
      const k1 = (k + 1) % 3;
      indices[n++] = base + k; indices[n++] = base + 3 + k; indices[n++] = base + 3 + k1;
      indices[n++] = base + k; indices[n++] = base + 3 + k1; indices[n++] = base + k1;
    }
    drawn++;
  }
  return drawn;
}

/** Axis lines are this many CSS pixels thick at the home zoom. */
const AXIS_WIDTH_PX = 1.5;

/**
 * World axes x red, y green, z blue from `from` to `to` (radii), one line of three parts (one
 * draw call; `extra` parts follow them, for a view's own marks that never move), labelled at
 * the ends unless names is null; paintAxes gives them the palette's axis colours, axesLine is
 * the line (for setThickness, and the extra parts' setSegments and setLineColor).
 */
export function worldAxes(from: number, to: number, names: [string, string, string] | null = ['x', 'y', 'z'], extra: readonly { widthPx: number }[] = []): THREE.Group {
  const group = new THREE.Group();
  const axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as const;
  const line = thickLines([...axes.map(() => ({ widthPx: AXIS_WIDTH_PX })), ...extra]);
  setLineParts(line, axes.map(([x, y, z]) => new Float32Array([x * from, y * from, z * from, x * to, y * to, z * to])), false);
  group.userData.line = line;
  group.add(line);
  axes.forEach(([x, y, z], i) => {
    if (names) {
      const tag = label(names[i]!, `view-label-axis view-label-axis-${'xyz'[i]}`, [0.5, 0.5], LABEL_PRIORITY.axis);
      tag.position.set(x * (to + 0.08), y * (to + 0.08), z * (to + 0.08));
      group.add(tag);
    }
  });
  return group;
}

/** The line of a group made by worldAxes. */
export function axesLine(axes: THREE.Group): ThickLine {
  return axes.userData.line as ThickLine;
}

export function paintAxes(axes: THREE.Group, palette: ViewPalette): void {
  const line = axesLine(axes);
  (['x', 'y', 'z'] as const).forEach((axis, i) => setLineColor(line, i, palette.axes[axis]));
}

/**
 * A sphere of radius r as three great circles and two latitude rings: light to draw, easy to
 * read. `steps` segments a ring (software GL pays per segment): 64 stay within a third of a
 * pixel of a circle 500 px across.
 */
export function wireSphere(radius: number, steps = 64): THREE.LineSegments<THREE.BufferGeometry, THREE.LineBasicMaterial> {
  const positions: number[] = [];
  const ring = (point: (a: number) => [number, number, number]) => {
    for (let i = 0; i < steps; i++) {
      positions.push(...point((2 * Math.PI * i) / steps), ...point((2 * Math.PI * (i + 1)) / steps));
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
  return new THREE.LineSegments(geometry, lineMaterial());
}

/** Segments of the disc that stands for a sphere's faint fill. */
const DISC_SEGMENTS = 48;

/**
 * A sphere's faint fill, drawn as a flat disc that always faces the camera and is painted
 * before everything else (the views' background is one flat colour, so an opaque disc in the
 * blended colour looks the same as a translucent sphere, at a fraction of the triangles).
 */
export function shellDisc(radius: number): THREE.Mesh<THREE.CircleGeometry, THREE.MeshBasicMaterial> {
  const material = unlitMaterial();
  material.depthWrite = false;
  const disc = new THREE.Mesh(solidColors(new THREE.CircleGeometry(radius, DISC_SEGMENTS)), material);
  disc.renderOrder = -1;
  disc.onBeforeRender = (_renderer, _scene, camera) => {
    disc.quaternion.copy(camera.quaternion);
    disc.updateMatrixWorld();
  };
  return disc;
}

/** The unit dots that setDotList places and scales: a sphere of 8 × 5 segments, as few as reads as round, and of 10 × 6 for the larger marks. */
const UNIT_DOT = new THREE.SphereGeometry(1, 8, 5);
const ROUND_DOT = new THREE.SphereGeometry(1, 10, 6);

/** One dot of a dots mesh: centre, radius, colour (hex; null: white, the material's colour alone), and `round` for the 10 × 6 sphere. */
export interface Dot {
  x: number;
  y: number;
  z: number;
  radius: number;
  color: number | null;
  round: boolean;
}

export function dot(x: number, y: number, z: number, radius: number, color: number | null = null, round = false): Dot {
  return { x, y, z, radius, color, round };
}

const dotColor = new THREE.Color();

/** Where each dot of a dots geometry starts (vertex, index), and where the last one ends: kept in its userData. */
interface DotStarts {
  vertex: number[];
  index: number[];
}

/**
 * The mesh's geometry becomes the dots, all in one geometry (one draw call), written in place
 * where it has room (a drag moves the key dots every step, playing moves the playheads).
 * `keep`: the first `keep` dots are the ones the last write began with, so they are left as
 * written and not uploaded again (the key dots, say, before playheads that move every frame).
 */
export function setDotList(mesh: THREE.Mesh, dots: readonly Dot[], keep = 0): void {
  const roundVertices = ROUND_DOT.getAttribute('position').count;
  const before = mesh.geometry;
  const geometry = geometryWithRoom(mesh, dots.length, roundVertices, ROUND_DOT.index!.count, true);
  const starts = ((geometry.userData.dotStarts as DotStarts | undefined) ??= { vertex: [0], index: [0] });
  const from = geometry === before && keep < starts.vertex.length ? keep : 0;
  const position = geometry.getAttribute('position').array as Float32Array;
  const normal = geometry.getAttribute('normal').array as Float32Array;
  const uv = geometry.getAttribute('uv').array as Float32Array;
  const color = geometry.getAttribute('color').array as Float32Array;
  const index = geometry.index!.array as Uint32Array;
  const fromVertex = starts.vertex[from]!, fromIndex = starts.index[from]!;
  let v = fromVertex, n = fromIndex;
  starts.vertex.length = starts.index.length = from + 1;
  for (let k = from; k < dots.length; k++) {
    const d = dots[k]!;
    const unit = d.round ? ROUND_DOT : UNIT_DOT;
    const dotPosition = unit.getAttribute('position').array as Float32Array;
    const dotIndex = unit.index!.array;
    const { x, y, z, radius } = d;
    for (let i = 0; i < dotPosition.length; i += 3) {
      position[3 * v + i] = x + radius * dotPosition[i]!;
      position[3 * v + i + 1] = y + radius * dotPosition[i + 1]!;
      position[3 * v + i + 2] = z + radius * dotPosition[i + 2]!;
    }
    normal.set(unit.getAttribute('normal').array, 3 * v);
    uv.set(unit.getAttribute('uv').array, 2 * v);
    const count = dotPosition.length / 3;
    if (d.color === null) dotColor.setRGB(1, 1, 1);
    else dotColor.setHex(d.color);
    fillColor(color, v, count, dotColor);
    for (let i = 0; i < dotIndex.length; i++) index[n++] = v + dotIndex[i]!;
    v += count;
    starts.vertex.push(v);
    starts.index.push(n);
  }
  finishWrite(geometry, v * 3, n, ['position', 'normal', 'uv', 'color'], fromVertex, fromIndex);
  mesh.visible = dots.length > 0;
}

const extentPoint = new THREE.Vector3();

/** Grows `box` to hold the dot as setDotList draws it (its vertices). */
export function expandByDot(box: THREE.Box3, d: Dot): void {
  const unit = (d.round ? ROUND_DOT : UNIT_DOT).getAttribute('position');
  for (let i = 0; i < unit.count; i++) {
    box.expandByPoint(extentPoint.fromBufferAttribute(unit, i).multiplyScalar(d.radius).add(d));
  }
}

/**
 * The lights of every lit view: a sky/ground fill, a key light from the front above and a
 * rim light from behind. One set for all views, so the lit shader compiles once (three
 * builds a program per number of lights).
 */
export function addLights(scene: THREE.Scene): void {
  scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x2a3140, 1.5));
  const key = new THREE.DirectionalLight(0xffffff, 2.2);
  key.position.set(3, -4, 7);
  const rim = new THREE.DirectionalLight(0xbfd4ff, 0.8);
  rim.position.set(-5, 4, -2);
  scene.add(key, rim);
}
