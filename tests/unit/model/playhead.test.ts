// Derived state at the playhead is worked out once per change: every consumer of one change gets
// the same values, a new time or scene starts afresh, and nobody can change what others read.
import { describe, expect, it } from 'vitest';
import { rigState } from '../../../src/model/rigState';
import { gimbalAt, orientationAt, orientationAtPlayhead } from '../../../src/model/sampling';
import { sceneOf } from '../scenes';

const scene = sceneOf([
  [0, [0, 0, 0]],
  [2, [40, 80, 30]],
]);

describe('the playhead sample', () => {
  it('gives every consumer of one change the same objects, and the values orientationAt gives', () => {
    expect(gimbalAt(scene, 1)).toBe(gimbalAt(scene, 1));
    expect(rigState(scene, 1)).toBe(rigState(scene, 1));
    expect(orientationAtPlayhead(scene, 'slerp', 1)).toBe(orientationAtPlayhead(scene, 'slerp', 1));
    expect(orientationAtPlayhead(scene, 'euler', 1)).toEqual(orientationAt(scene, 'euler', 1));
  });

  it('starts afresh for a new time or a new scene', () => {
    const at1 = gimbalAt(scene, 1);
    const at15 = gimbalAt(scene, 1.5);
    expect(at15).not.toBe(at1);
    expect(at15.angles[1]).not.toBeCloseTo(at1.angles[1], 6);
    const other = sceneOf([[0, [0, 0, 0]], [2, [40, 80, 30]]], { order: 'ZYX' });
    expect(rigState(other, 1.5)).not.toBe(rigState(scene, 1.5));
    expect(rigState(other, 1.5).order).toBe('ZYX');
  });

  it('is frozen: a consumer cannot change what the others read', () => {
    const gimbal = gimbalAt(scene, 0.5);
    expect(Object.isFrozen(gimbal)).toBe(true);
    expect(Object.isFrozen(gimbal.angles)).toBe(true);
  });
});
