// The app's one WebGL 2 context, asked for on the app's own canvas before three.js is given
// it: a browser without WebGL gets a plain message instead of a renderer error, and no
// throw-away context is made just to find out (a context costs a good part of start-up in
// software GL, where classroom laptops without a GPU driver end up).

/** The attributes three.js's WebGLRenderer would ask for with the options the render host uses. */
export const CONTEXT_ATTRIBUTES: WebGLContextAttributes = {
  alpha: true,
  depth: true,
  stencil: false,
  antialias: false,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  powerPreference: 'high-performance',
  failIfMajorPerformanceCaveat: false,
};

/** A WebGL 2 context on `canvas`, or null when the browser has none (or refuses one). */
export function webgl2Context(canvas: HTMLCanvasElement): WebGL2RenderingContext | null {
  try {
    return canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
  } catch {
    return null;
  }
}
