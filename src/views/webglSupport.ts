// Asks the browser for a WebGL 2 context on a throw-away canvas before three.js tries,
// so a browser without WebGL gets a plain message instead of a renderer error.
export function hasWebGL2(): boolean {
  try {
    const canvas = document.createElement('canvas');
    const gl = canvas.getContext('webgl2');
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    return gl !== null;
  } catch {
    return false;
  }
}
