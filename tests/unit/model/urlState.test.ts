import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { EULER_ORDERS, normalize, quat, type Method } from '../../../src/math';
import { defaultScene, METHODS, type Scene } from '../../../src/model/scene';
import { applySceneInput, type SceneInput } from '../../../src/model/sceneInput';
import { decodeHash, encodeScene, MAX_HASH_LENGTH, sceneFromHash } from '../../../src/model/urlState';

const degrees = fc.double({ min: -720, max: 720, noNaN: true });
const unit = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => {
    const q = normalize(quat(w, x, y, z));
    return { w: q.w, x: q.x, y: q.y, z: q.z };
  });

/** Random valid scenes, built through the same validation the app uses. */
const sceneArb = fc
  .record({
    order: fc.constantFrom(...EULER_ORDERS),
    frame: fc.constantFrom('intrinsic' as const, 'extrinsic' as const),
    compare: fc.tuple(fc.constantFrom(...METHODS), fc.constantFrom(...METHODS)),
    slerpPath: fc.constantFrom('shortest' as const, 'direct' as const),
    lesson: fc.stringMatching(/^[a-z0-9-]{0,40}$/),
    start: fc.double({ min: -1000, max: 1000, noNaN: true }),
    keys: fc.array(
      fc.record({ gap: fc.double({ min: 1e-3, max: 50, noNaN: true }), euler: fc.option(fc.tuple(degrees, degrees, degrees)), q: unit }),
      { minLength: 2, maxLength: 32 },
    ),
    time: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
  })
  .map(({ order, frame, compare, slerpPath, lesson, start, keys, time }) => {
    let t = start;
    const input: SceneInput = {
      order,
      frame,
      compare: compare as [Method, Method],
      slerpPath,
      lesson,
      time,
      keyframes: keys.map((k, i) => {
        if (i > 0) t += k.gap;
        return k.euler ? { time: t, euler: [...k.euler] as [number, number, number] } : { time: t, q: k.q };
      }),
    };
    return applySceneInput(input, defaultScene(), 0);
  });

function expectSameScene(actual: Scene, expected: Scene): void {
  const { keyframes: a, ...restA } = actual;
  const { keyframes: b, ...restB } = expected;
  expect(restA).toEqual(restB);
  expect(a).toHaveLength(b.length);
  a.forEach((k, i) => {
    const e = b[i]!;
    expect(k.time).toBe(e.time + 0);
    expect(k.euler.map((v) => v + 0)).toEqual(e.euler.map((v) => v + 0));
    // Same signed quaternion: re-normalising a unit quaternion may move the last bit.
    for (const c of ['w', 'x', 'y', 'z'] as const) expect(Math.abs(k.q[c] - e.q[c])).toBeLessThan(1e-15);
  });
}

describe('encodeScene', () => {
  it('writes a short readable hash for the default scene', () => {
    const hash = encodeScene(defaultScene(), 1.5);
    expect(hash).toMatch(/^v=1&order=XYZ&frame=intrinsic&compare=euler,slerp&path=shortest&time=1.5&lesson=&seed=0&keys=0:0,0,0:1,0,0,0;2:90,60,0:/);
    expect(hash).not.toMatch(/[^A-Za-z0-9=&,.:;+-]/);
  });
});

