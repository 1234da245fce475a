// What every 3D view shares: its three.js scene, its colours (the palette of the page's colour
// scheme), the size of its region (kept by a ResizeObserver, so frames read no layout), a
// CSS2D label layer that is redrawn only when something moved a label, and its aria-label,
// rewritten only when the words change. A view subclass builds its scene once and implements
// `draw(state)` and `paint()` (every colour, from this.palette).
import * as THREE from 'three';
import type { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import type { AppState } from '../model/store';
import { currentScheme, paletteFor, type ViewPalette } from './palette';
import type { View } from './renderHost';
import { labelLayer, ViewSize } from './viewKit';

export abstract class View3D implements View {
  readonly scene = new THREE.Scene();
  abstract readonly camera: THREE.PerspectiveCamera;
  protected readonly size: ViewSize;
  protected palette: ViewPalette = paletteFor(currentScheme());
  /** The palette the scene was last painted with; painting happens in the next frame. */
  private painted: ViewPalette | null = null;
  /** Set when labels must be placed again (camera, scene, size); the next frame redraws them. */
  protected labelsDirty = true;
  private readonly labels: CSS2DRenderer;
  private sizeVersion = -1;
  private description = '';

  constructor(
    readonly element: HTMLElement,
    protected readonly requestRender: () => void,
    labelClass = 'view-labels',
  ) {
    this.size = new ViewSize(element, requestRender);
    this.labels = labelLayer(element, labelClass);
  }

  /** Called every rendered frame: brings the scene up to date, cheaply when nothing changed. */
  update(state: AppState): void {
    if (this.painted !== this.palette) {
      this.painted = this.palette;
      this.scene.background = new THREE.Color(this.palette.background);
      this.paint(state);
    }
    if (this.size.version !== this.sizeVersion) {
      this.sizeVersion = this.size.version;
      this.labels.setSize(this.size.width, this.size.height);
      this.labelsDirty = true;
      this.resized(this.size.width, this.size.height);
    }
    this.draw(state);
  }

  afterRender(): void {
    if (!this.labelsDirty) return;
    this.labels.render(this.scene, this.camera);
    this.labelsDirty = false;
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
