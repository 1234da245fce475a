// One WebGLRenderer for every 3D view: a single canvas behind the view regions, each view
// drawn into its element's rectangle with the scissor test. Drawing is on demand: a frame
// is rendered only after requestRender() (store changes, resizes, camera moves), so a
// paused, untouched app renders nothing. While the picture moves, the drawing resolution
// adapts to the frame interval (drawingResolution.ts); when it stops, one more frame is
// drawn, at full resolution, if the last was drawn below it.
import * as THREE from 'three';
import { GESTURE_REST_MS, type AppState, type Store } from '../model/store';
import { DrawingResolution, SETTLE_MS } from './drawingResolution';
import { onSchemeChange, paletteFor, type ViewPalette } from './palette';

/** How many recent frame timings to keep. */
const CPU_SAMPLES = 600;
/**
 * Still frames are supersampled (a cheap antialiasing that costs nothing while nothing
 * moves); while playing, frames are drawn at most at the display's own resolution, and less
 * when the measured frame interval says so (drawingResolution.ts), so software GL keeps up on
 * high-density screens. No MSAA: with SwiftShader it doubles the cost of every frame.
 */
const stillPixelRatio = () => Math.min(2, window.devicePixelRatio * 1.5);
const playingPixelRatio = () => Math.min(2, window.devicePixelRatio);
/** The side of the corner warmUp() draws into (CSS pixels). */
const WARM_UP_PX = 4;


export interface View {
  /** The region the view draws into (carries data-testid and aria-label). */
  readonly element: HTMLElement;
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera | THREE.OrthographicCamera;
  /** Brings the scene up to date with the state; cheap when nothing relevant changed. */
  update(state: AppState): void;
  /**
   * After the WebGL pass, the CSS2D labels in three steps, each taken for every view drawn
   * before the next: write which show, read their sizes, place them (writes). One layout
   * serves every view's reads.
   */
  prepareLabels?(): void;
  measureLabels?(): void;
  placeLabels?(): void;
  /** The page's colour scheme changed. */
  setPalette?(palette: ViewPalette): void;
  /** Puts the camera back where a fresh page has it (window.gimbalLab.reset). */
  resetView?(): void;
}

/** What one view cost in its last drawn frame (renderer.info), for the benchmark. */
export interface ViewCost {
  readonly triangles: number;
  readonly calls: number;
  readonly lines: number;
}

/** A view's rectangle on the canvas, in CSS pixels from its bottom-left corner (as WebGL counts). */
interface ViewRect {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

export class RenderHost {
  readonly renderer: THREE.WebGLRenderer;
  framesRendered = 0;
  /** Per view (by its element's data-testid), what its last drawn frame cost. */
  readonly viewCosts: Record<string, ViewCost> = {};
  /** CPU time (ms) of the most recent frames' update+render calls, for the benchmark. */
  readonly frameCpuMs: number[] = [];
  /** Resolves after the first frame in which every view was drawn. */
  readonly firstFrame: Promise<void>;
  private resolveFirstFrame!: () => void;
  private readonly views: View[] = [];
  private scheduled = false;
  /** The animation frame asked for (requestAnimationFrame's handle), while `scheduled`. */
  private frameRequest = 0;
  /** True while frame() updates and draws the views. */
  private drawing = false;
  /** When the pending frame was first asked for (performance.now()). */
  private requestedAt = 0;
  private readonly resolution = new DrawingResolution();
  private settleTimer: ReturnType<typeof setTimeout> | undefined;
  private contextLost = false;
  private readonly resizeObserver: ResizeObserver;
  private readonly size = new THREE.Vector2();