describe('sceneFromHash', () => {
  it('restores a random scene exactly: keys with their Euler angles and signed quaternions, order, frame, methods, path, time, lesson', () => {
    fc.assert(
      fc.property(sceneArb, ({ scene, time }) => {
        const hash = encodeScene(scene, time);
        expect(hash.length).toBeLessThan(MAX_HASH_LENGTH);
        const restored = sceneFromHash(`#${hash}`);
        if (!restored.ok) throw new Error(restored.error);
        expectSameScene(restored.scene, scene);
        expect(restored.time).toBe(time + 0);
      }),
      { numRuns: 300 },
    );
  });

  it('keeps −q apart from q (the sign matters to direct SLERP)', () => {
    const { scene } = applySceneInput({ slerpPath: 'direct', keyframes: [{ time: 0, q: { w: 1, x: 0, y: 0, z: 0 } }, { time: 1, q: { w: -0.6, x: 0, y: 0.8, z: 0 } }] }, defaultScene(), 0);
    const restored = sceneFromHash(encodeScene(scene, 0));
    if (!restored.ok) throw new Error(restored.error);
    expect(restored.scene.keyframes[1]!.q.w).toBeCloseTo(-0.6, 15);
    expect(restored.scene.slerpPath).toBe('direct');
  });

  const bad: [string, string, RegExp][] = [
    ['a foreign anchor', '#section-2', /unknown field/],
    ['another version', '#v=2&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0', /not a version 1/],
    ['a repeated field', '#v=1&v=1', /appears twice/],
    ['no keys', '#v=1&order=XYZ', /no keyframes/],
    ['a key with two parts', '#v=1&keys=0:0,0,0;1:0,0,0', /keyframe 1 needs time:euler:quaternion/],
    ['a non-number', '#v=1&keys=0:0,0,x:1,0,0,0;1:0,0,0:1,0,0,0', /keyframe 1 Euler angles\[2\] is not a number/],
    ['Infinity', '#v=1&time=Infinity&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0', /time is not a number/],
    ['an unknown order', '#v=1&order=ABC&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0', /unknown Euler order/],
    ['a hostile lesson id', '#v=1&lesson=<img src=x onerror=alert(1)>&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0', /lesson must be a lesson id/],
    ['keys out of order', '#v=1&keys=1:0,0,0:1,0,0,0;0:0,0,0:1,0,0,0', /must increase/],
    ['broken escapes', '#v=1&keys=%E0%A4%A', /broken %-escapes/],
    ['a zero quaternion', '#v=1&keys=0:0,0,0:0,0,0,0;1:0,0,0:1,0,0,0', /zero quaternion/],
  ];
  it.each(bad)('says what is wrong with %s, without throwing', (_what, hash, message) => {
    const result = sceneFromHash(hash);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error).toMatch(message);
  });

  it('refuses an absurdly long hash before reading it', () => {
    expect(sceneFromHash(`#v=1&keys=${'0'.repeat(MAX_HASH_LENGTH)}`)).toMatchObject({ ok: false });
  });

  it('never throws on arbitrary text', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 300 }), (text) => {
        expect(typeof sceneFromHash(text).ok).toBe('boolean');
        expect(typeof decodeHash(`#${text}`).ok).toBe('boolean');
      }),
      { numRuns: 1000 },
    );
  });

  it('never throws on damaged real links (characters replaced, cut short)', () => {
    const good = encodeScene(defaultScene(), 1);
    fc.assert(
      fc.property(fc.nat(good.length - 1), fc.nat(good.length), fc.string({ minLength: 1, maxLength: 3 }), (at, cut, junk) => {
        const damaged = (good.slice(0, at) + junk + good.slice(at + 1)).slice(0, cut);
        expect(typeof sceneFromHash(damaged).ok).toBe('boolean');
      }),
      { numRuns: 1000 },
    );
  });
});

describe('hand-edited links', () => {
  const key2 = '2:30,0,0:0.7071067811865476,0,0,0.7071067811865475';

  it('open a key whose Euler angles were edited away from its quaternion with the angles as written, and say so', () => {
    const result = sceneFromHash(`#v=1&keys=0:0,0,0:1,0,0,0;${key2}`);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.scene.keyframes[1]!.euler).toEqual([30, 0, 0]);
    expect(result.scene.keyframes[1]!.q.x).toBeCloseTo(Math.sin(Math.PI / 12), 12);
    expect(result.warnings).toEqual([expect.stringMatching(/key 2's Euler angles and quaternion describe different turns/)]);
  });

});
