// window.gimbalLab: the typed bridge automated UI tests drive (docs/test-api.md). It goes
// through the same commands as the UI and reads the same sampling code the views draw, so
// what a test sees is what a student sees. Only main.ts imports this module.
import type { ImportOptions, ImportReport } from './exchange/trackImport';
import type { EulerFrame, EulerOrder, Method, Quat } from './math';
import type { TaskSnapshot } from './lessons/types';
import type { Commands } from './model/commands';
import { gimbalAt, sampleAll } from './model/sampling';
import type { SceneInput } from './model/sceneInput';
import type { Store } from './model/store';

import type { ImportResult } from './exchange/importResult';
import type { CheckSnapshot } from './check/session';

export type PlainQuat = { w: number; x: number; y: number; z: number };

export interface GimbalLabApi {
  ready: Promise<void>;
  getState(): {
    order: EulerOrder; frame: EulerFrame; compare: [Method, Method]; time: number; playing: boolean;
    keyframes: { time: number; q: PlainQuat; euler: [number, number, number] }[];
    gimbal: { angles: [number, number, number]; locked: boolean };
    lesson: string;
    /**
     * The lessons' question seed a link carries (setScene({ seed }) repeats the same question):
     * the open question's while it is asked, the next question's once it is answered.
     */
    seed: number;
    /** The open lesson's task, or null when no lesson is open. */
    task: TaskSnapshot | null;
    /** Ids of the lessons whose task is done. */
    progress: string[];
    /** The concept check (Check tab): phase, item, scores as fractions (docs/test-api.md); null until `ready`. */
    check: CheckSnapshot | null;
  };
  setScene(scene: SceneInput): void;
  seek(time: number): void;
  play(): void;
  pause(): void;
  sample(time: number): Record<Method, PlainQuat>;
  /**
   * Imports VRML97 / X3D (classic or XML) text, glTF JSON or BVH; `options` choose the track
   * (index or name), the reduction tolerance in degrees (default 0.5) and the Euler filter.
   */
  importText(text: string, options?: ImportOptions): ImportResult;
  /** The same for bytes (a .glb, or any of the text formats as UTF-8); an array of byte values works too. */
  importBytes(bytes: Uint8Array | ArrayBuffer | number[], options?: ImportOptions): ImportResult;
  /** What the last import read (null after a failed one): tracks, keys kept, worst error, near-lock stretches, angle jumps. */
  lastImport(): ImportReport | null;
  /**
   * Back to a fresh page's state without a reload: the default scene, an empty history, no
   * lesson open and no progress, panels and presenter mode closed, view cameras reset, and
   * the storage the app owns cleared. Resolves once the views have drawn that state.
   */
  reset(): Promise<void>;
  /**
   * Resolves once the page shows the current state everywhere: the views have drawn it (and laid
   * out their labels), every view's words are written (they wait for the state to settle), and the
   * panels and the status line have drawn it. Waits on the page's own work, never a fixed time;
   * while playing, it resolves after the next frame. With `wordsNow`, views' words that wait for
   * the state to settle are written at once, as they would be once it had stood still that long
   * (for a test that reads the words of a state it has finished setting up).
   */
  settled(options?: { wordsNow?: boolean }): Promise<void>;
  stats(): {
    framesRendered: number; frameCpuMs: number[]; views: Record<string, { triangles: number; calls: number; lines: number }>;
    /** Time spent compiling shader programs before the first frames. */
    compileMs: number;
    /**
     * The pixel ratio (drawing-buffer pixels per CSS pixel) the 3D views were last drawn at:
     * the still ratio when standing still, less while moving on a machine that cannot keep up
     * (0 without WebGL).
     */
    pixelRatio: number;
  };
}

declare global {
  interface Window {
    gimbalLab: GimbalLabApi;
  }
}

const plain = (q: Quat): PlainQuat => ({ w: q.w, x: q.x, y: q.y, z: q.z });

export interface TestApiDeps {
  store: Store;
  commands: Commands;
  ready: Promise<void>;
  framesRendered(): number;
  frameCpuMs(): number[];
  viewCosts(): Record<string, { triangles: number; calls: number; lines: number }>;
  compileMs(): number;
  pixelRatio(): number;
  importData(data: string | Uint8Array, options?: ImportOptions): ImportResult;
  lastImport(): ImportReport | null;
  /** The lesson panel's task and the completed lessons. */
  lessons: { task(): TaskSnapshot | null; completed(): string[] };
  /** Everything window.gimbalLab.reset() puts back (main.ts knows the parts). */
  reset(): Promise<void>;
  /** Resolves once the views, their words and the panels show the current state. */
  settled(options?: { wordsNow?: boolean }): Promise<void>;
  /** The concept check's state, or null while its chunk is loading. */
  check(): CheckSnapshot | null;
}

export function installTestApi({
  store, commands, ready, framesRendered, frameCpuMs, viewCosts, compileMs, pixelRatio, importData, lastImport, lessons, reset, settled, check,
}: TestApiDeps): GimbalLabApi {
  const api: GimbalLabApi = {
    ready,
    getState() {
      const { scene, time, playing, session } = store.get();
      const gimbal = gimbalAt(scene, time);
      return {
        order: scene.order,
        frame: scene.frame,
        compare: [scene.compare[0], scene.compare[1]],
        time,
        playing,
        keyframes: scene.keyframes.map((k) => ({ time: k.time, q: plain(k.q), euler: [k.euler[0], k.euler[1], k.euler[2]] })),
        gimbal: { angles: [gimbal.angles[0], gimbal.angles[1], gimbal.angles[2]], locked: gimbal.locked },
        lesson: session.lesson,
        seed: session.linkSeed,
        task: lessons.task(),
        progress: lessons.completed(),
        check: check(),
      };
    },
    setScene(input) {
      commands.setScene(input);
    },
    seek(time) {
      commands.seek(time);
    },
    play() {
      commands.play();
    },
    pause() {
      commands.pause();
    },
    sample(time) {
      if (typeof time !== 'number') throw new TypeError(`time must be a number, got ${typeof time}`);
      if (!Number.isFinite(time)) throw new RangeError(`time must be finite, got ${time}`);
      const all = sampleAll(store.get().scene, time);
      return { euler: plain(all.euler), slerp: plain(all.slerp), nlerp: plain(all.nlerp), squad: plain(all.squad) };
    },
    importText(text, options) {
      if (typeof text !== 'string') throw new TypeError(`importText expects text, got ${typeof text}; use importBytes for bytes`);
      return importData(text, options);
    },
    importBytes(bytes, options) {
      if (Array.isArray(bytes)) return importData(Uint8Array.from(bytes), options);
      if (bytes instanceof ArrayBuffer) return importData(new Uint8Array(bytes), options);
      if (bytes instanceof Uint8Array) return importData(bytes, options);
      throw new TypeError(`importBytes expects a Uint8Array, an ArrayBuffer or an array of byte values, got ${typeof bytes}`);
    },
    lastImport() {
      const report = lastImport();
      return report === null ? null : JSON.parse(JSON.stringify(report));
    },
    reset,
    settled,
    stats() {
      return { framesRendered: framesRendered(), frameCpuMs: frameCpuMs(), views: viewCosts(), compileMs: compileMs(), pixelRatio: pixelRatio() };
    },
  };
  window.gimbalLab = api;
  return api;
}
