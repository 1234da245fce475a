// Labels of a 3D view, laid out so that they never overlap one another, the view's title,
// legend or buttons. Each label is a CSS2DObject in the scene (its anchor is the object's
// position); a layout step projects the anchors, then places the labels in order of
// importance, each at the first free spot around its anchor — the preferred side first, then
// the other sides, then further out with a short leader line back to the anchor — and hides
// a label for which no spot is free. A label keeps last time's spot while it is still free,
// so labels that move with the rings do not flicker from side to side. Labels that would pile
// up — marks of one kind (the S³ view's keys) lying on top of each other on screen — first
// merge into one label at their middle ("K3–K9"), so a crowded view shows one readable label
// instead of a heap, or of most labels hidden.
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { setAttr, svg } from '../dom/el';
import { keyRunsLabel } from '../text/viewText';

export interface Box {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

/** How much a label matters: more important labels are placed first and win the space. */
export const LABEL_PRIORITY = { method: 6, ring: 5, key: 4, axis: 3, antipode: 2, note: 1 } as const;

/** Space between a label and its anchor, and between neighbouring labels, px. */
const GAP_PX = 3;
/** Leader lines are drawn for labels placed this far (px) or more from their anchor. */
const LEADER_FROM_PX = 14;
/** How far out a displaced label may go: rings of candidate spots at these multiples of its size. */
const RINGS = [0, 1, 2] as const;

/** Marks of one merge group closer than this on screen (px) share one label. */
const MERGE_PX = 16;

/** A label that may merge with others of its group: `label.userData.merge`. */
export interface MergeTag {
  /** Labels merge only within a group (keys with keys, antipodes with antipodes). */
  readonly group: string;
  /** Written before the key numbers: "K", "−K". */
  readonly prefix: string;
  /** The key's index, from 0. */
  readonly index: number;
}

/** A label to place: its anchor on screen (from LabelLayer.prepare). */
export interface Anchored {
  object: CSS2DObject;
  x: number;
  y: number;
  priority: number;
  order: number;
}

/**
 * Heaps of anchors: each anchor joins the first heap whose first anchor lies within
 * MERGE_PX, or starts a heap of its own; so a heap is at most 2 × MERGE_PX across and a
 * row of close marks becomes a few labels, not one for the whole row. Lists of indices.
 */
function clusters(items: readonly Anchored[]): number[][] {
  const heaps: number[][] = [];
  items.forEach((item, i) => {
    const heap = heaps.find((h) => Math.hypot(items[h[0]!]!.x - item.x, items[h[0]!]!.y - item.y) < MERGE_PX);
    if (heap) heap.push(i);
    else heaps.push([i]);
  });
  return heaps;
}

/**
 * Merges the labels of each group whose anchors pile up: the first label of a heap takes
 * the heap's words and its middle, the others are hidden. Returns the labels left to place.
 */
export function mergeCrowded(labels: readonly Anchored[]): Anchored[] {
  const kept: Anchored[] = [];
  const byGroup = new Map<string, Anchored[]>();
  for (const label of labels) {
    const tag = label.object.userData.merge as MergeTag | undefined;
    if (!tag) kept.push(label);
    else byGroup.set(tag.group, [...(byGroup.get(tag.group) ?? []), label]);
  }
  for (const members of byGroup.values()) {
    for (const cluster of clusters(members)) {
      const heap = cluster.map((i) => members[i]!);
      const first = heap[0]!;
      const tags = heap.map((l) => l.object.userData.merge as MergeTag);
      const text = keyRunsLabel(tags[0]!.prefix, tags.map((t) => t.index));
      if (first.object.element.textContent !== text) first.object.element.textContent = text;
      for (const other of heap.slice(1)) other.object.element.style.display = 'none';
      first.x = heap.reduce((sum, l) => sum + l.x, 0) / heap.length;
      first.y = heap.reduce((sum, l) => sum + l.y, 0) / heap.length;
      kept.push(first);
    }
  }
  return kept;
}

/** The candidate spots of each preferred side (labels have a few), made once: a drag lays labels out every frame. */
const candidateSpots = new Map<string, readonly (readonly [number, number])[]>();

/** Candidate offsets of the label's box (relative to anchor, in units of its width/height), preferred first. */
function candidates(center: THREE.Vector2): readonly (readonly [number, number])[] {
  const key = `${center.x} ${center.y}`;
  let spots = candidateSpots.get(key);
  if (!spots) candidateSpots.set(key, (spots = makeCandidates(center)));
  return spots;
}

function makeCandidates(center: THREE.Vector2): [number, number][] {
  const preferred: [number, number] = [-center.x, -center.y];
  const around: [number, number][] = [
    [0.15, -1.1], [0.15, 0.1], [-1.15, -1.1], [-1.15, 0.1], [-0.5, -1.25], [-0.5, 0.25], [0.2, -0.5], [-1.2, -0.5],
  ];
  const spots: [number, number][] = [];
  for (const ring of RINGS) {
    for (const [x, y] of ring === 0 ? [preferred, ...around] : around) spots.push([x * (1 + ring), y * (1 + ring)]);
  }
  return spots;
}

function overlaps(a: Box, b: Box): boolean {
  return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
}

function visibleInScene(object: THREE.Object3D): boolean {
  for (let o: THREE.Object3D | null = object; o; o = o.parent) if (!o.visible) return false;
  return true;
}

interface Measured {
  /** The text's shape when measured (shapeOf). */
  text: string;
  width: number;
  height: number;
  /** Index of the candidate spot used last time. */
  spot: number;
  /** The transform written last. */
  transform: string;
}

/** A label's text with every digit as 0: with tabular figures, texts of one shape have one size. */
function shapeOf(text: string | null): string {
  return (text ?? '').replace(/[0-9]/g, '0');
}

/** Shows or hides a label, writing its style only when that changes. */
function display(element: HTMLElement, shown: boolean): void {
  const value = shown ? '' : 'none';
  if (element.style.display !== value) element.style.display = value;
}

export class LabelLayer {
  readonly element: HTMLElement;
  private readonly leaders: SVGSVGElement;
  /** The leader lines drawn last, in order. */
  private readonly lines: SVGLineElement[] = [];
  private readonly measured = new WeakMap<HTMLElement, Measured>();
  private width = 1;
  private height = 1;
  private readonly point = new THREE.Vector3();
  private readonly viewProjection = new THREE.Matrix4();

