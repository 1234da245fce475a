// window.gimbalLab: the typed bridge automated UI tests drive (DESIGN.md, "The in-page test
// API"). It goes through the same commands as the UI and reads the same sampling code the
// views draw, so what a test sees is what a student sees.
import type { EulerFrame, EulerOrder, Method, Quat } from './math';
import type { TaskSnapshot } from './lessons/types';
import type { Commands } from './model/commands';
import { gimbalAt, sampleAll } from './model/sampling';
import type { SceneInput } from './model/sceneInput';
import type { Store } from './model/store';

export type PlainQuat = { w: number; x: number; y: number; z: number };
export type ImportResult = { ok: true } | { ok: false; error: string; line: number };

export interface GimbalLabApi {
  ready: Promise<void>;
  getState(): {
    order: EulerOrder; frame: EulerFrame; compare: [Method, Method]; time: number; playing: boolean;
    keyframes: { time: number; q: PlainQuat; euler: [number, number, number] }[];
    gimbal: { angles: [number, number, number]; locked: boolean };
    lesson: string;
    /** The lessons' question seed (setScene({ seed }) repeats the same questions). */
    seed: number;
    /** The open lesson's task, or null when no lesson is open. */
    task: TaskSnapshot | null;
    /** Ids of the lessons whose task is done. */
    progress: string[];
  };
  setScene(scene: SceneInput): void;
  seek(time: number): void;
  play(): void;
  pause(): void;
  sample(time: number): Record<Method, PlainQuat>;
  importText(text: string): ImportResult;
  stats(): { framesRendered: number; frameCpuMs: number[] };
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
  importText(text: string): ImportResult;
  /** The lesson panel's task and the completed lessons. */
  lessons: { task(): TaskSnapshot | null; completed(): string[] };
}

export function installTestApi({ store, commands, ready, framesRendered, frameCpuMs, importText, lessons }: TestApiDeps): GimbalLabApi {
  const api: GimbalLabApi = {
    ready,
    getState() {
      const { scene, time, playing } = store.get();
      const gimbal = gimbalAt(scene, time);
      return {
        order: scene.order,
        frame: scene.frame,
        compare: [scene.compare[0], scene.compare[1]],
        time,
        playing,
        keyframes: scene.keyframes.map((k) => ({ time: k.time, q: plain(k.q), euler: [k.euler[0], k.euler[1], k.euler[2]] })),
        gimbal: { angles: [gimbal.angles[0], gimbal.angles[1], gimbal.angles[2]], locked: gimbal.locked },
        lesson: scene.lesson,
        seed: scene.seed,
        task: lessons.task(),
        progress: lessons.completed(),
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
    importText(text) {
      return importText(text);
    },
    stats() {
      return { framesRendered: framesRendered(), frameCpuMs: frameCpuMs() };
    },
  };
  window.gimbalLab = api;
  return api;
}
