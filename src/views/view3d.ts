// What every 3D view shares: its three.js scene, its colours (the palette of the page's colour
// scheme), the size of its region (kept by a ResizeObserver, so frames read no layout), its
// labels (./labelLayer.ts: laid out clear of each other and of the view's title, legend and
// buttons, again only when something moved a label), and its aria-label, rewritten only when
// the words change. A view subclass builds its scene once and implements `draw(state)` and
// `paint()` (every colour, from this.palette).
import * as THREE from 'three';
import type { AppState } from '../model/store';
import { LabelLayer, type Anchored, type Box } from './labelLayer';
import { currentScheme, paletteFor, type ViewPalette } from './palette';
import type { View } from './renderHost';
import { ViewSize } from './viewKit';

/** What labels must keep clear of: the view's title, legend, toolbar and overlay text. */
const OBSTACLES = '.view-title, .view-legend, .view-toolbar, .rig-legend, .rig-banner, .rig-order-caption, .rig-actions, .view-describe';
/** Obstacles are measured with this margin, so a label never touches them. */
const OBSTACLE_MARGIN_PX = 2;

export abstract class View3D implements View {
  readonly scene = new THREE.Scene();
  abstract readonly camera: THREE.PerspectiveCamera;
  protected readonly size: ViewSize;
  protected palette: ViewPalette = paletteFor(currentScheme());
  /** The palette the scene was last painted with; painting happens in the next frame. */
  private painted: ViewPalette | null = null;
  /** Set when labels must be placed again (camera, scene, size); the next frame redraws them. */
  protected labelsDirty = true;
  private readonly labels: LabelLayer;
  private sizeVersion = -1;
  private obstacles: Box[] = [];
  private presenter: boolean | null = null;
  /** The obstacles' text lengths when last measured: their boxes change with them. */
  private obstacleSignature = '';
  private description = '';

  constructor(
    readonly element: HTMLElement,
    protected readonly requestRender: () => void,
    labelClass = 'view-labels',
  ) {
    this.size = new ViewSize(element, requestRender);
    this.labels = new LabelLayer(element, labelClass);
  }

  /** Called every rendered frame: brings the scene up to date, cheaply when nothing changed. */
  update(state: AppState): void {
    if (this.painted !== this.palette) {
      this.painted = this.palette;
      this.scene.background = new THREE.Color(this.palette.background);
      this.paint(state);
    }
    if (state.view.presenter !== this.presenter) {
      this.presenter = state.view.presenter;
      this.relabel();
    }
    if (this.size.version !== this.sizeVersion) {
      this.sizeVersion = this.size.version;
      this.labels.setSize(this.size.width, this.size.height);
      this.labels.remeasure();
      this.obstacleSignature = '';
      this.labelsDirty = true;
      this.resized(this.size.width, this.size.height);
    }
    this.draw(state);
  }

  /** The labels to place this frame (between prepareLabels and placeLabels), with the obstacles measured. */
  private pendingLabels: { labels: Anchored[]; obstacles: readonly Box[] } | null = null;

  /** After the WebGL pass, when the labels must be placed again: writes which show (the first of LabelLayer's steps). */
  prepareLabels(): void {
    if (this.labelsDirty) this.pendingLabels = { labels: this.labels.prepare(this.scene, this.camera), obstacles: [] };
  }

  /** Reads the labels' sizes and the obstacles' boxes (RenderHost reads every view's before any view writes again). */
  measureLabels(): void {
    if (!this.pendingLabels) return;
    this.labels.measureLabels(this.pendingLabels.labels);
    this.pendingLabels.obstacles = this.obstacleBoxes();
  }

  /** Places the labels measured (writes only). */
  placeLabels(): void {
    if (!this.pendingLabels) return;
    this.labels.place(this.pendingLabels.labels, this.pendingLabels.obstacles);
    this.pendingLabels = null;
    this.labelsDirty = false;
  }

  /** The boxes of the view's own text and buttons, in the view's pixels; measured again when their text changes length. */
  private obstacleBoxes(): Box[] {
    const elements = [...this.element.querySelectorAll<HTMLElement>(OBSTACLES)];
    const signature = elements.map((e) => `${e.hidden ? '-' : ''}${e.textContent?.length ?? 0}`).join(',');
    if (signature === this.obstacleSignature) return this.obstacles;
    this.obstacleSignature = signature;
    const origin = this.element.getBoundingClientRect();
    const m = OBSTACLE_MARGIN_PX;
    this.obstacles = elements
      .map((e) => e.getBoundingClientRect())
      .filter((r) => r.width > 0 && r.height > 0)
      .map((r) => ({ left: r.left - origin.left - m, top: r.top - origin.top - m, right: r.right - origin.left + m, bottom: r.bottom - origin.top + m }));
    return this.obstacles;
  }

  /** The type size of the labels changed (presenter mode): measure them again. */
  protected relabel(): void {
    this.labels.remeasure();
    this.obstacleSignature = '';
    this.labelsDirty = true;
  }

  protected abstract draw(state: AppState): void;

  /** Sets every colour from this.palette (called before the first frame and after a scheme change). */
  protected abstract paint(state: AppState): void;

  /** The page's colour scheme changed: repaint in the next frame. */
  setPalette(palette: ViewPalette): void {
    this.palette = palette;
    this.labelsDirty = true;
    this.requestRender();
  }

  /** The region changed size (also once at the start). */
  protected resized(_width: number, _height: number): void {}

  /** Sets the region's aria-label, touching the DOM only when the words changed. */
  protected describe(text: string): void {
    if (text === this.description) return;
    this.description = text;
    this.element.setAttribute('aria-label', text);
  }

  /** Camera moves: redraw, and place the labels again. */
  protected readonly cameraMoved = (): void => {
    this.labelsDirty = true;
    this.requestRender();
  };
}