  constructor(host: HTMLElement, className: string) {
    this.element = document.createElement('div');
    this.element.className = className;
    this.element.setAttribute('aria-hidden', 'true');
    this.leaders = svg('svg', { class: 'view-leaders', width: '100%', height: '100%' });
    this.element.append(this.leaders);
    host.append(this.element);
  }

  setSize(width: number, height: number): void {
    this.width = width;
    this.height = height;
  }

  /**
   * Labels are placed in three steps, which write, read and write the page (prepare,
   * measureLabels, place): a frame takes each step for every view in turn (RenderHost), so the
   * sizes of all the views' labels are read in one layout, not one forced by each view after the
   * one before wrote its labels. This first one writes which labels show and returns those to
   * place, with their anchors on screen.
   */
  prepare(scene: THREE.Scene, camera: THREE.Camera): Anchored[] {
    scene.updateMatrixWorld();
    camera.updateMatrixWorld();
    this.viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const anchored: Anchored[] = [];
    let order = 0;
    scene.traverse((object) => {
      if (!(object as { isCSS2DObject?: boolean }).isCSS2DObject) return;
      const label = object as CSS2DObject;
      if (label.element.parentNode !== this.element) {
        // Placed by transform from the layer's top-left corner.
        label.element.style.left = '0';
        label.element.style.top = '0';
        this.element.append(label.element);
      }
      const p = this.point.setFromMatrixPosition(label.matrixWorld).applyMatrix4(this.viewProjection);
      const shown = visibleInScene(label) && p.z >= -1 && p.z <= 1 && label.element.textContent !== '';
      // Written only when it changes (as below): a drag lays the labels out every frame.
      display(label.element, shown);
      if (!shown) return;
      const x = (p.x * 0.5 + 0.5) * this.width;
      const y = (-p.y * 0.5 + 0.5) * this.height;
      anchored.push({ object: label, x, y, priority: (label.userData.priority as number | undefined) ?? 0, order: order++ });
    });
    return mergeCrowded(anchored);
  }

