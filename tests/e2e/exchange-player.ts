// A real X3D browser for the exchange tests: X_ITE (npm x_ite), served by the test itself from
// node_modules through page.route, in a page (and browser context) of its own. `playWorld` loads
// a VRML97 or X3D text and records, frame by frame while its own TimeSensor runs, the
// TimeSensor's fraction and the rotation of each named Transform. The player's clock is
// Playwright's (context.clock): once the world is loaded, the world's time is advanced a frame
// at a time rather than waited for, so a 4 s cycle costs its frames' drawing, not 4 s. A node inside a prototype instance is named by a
// path: the instance (its DEF name, or `@2` for the scene's third root node), then DEF names
// inside its body, joined by `/` (`@0/T`: the TimeSensor T of the first root's instance).
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import type { BrowserContext, Page } from '@playwright/test';

const X_ITE_DIR = join(process.cwd(), 'node_modules', 'x_ite', 'dist');
const TYPES: Record<string, string> = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.woff2': 'font/woff2', '.ttf': 'font/ttf' };

const PLAYER_PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>X_ITE player</title>
<script src="x_ite.min.js"></script></head>
<body style="margin:0;background:#222"><x3d-canvas style="width:240px;height:150px;display:block" splashScreen="false" contextMenu="false" notifications="false"></x3d-canvas></body></html>`;

export interface PlayerSample {
  /** The TimeSensor's fraction_changed in that frame. */
  readonly fraction: number;
  /** Each recorded Transform's rotation as a quaternion w, x, y, z. */
  readonly rotations: Record<string, [number, number, number, number]>;
}

export interface Player {
  readonly page: Page;
  /** Console warnings and errors of the player page since openPlayer() returned it. */
  readonly messages: string[];
  /**
   * Loads the world and records whole cycles of its TimeSensor `clock`, as many as it takes
   * to have `minSamples` frames (one frame every FRAME_STEP_MS of the world's time).
   */
  playWorld(text: string, clock: string, transforms: readonly string[], minSamples?: number, startClock?: boolean): Promise<PlayerSample[]>;
  /** A Transform's rotation field as loaded (w, x, y, z). */
  rotationOf(name: string): Promise<[number, number, number, number]>;
}

/**
 * An origin of its own, answered only by page.route: the app's service worker (which would
 * take requests on the app's origin before any route could) never sees it.
 */
const ORIGIN = 'http://x-ite.test/';

/** The world's time from one recorded frame to the next (ms). */
const FRAME_STEP_MS = 97;

/** The worker's player (loading X_ITE costs seconds here), with the page it was last opened beside. */
let workers: { player: Promise<Player>; beside: Page } | null = null;

/**
 * The player, beside the page of `context`: a page in a browser context of its own on the same
 * browser (its clock is installed, which would stop the app's timers in a shared context). Each
 * worker opens one and keeps it, with its messages cleared for each caller; each playWorld loads
 * its world anew (replaceWorld). A player whose page was closed is opened again.
 */
export async function openPlayer(context: BrowserContext): Promise<Player> {
  const beside = context.pages()[0]!;
  if (workers && !(await workers.player).page.isClosed() && (await workers.player).page.context().browser() === context.browser()) {
    workers.beside = beside;
    const player = await workers.player;
    player.messages.length = 0;
    return player;
  }
  workers = { player: launchPlayer(context), beside };
  return workers.player;
}

async function launchPlayer(context: BrowserContext): Promise<Player> {
  const origin = ORIGIN;
  const own = await context.browser()!.newContext({ viewport: { width: 320, height: 200 } });
  await own.clock.install();
  const page = await own.newPage();
  page.on('close', () => void own.close().catch(() => {}));
  const messages: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') messages.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => messages.push(`uncaught: ${e.message}`));
  await page.route(`${origin}__x_ite__/**`, async (route) => {
    const path = new URL(route.request().url()).pathname.replace(/^\/__x_ite__\//, '');
    if (path === 'player.html') return route.fulfill({ contentType: 'text/html', body: PLAYER_PAGE });
    const file = normalize(join(X_ITE_DIR, path));
    if (!file.startsWith(X_ITE_DIR)) return route.fulfill({ status: 403 });
    try {
      return await route.fulfill({ contentType: TYPES[extname(file)] ?? 'application/octet-stream', body: await readFile(file) });
    } catch {
      return route.fulfill({ status: 404 });
    }
  });
  await page.goto(`${origin}__x_ite__/player.html`);
  await page.waitForFunction(() => typeof (window as unknown as { X3D?: unknown }).X3D === 'function');
  return {
    page,
    messages,
    async playWorld(text, clock, transforms, minSamples = 12, startClock = false) {
      // A page in the background gets few animation frames; the player must be in front.
      await page.bringToFront();
      // The world is loaded while the clock runs (X_ITE's loading may wait on timers)…
      await page.clock.resume();
      await page.evaluate(
        async ({ text, clock, transforms }) => {
          // X_ITE's scripting interface (SAI): the browser of the <x3d-canvas>, a scene from text.
          const X3D = (window as unknown as { X3D: any }).X3D;
          await X3D();
          const browser = X3D.getBrowser('x3d-canvas');
          const scene = await browser.createX3DFromString(text);
          await browser.replaceWorld(scene);
          // A node by path: the first step in the scene, each later one in the body of the prototype instance before it.
          const resolve = (path: string) => {
            const [first, ...inner] = path.split('/');
            let node = first!.startsWith('@') ? scene.rootNodes[Number(first!.slice(1))] : scene.getNamedNode(first);
            for (const name of inner) node = node.getValue().getBody().getNamedNode(name);
            return node;
          };
          (window as unknown as { playing: unknown }).playing = { sensor: resolve(clock), nodes: transforms.map((name: string) => [name, resolve(name)] as const), samples: [], done: false };
        },
        { text, clock, transforms: [...transforms] },
      );
      // …then stopped, and the recording runs in the world's time, advanced frame by frame.
      await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
      await page.evaluate(
        ({ minSamples, startClock }) => {
          const playing = (window as unknown as { playing: { sensor: any; nodes: [string, any][]; samples: PlayerSample[]; done: boolean } }).playing;
          const { sensor, nodes, samples } = playing;
          // A world that starts its clock on a touch (startTime from a TouchSensor): start it now, as a touch would.
          if (startClock) sensor.startTime = Date.now() / 1000; // X3D times are seconds since 1970
          const quat = (r: { x: number; y: number; z: number; angle: number }): [number, number, number, number] => {
            const n = Math.hypot(r.x, r.y, r.z) || 1;
            const s = Math.sin(r.angle / 2) / n;
            return [Math.cos(r.angle / 2), r.x * s, r.y * s, r.z * s];
          };
          let wraps = -1;
          let last = Infinity;
          const frame = () => {
            const fraction = sensor.fraction_changed as number;
            const wrapped = fraction < last;
            if (wrapped) wraps++;
            last = fraction;
            // Whole cycles only: from the first wrap on, until a wrap once there are enough frames.
            if (wrapped && wraps >= 2 && samples.length >= minSamples) {
              playing.done = true;
              return;
            }
            if (wraps >= 1) {
              const rotations: Record<string, [number, number, number, number]> = {};
              for (const [name, node] of nodes) rotations[name] = quat(node.rotation);
              samples.push({ fraction, rotations });
            }
            requestAnimationFrame(frame);
          };
          requestAnimationFrame(frame);
        },
        { minSamples, startClock },
      );
      const done = () => page.evaluate(() => (window as unknown as { playing: { done: boolean } }).playing.done);
      // One frame a step (the due animation frames fire once: X_ITE's, then the recorder's), a step
      // being 97 ms of the world's time, a length no cycle here is a multiple of, so the frames fall
      // at other fractions in each cycle, as a real machine's uneven frames do.
      for (let step = 0; !(await done()); step++) {
        // Two whole cycles and a part of one: a minute of the world's time is far more than any world here needs.
        if (step * FRAME_STEP_MS >= 60_000) throw new Error(`the TimeSensor ${clock} did not wrap twice in 60 s of the world's time`);
        await page.clock.fastForward(FRAME_STEP_MS);
      }
      const samples = await page.evaluate(() => (window as unknown as { playing: { samples: PlayerSample[] } }).playing.samples);
      // The app's page in front again, as it is when the player is closed.
      if (workers && !workers.beside.isClosed()) await workers.beside.bringToFront();
      return samples;
    },
    async rotationOf(name) {
      return page.evaluate((name) => {
        const X3D = (window as unknown as { X3D: any }).X3D;
        const r = X3D.getBrowser('x3d-canvas').currentScene.getNamedNode(name).rotation;
        const n = Math.hypot(r.x, r.y, r.z) || 1;
        const s = Math.sin(r.angle / 2) / n;
        return [Math.cos(r.angle / 2), r.x * s, r.y * s, r.z * s] as [number, number, number, number];
      }, name);
    },
  };
}

/** Rotation angle between two quaternions (w, x, y, z), sign-blind, in radians. */
export function angleBetween(a: readonly number[], b: readonly number[]): number {
  const diff = Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!, a[3]! - b[3]!);
  const sum = Math.hypot(a[0]! + b[0]!, a[1]! + b[1]!, a[2]! + b[2]!, a[3]! + b[3]!);
  // For unit a, b: |a − b| = 2 sin(θ/4), |a + b| = 2 cos(θ/4) (or swapped for −b); accurate near 0, unlike acos.
  return 4 * Math.atan2(Math.min(diff, sum), Math.max(diff, sum));
}

/**
 * Issue 19's half turns: identity, 180° about z, 90° about z stored as −q, then a half turn about
 * key 2's body x (a·b = 0 from the flipped key 3); the Euler body bakes 0 0 1 0 → 0 0 1 π.
 */
export const HALF_TURNS = {
  order: 'XYZ', frame: 'intrinsic', compare: ['euler', 'slerp'], slerpPath: 'shortest',
  keyframes: [
    { time: 0, q: { w: 1, x: 0, y: 0, z: 0 } },
    { time: 1, q: { w: 0, x: 0, y: 0, z: 1 } },
    { time: 2, q: { w: -Math.SQRT1_2, x: 0, y: 0, z: -Math.SQRT1_2 } },
    { time: 3, q: { w: 0, x: 0, y: 1, z: 0 } },
  ],
  time: 0,
} as const;
