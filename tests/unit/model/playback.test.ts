import { describe, expect, it } from 'vitest';
import { advance, MAX_STEP_S, playFrom } from '../../../src/model/playback';
import { initialState, type AppState } from '../../../src/model/store';
import { sceneOf } from '../scenes';

const scene = sceneOf([[1, [0, 0, 0]], [3, [90, 0, 0]]]);
const at = (time: number, patch: Partial<AppState> = {}): AppState => ({ ...initialState(scene), time, playing: true, ...patch });

describe('playback', () => {
  it('moves the playhead by the elapsed time times the speed', () => {
    expect(advance(at(1.5), 0.05)).toEqual({ time: 1.55, playing: true });
    expect(advance(at(1.5, { speed: 2 }), 0.05).time).toBeCloseTo(1.6, 12);
  });

  it('counts a long pause between frames as one short step', () => {
    expect(advance(at(1.5), 10).time).toBeCloseTo(1.5 + MAX_STEP_S, 12);
    expect(advance(at(1.5), -1).time).toBe(1.5);
  });

  it('wraps at the end of the key range when looping, and stops on the last key otherwise', () => {
    const looped = advance(at(2.98, { loop: true }), 0.05);
    expect(looped.playing).toBe(true);
    expect(looped.time).toBeCloseTo(1.03, 12);
    expect(advance(at(2.98, { loop: false }), 0.05)).toEqual({ time: 3, playing: false });
  });

  it('starts again from the first key when Play is pressed on the last', () => {
    expect(playFrom(at(3))).toBe(1);
    expect(playFrom(at(2))).toBe(2);
  });
});
