// Half turns: every written segment of every export (VRML97, X3D classic, X3D XML, glTF) is the
// one the lab draws, and none is so close to a half turn that rounding to single precision (what
// players store) could turn it the other way. Played here by a model of a player: values read in
// single precision, slerp the short way.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween, fromAxisAngle, multiply, negate, normalize, quat, vec3, type Method, type Quat } from '../../../src/math';
import { glTFValues } from '../../../src/exchange/gltfExport';
import { shortArcKeys, unambiguousTrack, MAX_PIECE_RAD } from '../../../src/exchange/shortArcKeys';
import { buildWorld, exportWorld, type WorldFormat } from '../../../src/exchange/worldExport';
import { orientationAt } from '../../../src/model/sampling';
import { defaultScene, keyFromEuler, keyFromQuat, type Scene } from '../../../src/model/scene';

const FORMATS: WorldFormat[] = ['vrml97', 'x3d-classic', 'x3d-xml'];
/** SLERP keys played from single-precision values match the lab to this (rad). */
const KEYS_TOLERANCE_RAD = 1e-5;
/** Baked bodies are promised within 0.1°. */
const BAKED_TOLERANCE_RAD = (0.1 * Math.PI) / 180;
/** Every written segment's |a·b| in single precision stays above this: cos(MAX_PIECE_RAD) less rounding. */
const MIN_ABS_DOT = Math.cos(MAX_PIECE_RAD) - 1e-6;

const f = Math.fround;

/** The issue's scene: identity, 180° about z, 90° about z stored as −q, then a half turn about key 2's body x. */
function halfTurnScene(): Scene {
  const base = defaultScene();
  const z180 = fromAxisAngle(vec3(0, 0, 1), Math.PI);
  const z90 = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
  const qs: Quat[] = [quat(1, 0, 0, 0), z180, negate(z90), multiply(z180, fromAxisAngle(vec3(1, 0, 0), Math.PI))];
  const keyframes = qs.map((q, i) => keyFromQuat(i, q, base.order, base.frame));
  return Object.freeze({ ...base, keyframes: Object.freeze(keyframes) });
}

/** Euler keys 0 0 0 → 0 0 180: the baked body's samples 0 0 1 0 → 0 0 1 π, a·b = +6e-17 in double, −4.4e-8 in single. */
function bakedHalfTurnScene(): Scene {
  const base = defaultScene();
  const keyframes = [keyFromEuler(0, [0, 0, 0], base.order, base.frame), keyFromEuler(2, [0, 0, 180], base.order, base.frame)];
  return Object.freeze({ ...base, keyframes: Object.freeze(keyframes) });
}

interface Written { readonly name: string; readonly fractions: number[]; readonly values: Quat[] }

/** A VRML rotation "x y z θ" as a player holding single-precision floats reads it. */
function playerRotation(text: string): Quat {
  const [x, y, z, angle] = text.trim().split(/\s+/).map((s) => f(Number(s)));
  const n = Math.hypot(x!, y!, z!);
  const s = f(Math.sin(angle! / 2) / n);
  return quat(f(Math.cos(angle! / 2)), f(x! * s), f(y! * s), f(z! * s));
}