  /** `context`: the canvas's WebGL 2 context, made with webglSupport's CONTEXT_ATTRIBUTES. */
  constructor(
    private readonly canvas: HTMLCanvasElement,
    context: WebGL2RenderingContext,
    private readonly store: Store,
  ) {
    this.firstFrame = new Promise((resolve) => (this.resolveFirstFrame = resolve));
    // Throws when the context cannot be used; main.ts catches and says so.
    this.renderer = new THREE.WebGLRenderer({ canvas, context, antialias: false, alpha: true, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(stillPixelRatio());
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.autoClear = false;
    this.resizeObserver = new ResizeObserver(this.layoutChanged);
    this.resizeObserver.observe(canvas.parentElement ?? canvas);
    store.subscribe(() => this.requestRender());
    onSchemeChange((scheme) => {
      for (const view of this.views) view.setPalette?.(paletteFor(scheme));
    });
    canvas.addEventListener('webglcontextlost', (event) => {
      event.preventDefault();
      this.contextLost = true;
    });
    canvas.addEventListener('webglcontextrestored', () => {
      this.contextLost = false;
      this.requestRender();
    });
  }

  /** Milliseconds spent compiling the views' shader programs (before their first frame), for the benchmark. */
  compileMs = 0;
  private readonly uncompiled: View[] = [];

  /** Every view's camera back where a fresh page has it. */
  resetViews(): void {
    for (const view of this.views) view.resetView?.();
    this.requestRender();
  }

  add(view: View): void {
    this.views.push(view);
    this.layout = null;
    this.uncompiled.push(view);
    this.resizeObserver.observe(view.element);
    this.requestRender();
  }

  get isContextLost(): boolean {
    return this.contextLost;
  }

  /**
   * Where the canvas and each view are (the views' rectangles on the canvas, which scrolls with
   * them), measured once and kept while the picture moves, until a resize: a frame that reads
   * layout after the input's handlers wrote the DOM forces a layout of its own, before the one
   * the frame needs anyway. A frame with nothing moving measures again.
   */
  private layout: { readonly width: number; readonly height: number; readonly views: ReadonlyMap<View, ViewRect> } | null = null;

  private readonly layoutChanged = (): void => {
    this.layout = null;
    this.requestRender();
  };

  /** The canvas's size and each view's rectangle on it (null: not drawn), read in one go. */
  private measure(): NonNullable<RenderHost['layout']> {
    const host = this.canvas.getBoundingClientRect();
    const views = new Map<View, ViewRect>();
    for (const view of this.views) {
      const rect = view.element.getBoundingClientRect();
      const w = Math.round(rect.width);
      const h = Math.round(rect.height);
      if (w < 2 || h < 2 || rect.bottom < host.top || rect.top > host.bottom) continue;
      views.set(view, { x: Math.round(rect.left - host.left), y: Math.round(host.bottom - rect.bottom), w, h });
    }
    return { width: Math.max(1, Math.round(host.width)), height: Math.max(1, Math.round(host.height)), views };
  }

  requestRender = (): void => {
    // Asked for while the views are brought up to date for this frame (a view framing its new
    // content moves its camera, say): this frame draws that view after its update anyway. A
    // second frame for it cost start-up a whole frame and its read-back (the first frame asked
    // for one this way), and a drag step that reframed the S³ view one more.
    if (this.scheduled || this.drawing) return;
    // Start-up draws two frames: the first, as soon as the views are built, and the sharp one
    // finishStartup() draws once every chunk is in. What asks for a frame in between (a chunk
    // laying out its panel, a font) is drawn by that one, unless the picture moves (playing, a drag).
    if (this.starting && this.framesRendered > 0 && !this.store.gestureOpen && !this.store.get().playing) return;
    this.scheduled = true;
    this.requestedAt = performance.now();
    this.frameRequest = requestAnimationFrame(this.frame);
  };

  /** A frame was drawn by drawNow() since the last animation frame began. */
  private drewEarly = false;

  /**
   * Draws the frame asked for now, instead of at the next animation frame, and hands its
   * commands to the GPU: for input handled as it happens (a ring dragged, ./rig/rigDrag.ts; a
   * ring's arrow key, ./rig/rigKeys.ts), so the picture is drawn while the browser waits for its
   * next frame, which then only hands it over. Once between two animation frames: a second
   * input in the same interval is drawn by the next frame, as without this. Nothing asked for,
   * a frame being drawn, start-up or a lost context: does nothing.
   */
  drawNow = (): void => {
    if (!this.scheduled || this.drawing || this.starting || this.contextLost || this.drewEarly) return;
    cancelAnimationFrame(this.frameRequest);
    this.frame();
    this.renderer.getContext().flush();
    this.drewEarly = true;
    requestAnimationFrame(() => (this.drewEarly = false));
  };

  /** Whether a frame is asked for and not drawn yet (or a settle timer waits to ask for the sharp one). */
  get framePending(): boolean {
    return (this.scheduled || this.settleTimer !== undefined) && !this.contextLost;
  }

  /** Resolves after the next frame drawn, or at once when none is pending (window.gimbalLab.settled). */
  nextFrameDrawn(): Promise<void> {
    if (!this.framePending) return Promise.resolve();
    return new Promise((resolve) => this.afterNextFrame.push(resolve));
  }

  /** The pixel ratio of the last frame drawn (lower than the still one while moving on a slow machine). */
  get pixelRatio(): number {
    return this.renderer.getPixelRatio();
  }

  /**
   * The frame's pixel ratio; a frame drawn below the still ratio is followed, once nothing
   * has asked for a frame for SETTLE_MS, by one at full resolution (so a still picture is sharp).
   */
  private pixelRatioFor(state: AppState, now: number): number {
    const full = stillPixelRatio();
    // A drag or a held key moves the picture as playing does: its frames, however sparse (a
    // slow hand), are drawn at most at the display's own ratio, so the frame that shows a
    // pointer move comes quickly, and the sharp frame follows once the gesture has ended
    // (settle). Start-up is motion too: the page is still coming in (chunks, fonts, layout),
    // its few frames are drawn at the display's own ratio and finishStartup() draws the sharp one.
    const gesture = this.store.gestureOpen;
    const moving = state.playing || gesture || this.starting;
    const settleFrame = this.settling;
    this.settling = false;
    const adapted = this.resolution.frame({
      now, requestedAt: this.requestedAt, playing: state.playing, gesture: gesture || this.starting, full, cap: moving ? playingPixelRatio() : full,
    });
    const ratio = settleFrame && !state.playing ? full : adapted;
    clearTimeout(this.settleTimer);
    // (During start-up finishStartup() draws the sharp frame, once.)
    this.settleTimer = ratio < full && !this.starting ? setTimeout(this.settle, SETTLE_MS) : undefined;
    return ratio;
  }

  /** Until finishStartup(): frames are drawn at the display's own ratio. */
  private starting = true;
  private afterNextFrame: (() => void)[] = [];

  /**
   * Start-up is over (main.ts: every chunk the first screen needs is in): draws one frame at
   * full resolution and resolves once it is drawn (at once without WebGL or when the context is lost).
   */
  finishStartup(): Promise<void> {
    clearTimeout(this.settleTimer);
    if (this.contextLost) {
      this.starting = false;
      return Promise.resolve();
    }
    return new Promise((resolve) => {
      // The last parts in may have changed the views' layout just now (a chunk building its
      // panel, a lesson opened by a link moving the views on a phone), and the ResizeObservers
      // say so after this update's animation frames. The sharp frame is asked for in that
      // update, so it is drawn in the next, with every size settled: the last frame start-up draws.
      requestAnimationFrame(() => {
        this.starting = false;
        this.afterNextFrame.push(resolve);
        this.settle();
      });
    });
  }

  /** When the last frame was drawn (performance.now()). */
  private lastFrameAt = 0;
  /** True for the frame the settle timer asked for. */
  private settling = false;
  private readonly settle = (): void => {
    // A hand pausing mid-drag: the sharp frame waits for the release (or a rest, GESTURE_REST_MS),
    // so the next move's frame is drawn at the ratio of the ones before it (a change of ratio
    // reallocates the canvas).
    if (this.store.gestureOpen && !this.starting && performance.now() - this.lastFrameAt < GESTURE_REST_MS) {
      this.settleTimer = setTimeout(this.settle, SETTLE_MS);
      return;
    }
    this.settling = true;
    this.requestRender();
  };

  private readonly frame = (): void => {
    this.scheduled = false;
    if (this.contextLost) {
      for (const done of this.afterNextFrame.splice(0)) done();
      return;
    }
    const started = performance.now();
    const state = this.store.get();
    this.drawing = true;
    try {
      this.draw(state, started);
    } finally {
      this.drawing = false;
    }
    this.framesRendered++;
    this.frameCpuMs.push(performance.now() - started);
    if (this.frameCpuMs.length > CPU_SAMPLES) this.frameCpuMs.shift();
    if (this.framesRendered === 1) performance.mark('gimbal:first-frame');
    this.resolveFirstFrame();
    for (const done of this.afterNextFrame.splice(0)) done();
  };

  /** The frame's work: every view brought up to date and drawn into its rectangle. */
  private draw(state: AppState, started: number): void {
    // Moving (playing, a drag going on), the layout measured last holds; a still frame measures again.
    const moving = state.playing || (this.store.gestureOpen && started - this.lastFrameAt < GESTURE_REST_MS);
    this.lastFrameAt = started;
    this.compileNew();
    if (!moving) this.layout = null;
    const layout = (this.layout ??= this.measure());
    const { width, height } = layout;
    const ratio = this.pixelRatioFor(state, started);
    const size = this.renderer.getSize(this.size);
    // One resize of the drawing buffer (each costs a reallocation in software GL), not one for the ratio and one for the size.
    if (this.renderer.getPixelRatio() !== ratio || size.x !== width || size.y !== height) this.renderer.setDrawingBufferSize(width, height, ratio);

    this.renderer.setScissorTest(false);
    this.renderer.clear();
    this.renderer.setScissorTest(true);
    for (const view of this.views) {
      const rect = layout.views.get(view);
      if (!rect) continue;
      const { x, y, w, h } = rect;
      view.update(state);
      this.renderer.setViewport(x, y, w, h);
      this.renderer.setScissor(x, y, w, h);
      const camera = view.camera;
      if (camera instanceof THREE.PerspectiveCamera) {
        if (camera.aspect !== w / h) {
          camera.aspect = w / h;
          camera.updateProjectionMatrix();
        }
      }
      this.renderer.render(view.scene, camera);
      const { triangles, calls, lines } = this.renderer.info.render;
      this.viewCosts[view.element.dataset.testid ?? view.element.id] = { triangles, calls, lines };
    }
    // The labels: every view's writes, then every view's reads (one layout), then its placing.
    for (const view of this.views) if (layout.views.has(view)) view.prepareLabels?.();
    for (const view of this.views) if (layout.views.has(view)) view.measureLabels?.();
    for (const view of this.views) if (layout.views.has(view)) view.placeLabels?.();
  }

  /**
   * Start-up, once the views are added and before the rest of the page is built: compiles
   * their programs and draws each scene once into a corner a few pixels wide, and hands the
   * commands to the GPU at once. With software GL the first draw of each kind of object costs
   * the GPU process far more than drawing it (SwiftShader builds its drawing routines on first
   * use), and the page's main thread waits for that in the first frame's hand-over to the
   * compositor: in a trace on a loaded 2-core machine, 0.77 s for the first frame against 0.14 s
   * for the sharper frame after it. Done here, that work goes on while the main thread builds
   * the timeline, the plots and the panels (the first frame's wait was 0.24 s in the same trace).
   * Draws no frame (the first frame draws and counts the picture).
   */
  warmUp(): void {
    if (this.contextLost) return;
    this.drawing = true;
    try {
      this.compileNew();
      this.renderer.setScissorTest(true);
      for (const view of this.views) {
        this.renderer.setViewport(0, 0, WARM_UP_PX, WARM_UP_PX);
        this.renderer.setScissor(0, 0, WARM_UP_PX, WARM_UP_PX);
        this.renderer.render(view.scene, view.camera);
      }
      this.renderer.getContext().flush();
    } finally {
      this.drawing = false;
    }
  }

  /** Compiles the programs of views added since the last frame, up front and timed. */
  private compileNew(): void {
    if (this.uncompiled.length === 0) return;
    const started = performance.now();
    for (const view of this.uncompiled.splice(0)) {
      view.update(this.store.get());
      this.renderer.compile(view.scene, view.camera);
    }
    this.compileMs += performance.now() - started;
  }
}