  /** The second step: reads the sizes of the labels to place (see measure). */
  measureLabels(labels: readonly Anchored[]): void {
    this.measure(labels.map((l) => l.object.element));
  }

  /** The last step: places the labels (measured) clear of `obstacles` and of each other, and draws their leader lines. */
  place(labels: Anchored[], obstacles: readonly Box[]): void {
    labels.sort((a, b) => b.priority - a.priority || a.order - b.order);
    const placed: Box[] = [...obstacles];
    let lines = 0;
    for (const label of labels) {
      const box = this.placeOne(label.object, label.x, label.y, placed);
      const element = label.object.element;
      if (!box) {
        display(element, false);
        continue;
      }
      placed.push(box);
      const size = this.measured.get(element)!;
      const transform = `translate(${box.left.toFixed(1)}px, ${box.top.toFixed(1)}px)`;
      if (size.transform !== transform) element.style.transform = size.transform = transform;
      if (this.leader(box, label.x, label.y, lines)) lines++;
    }
    for (const line of this.lines.splice(lines)) line.remove();
  }

  /**
   * Reads the size of every label whose text changed shape (one layout for all of them). Digits
   * are all as wide (tabular figures, views.css), so a ring's angle ticking over, as in a drag,
   * keeps the size measured and reads no layout.
   */
  private measure(elements: readonly HTMLElement[]): void {
    const stale = elements.filter((e) => this.measured.get(e)?.text !== shapeOf(e.textContent) || e.classList.contains('is-resized'));
    const sizes = stale.map((e) => ({ e, width: e.offsetWidth, height: e.offsetHeight }));
    for (const { e, width, height } of sizes) {
      const known = this.measured.get(e);
      this.measured.set(e, { text: shapeOf(e.textContent), width, height, spot: known?.spot ?? 0, transform: known?.transform ?? '' });
    }
  }

  /** Forgets the sizes measured so far (the type size changed: presenter mode, a resize). */
  remeasure(): void {
    for (const child of this.element.children) {
      const entry = this.measured.get(child as HTMLElement);
      if (entry) entry.text = '\u0000';
    }
  }

  private placeOne(label: CSS2DObject, x: number, y: number, placed: readonly Box[]): Box | null {
    const size = this.measured.get(label.element)!;
    const spots = candidates(label.center);
    const fits = (i: number): Box | null => {
      const [dx, dy] = spots[i]!;
      const left = x + dx * size.width + Math.sign(dx + 0.5) * GAP_PX;
      const top = y + dy * size.height + Math.sign(dy + 0.5) * GAP_PX;
      const box = { left, top, right: left + size.width, bottom: top + size.height };
      if (box.left < 0 || box.top < 0 || box.right > this.width || box.bottom > this.height) return null;
      const padded = { left: box.left - GAP_PX, top: box.top - GAP_PX, right: box.right + GAP_PX, bottom: box.bottom + GAP_PX };
      return placed.some((other) => overlaps(padded, other)) ? null : box;
    };
    const kept = fits(size.spot);
    if (kept) return kept;
    for (let i = 0; i < spots.length; i++) {
      const box = fits(i);
      if (box) {
        size.spot = i;
        return box;
      }
    }
    return null;
  }

  /**
   * A short line from the anchor to the nearest point of a label placed away from it, as the
   * layer's line number `index` (the lines are kept and moved, not made anew); false if none is needed.
   */
  private leader(box: Box, x: number, y: number, index: number): boolean {
    const nx = Math.min(box.right, Math.max(box.left, x));
    const ny = Math.min(box.bottom, Math.max(box.top, y));
    if (Math.hypot(nx - x, ny - y) < LEADER_FROM_PX) return false;
    let line = this.lines[index];
    if (!line) {
      line = svg('line', { class: 'view-leader' });
      this.lines.push(line);
      this.leaders.append(line);
    }
    setAttr(line, 'x1', x.toFixed(1));
    setAttr(line, 'y1', y.toFixed(1));
    setAttr(line, 'x2', nx.toFixed(1));
    setAttr(line, 'y2', ny.toFixed(1));
    return true;
  }
}