/** Every OrientationInterpolator of an exported world, read from its text. */
function writtenInterpolators(text: string, format: WorldFormat): Written[] {
  const pattern = format === 'x3d-xml'
    ? /<OrientationInterpolator DEF='(\w+)'\n {2}key='([^']*)'\n {2}keyValue='([^']*)'/g
    : /DEF (\w+) OrientationInterpolator \{\n {2}key \[ ([^\]]*) \]\n {2}keyValue \[\n([\s\S]*?)\n {2}\]/g;
  return [...text.matchAll(pattern)].map((m) => ({
    name: m[1]!,
    fractions: m[2]!.split(/[\s,]+/).filter(Boolean).map(Number),
    values: m[3]!.split(',').map(playerRotation),
  }));
}

/** The 4D dot product as a single-precision player computes it. */
function dotF(a: Quat, b: Quat): number {
  return f(f(f(f(a.w * b.w) + f(a.x * b.x)) + f(a.y * b.y)) + f(a.z * b.z));
}

/** Slerp the short way, as VRML/X3D/glTF players do. */
function playerSlerp(a: Quat, b: Quat, u: number): Quat {
  let d = dotF(a, b);
  let bb = b;
  if (d < 0) {
    d = -d;
    bb = negate(b);
  }
  const th = Math.acos(Math.min(1, d));
  if (th < 1e-9) return a;
  const ka = Math.sin((1 - u) * th) / Math.sin(th);
  const kb = Math.sin(u * th) / Math.sin(th);
  return normalize(quat(ka * a.w + kb * bb.w, ka * a.x + kb * bb.x, ka * a.y + kb * bb.y, ka * a.z + kb * bb.z));
}

/** Worst angle between the player's playback of (times, values) and the lab's method, at 400 points per second. */
function worstAgainstLab(scene: Scene, method: Method, times: readonly number[], values: readonly Quat[]): number {
  let worst = 0;
  const t0 = times[0]!, t1 = times[times.length - 1]!;
  const n = Math.ceil((t1 - t0) * 400);
  for (let k = 0; k <= n; k++) {
    const t = t0 + ((t1 - t0) * k) / n;
    let i = 1;
    while (i < times.length - 1 && times[i]! < t) i++;
    const u = Math.min(1, Math.max(0, (t - times[i - 1]!) / (times[i]! - times[i - 1]!)));
    worst = Math.max(worst, angleBetween(playerSlerp(values[i - 1]!, values[i]!, u), orientationAt(scene, method, t)));
  }
  return worst;
}

/** No segment whose direction rounding could change: |a·b| clear of 0 in double and in single precision, same sign. */
function expectUnambiguous(values: readonly Quat[]): void {
  values.forEach((b, i) => {
    const a = values[i - 1];
    if (!a) return;
    const single = dotF(a, b);
    const double = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    expect(Math.abs(single)).toBeGreaterThan(MIN_ABS_DOT);
    expect(Math.sign(single)).toBe(Math.sign(double));
  });
}

const METHOD_OF: Record<string, Method> = { OI: 'slerp', EULER_OI: 'euler', NLERP_OI: 'nlerp', SQUAD_OI: 'squad' };

describe('shortArcKeys: the sampler’s own key sequence', () => {
  it("the issue's scene: the 2–3 s segment (a·b = 0 from the flipped key) is split along the lab's way", () => {
    const scene = halfTurnScene();
    const { keys, addedForHalfTurns, addedForDirect } = shortArcKeys(scene.keyframes, 'shortest');
    expect(addedForDirect).toBe(0);
    // 0–1 s and 2–3 s are half turns (π/2 on S³): a key in the middle of each; 1–2 s (π/4) is left alone.
    expect(addedForHalfTurns).toBe(2);
    // The keys keep their stored signs (an import gives them back as they were).
    for (const key of scene.keyframes) expect(keys).toContainEqual(key);
    const worst = worstAgainstLab(scene, 'slerp', keys.map((k) => k.time), keys.map((k) => k.q));
    expect(worst).toBeLessThan(KEYS_TOLERANCE_RAD);
    // At 2.5 s the lab turns 90° on from the flipped key 3; the old export was π off there.
    const middle = keys.find((k) => Math.abs(k.time - 2.5) < 1e-12);
    expect(angleBetween(middle!.q, orientationAt(scene, 'slerp', 2.5))).toBeLessThan(1e-12);
  });

  it("'direct' keeps the stored signs and their long way round", () => {
    const scene = { ...halfTurnScene(), slerpPath: 'direct' as const };
    const { keys, addedForDirect } = shortArcKeys(scene.keyframes, 'direct');
    expect(addedForDirect).toBeGreaterThan(0);
    expect(worstAgainstLab(scene, 'slerp', keys.map((k) => k.time), keys.map((k) => k.q))).toBeLessThan(KEYS_TOLERANCE_RAD);
    expectUnambiguous(keys.map((k) => k.q));
  });

  it('leaves a jump (two keys at one time) unsplit', () => {
    const z180 = fromAxisAngle(vec3(0, 0, 1), Math.PI);
    const { keys } = shortArcKeys([{ time: 0, q: quat(1, 0, 0, 0) }, { time: 0, q: z180 }], 'shortest');
    expect(keys).toHaveLength(2);
  });

  it('unambiguousTrack splits 0 0 1 0 → 0 0 1 π and keeps shorter segments', () => {
    const z180 = fromAxisAngle(vec3(0, 0, 1), Math.PI);
    const split = unambiguousTrack([0, 2], [quat(1, 0, 0, 0), z180]);
    expect(split.added).toBe(1);
    expect(split.times).toEqual([0, 1, 2]);
    expect(angleBetween(split.values[1]!, fromAxisAngle(vec3(0, 0, 1), Math.PI / 2))).toBeLessThan(1e-12);
    const z90 = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
    expect(unambiguousTrack([0, 1], [quat(1, 0, 0, 0), z90]).added).toBe(0);
  });
});

describe('exports: every written segment is the lab’s, whatever the rounding', () => {
  const scenes: [string, () => Scene][] = [
    ["the issue's half-turn scene", halfTurnScene],
    ['the baked 0 0 1 0 → 0 0 1 π case', bakedHalfTurnScene],
    ['the default scene', defaultScene],
  ];
  for (const [name, make] of scenes) {
    it.each(FORMATS)(`%s, ${name}: SLERP and the Euler body play as the lab in single precision`, (format) => {
      const scene = make();
      const { text, world } = exportWorld(scene, format);
      const written = writtenInterpolators(text, format);
      expect(written.map((w) => w.name).sort()).toEqual(['EULER_OI', 'OI']);
      for (const track of written) {
        const method = METHOD_OF[track.name]!;
        expectUnambiguous(track.values);
        const times = track.fractions.map((u) => world.start + u * world.span);
        const worst = worstAgainstLab(scene, method, times, track.values);
        expect(worst, track.name).toBeLessThan(method === 'slerp' ? KEYS_TOLERANCE_RAD : BAKED_TOLERANCE_RAD);
      }
    });

    it(`glTF, ${name}: the sampler values (x y z w as float32) play as the lab`, () => {
      const scene = make();
      const world = buildWorld(scene);
      for (const body of world.bodies) {
        const floats = Float32Array.from(glTFValues(body.values));
        const values = Array.from({ length: floats.length / 4 }, (_, i) => quat(floats[4 * i + 3]!, floats[4 * i]!, floats[4 * i + 1]!, floats[4 * i + 2]!));
        expectUnambiguous(values);
        const worst = worstAgainstLab(scene, body.method, body.times.map((t) => f(t - world.start) + world.start), values);
        expect(worst, body.method).toBeLessThan(body.method === 'slerp' ? KEYS_TOLERANCE_RAD : BAKED_TOLERANCE_RAD);
      }
    });
  }

  it('the baked case says keys were added to the baked body', () => {
    const { summary, world } = exportWorld(bakedHalfTurnScene(), 'vrml97');
    expect(summary).toMatch(/added to the baked bodies in turns of nearly 180°/);
    expect(world.bodies.find((b) => b.method === 'euler')!.times).toContain(1);
  });

  it('random scenes with half turns, NLERP and SQUAD too: no written segment is ambiguous', () => {
    const axis = fc.constantFrom(vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(0.6, 0, 0.8));
    const turn = fc.tuple(axis, fc.constantFrom(Math.PI, -Math.PI, Math.PI / 2, 2 * Math.PI, 3 * Math.PI / 2)).map(([n, a]) => fromAxisAngle(n, a));
    fc.assert(
      fc.property(fc.array(turn, { minLength: 2, maxLength: 5 }), fc.constantFrom('shortest' as const, 'direct' as const), (turns, path) => {
        const base = defaultScene();
        let q = quat(1, 0, 0, 0);
        const keyframes = turns.map((t, i) => {
          q = i === 0 ? t : multiply(q, t);
          return keyFromQuat(i, q, base.order, base.frame);
        });
        const scene: Scene = Object.freeze({ ...base, keyframes: Object.freeze(keyframes), slerpPath: path, compare: Object.freeze(['nlerp', 'squad'] as const) });
        const { world } = exportWorld(scene, 'vrml97');
        for (const body of world.bodies) {
          expectUnambiguous(body.values.map((v) => quat(f(v.w), f(v.x), f(v.y), f(v.z))));
          const worst = worstAgainstLab(scene, body.method, body.times, body.values);
          expect(worst, body.method).toBeLessThan(body.method === 'slerp' ? KEYS_TOLERANCE_RAD : BAKED_TOLERANCE_RAD);
        }
      }),
      { numRuns: 20 },
    );
  });
});
