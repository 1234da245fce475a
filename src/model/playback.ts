// Playback as a pure step: where the playhead goes after `dt` seconds of wall time, at the
// state's speed, wrapping at the end of the key range when looping, otherwise stopping on the
// last key. The animation-frame loop that calls it lives in src/app/clock.ts.
import { keyRange } from './scene';
import type { AppState } from './store';

/** Frames further apart than this (a background tab, a breakpoint) count as this long. */
export const MAX_STEP_S = 0.1;

/** The playhead and playing flag after `dtSeconds` of playing (dt is capped at MAX_STEP_S). */
export function advance(state: AppState, dtSeconds: number): { time: number; playing: boolean } {
  const dt = Math.min(MAX_STEP_S, Math.max(0, dtSeconds)) * state.speed;
  const { start, end } = keyRange(state.scene);
  const time = state.time + dt;
  if (time < end) return { time, playing: true };
  if (state.loop && end > start) return { time: start + ((time - start) % (end - start)), playing: true };
  return { time: end, playing: false };
}

/** Where pressing Play puts the playhead: on the last key it starts again from the first. */
export function playFrom(state: AppState): number {
  const { start, end } = keyRange(state.scene);
  return state.time >= end && end > start ? start : state.time;
}
