// The lecture's statements as the lessons state them, and its slips, checked numerically
// against src/math: every formula a lesson writes is one of these.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  angleBetween, conjugate, dot, EULER_ORDERS, fromAxisAngle, interpolateEuler, fromEuler, fromMatrix, interpolate, inverse, isProperEuler,
  lockedCombination, multiply, negate, pow, quat, rotate, slerp, toAxisAngle, toEuler, toMatrix, vec3,
  type EulerFrame, type EulerOrder, type Mat3, type Vec3,
} from '../../../src/math';
import { axisMatrix, lectureRowMatrix, matMul, reversed, transpose } from '../../../src/lessons/eulerOrder';
import { combinationValue, lockRule } from '../../../src/lessons/gimbalLock';
import { KEY2_ZYX_GAP } from '../../../src/lessons/lockEverywhere';
import { lockAxes } from '../../../src/lessons/doc/expr';
import { rodrigues } from '../../../src/lessons/axisAngle';
import { lectureSandwich, sandwich } from '../../../src/lessons/quaternionRotation';
import { followedQuaternion } from '../../../src/lessons/doubleCover';
import { lectureFromMatrix, wFirstFromMatrix } from '../../../src/lessons/quaternionMatrix';
import { antipodeImage, stereographic, stereographicRadius } from '../../../src/lessons/sphere';
import { lectureQuadratic, slerpWeights } from '../../../src/lessons/slerpVsEuler';
import { nlerpLead, nlerpTurned } from '../../../src/lessons/nlerp';
import { accelerationJump, velocityJump } from '../../../src/lessons/severalKeys';
import { bounceY, cycleFraction } from '../../../src/lessons/tweening';
import { compose } from '../../../src/lessons/composition';
import { lessonById } from '../../../src/lessons/catalogue';
const severalKeys = lessonById('several-keys')!;
import { defaultScene } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';

const DEG = Math.PI / 180;
const TOL = 1e-12;

const unitVec = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => {
    const n = Math.hypot(x, y, z);
    return vec3(x / n, y / n, z / n);
  });
const vector = fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })).map(([x, y, z]) => vec3(x, y, z));
const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
const component = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 1000);
const unitQuat = fc
  .tuple(component, component, component, component)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 0.2)
  .map(([w, x, y, z]) => {
    const n = Math.hypot(w, x, y, z);
    return quat(w / n, x / n, y / n, z / n);
  });

const near = (a: Vec3, b: Vec3, tol = TOL * 10) => Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= tol;
const matNear = (a: Mat3, b: Mat3, tol = 1e-12) => a.every((v, i) => Math.abs(v - b[i]!) <= tol);
const negAxis = (n: Vec3) => vec3(-n.x, -n.y, -n.z);

describe('lesson 1: keys are fractions of a TimeSensor cycle', () => {
  it('plays the lecture\'s ball as keyValue [0 0 .5, 0 2 .5, 0 0 .5]: y 0 → 2 → 0, linear between the keys', () => {
    expect([0, 0.25, 0.5, 0.75, 1].map(bounceY)).toEqual([0, 1, 2, 1, 0]);
  });
  it('takes the fraction of the current cycle: t = 5.3 s of a 4 s loop is fraction 0.325', () => {
    expect(cycleFraction(5.3, 4)).toBeCloseTo(0.325, 12);
  });
  it('reads the OrientationInterpolator\'s keyValue 0 −1 0 1.570796 as an axis and an angle, whose quaternion is (0.707, 0, −0.707, 0)', () => {
    const q = fromAxisAngle(vec3(0, -1, 0), 1.570796);
    expect(q.w).toBeCloseTo(Math.SQRT1_2, 6);
    expect(q.y).toBeCloseTo(-Math.SQRT1_2, 6);
    expect([q.x, q.z]).toEqual([0, 0]);
  });
});

describe('lesson 2: the lecture\'s row-vector matrices, transposed', () => {
  it('slide 13\'s Rx(α), Ry(β), Rz(γ) are the transposes of the column-vector matrices, which are the lab\'s turns', () => {
    fc.assert(fc.property(angle, (a) => {
      for (const [axis, v] of [['X', vec3(1, 0, 0)], ['Y', vec3(0, 1, 0)], ['Z', vec3(0, 0, 1)]] as const) {
        expect(matNear(axisMatrix(axis, a), toMatrix(fromAxisAngle(v, a)))).toBe(true);
        expect(matNear(lectureRowMatrix(axis, a), transpose(axisMatrix(axis, a)))).toBe(true);
      }
    }));
  });
  it('slide 13 prints Rx(α) with +sin α above the diagonal (row 2, column 3)', () => {
    expect(lectureRowMatrix('X', 0.3)[5]).toBeCloseTo(Math.sin(0.3), 15);
  });
  it('slide 14\'s Rz·Ry·Rx for row vectors is (Rx·Ry·Rz)ᵀ: intrinsic XYZ with (a, b, c) = (α, β, γ), entry by entry as printed', () => {
    fc.assert(fc.property(angle, angle, angle, (al, be, ga) => {
      const slide = matMul(matMul(lectureRowMatrix('Z', ga), lectureRowMatrix('Y', be)), lectureRowMatrix('X', al));
      const M = toMatrix(fromEuler([al, be, ga], 'XYZ', 'intrinsic'));
      expect(matNear(slide, transpose(M), 1e-12)).toBe(true);
      const [ca, sa, cb, sb, cg, sg] = [Math.cos(al), Math.sin(al), Math.cos(be), Math.sin(be), Math.cos(ga), Math.sin(ga)];
      const printed: Mat3 = [
        cg * cb, sg * ca + cg * sb * sa, sg * sa - cg * sb * ca,
        -sg * cb, cg * ca - sg * sb * sa, cg * sa + sg * sb * ca,
        sb, -cb * sa, cb * ca,
      ];
      expect(matNear(slide, printed, 1e-12)).toBe(true);
    }));
  });
  it('intrinsic ABC with (a, b, c) is extrinsic CBA with (c, b, a), for every order', () => {
    fc.assert(fc.property(fc.constantFrom(...EULER_ORDERS), angle, angle, angle, (order, a, b, c) => {
      expect(angleBetween(fromEuler([a, b, c], order, 'intrinsic'), fromEuler([c, b, a], reversed(order), 'extrinsic'))).toBeLessThan(1e-9);
    }));
  });
  it('the inverse of intrinsic ABC (a, b, c) is intrinsic CBA (−c, −b, −a) and extrinsic ABC (−a, −b, −c)', () => {
    fc.assert(fc.property(fc.constantFrom(...EULER_ORDERS), angle, angle, angle, (order, a, b, c) => {
      const inv = inverse(fromEuler([a, b, c], order, 'intrinsic'));
      expect(angleBetween(inv, fromEuler([-c, -b, -a], reversed(order), 'intrinsic'))).toBeLessThan(1e-9);
      expect(angleBetween(inv, fromEuler([-a, -b, -c], order, 'extrinsic'))).toBeLessThan(1e-9);
    }));
  });
});

describe('lesson 3: which combination survives the lock', () => {
  it('slide 14 at β = π/2: the matrix depends on α + γ only, and is the column form the lesson prints', () => {
    fc.assert(fc.property(angle, angle, fc.double({ min: -1, max: 1, noNaN: true }), (a, c, d) => {
      const M = toMatrix(fromEuler([a, Math.PI / 2, c], 'XYZ'));
      expect(matNear(M, toMatrix(fromEuler([a + d, Math.PI / 2, c - d], 'XYZ')), 1e-12)).toBe(true);
      const t = a + c;
      expect(matNear(M, [0, 0, 1, Math.sin(t), Math.cos(t), 0, -Math.cos(t), Math.sin(t), 0], 1e-12)).toBe(true);
    }));
  });
  const cases = EULER_ORDERS.flatMap((order) =>
    (['intrinsic', 'extrinsic'] as const).flatMap((frame) => (isProperEuler(order) ? [0, 180] : [90, -90]).map((b) => [order, frame, b] as const)),
  );
  it.each(cases)('%s %s at b = %d°: the rule the lesson states is what the math reports, and shifting a against c keeps the pose', (order, frame, b) => {
    const rule = lockRule(order, frame, b);
    expect(rule).toBe(lockedCombination(order, b * DEG, frame));
    const [a, c, d] = [0.4, -0.9, 0.3];
    const base = fromEuler([a, b * DEG, c], order, frame);
    // a + c survives when a + d, c − d is the same pose; a − c when a + d, c + d is.
    const shifted = fromEuler([a + d, b * DEG, rule === 'a+c' ? c - d : c + d], order, frame);
    expect(angleBetween(base, shifted)).toBeLessThan(1e-9);
    expect(combinationValue(rule, a + d, rule === 'a+c' ? c - d : c + d)).toBeCloseTo(combinationValue(rule, a, c), 12);
  });
  it('the lecture\'s quarter turn about −y ends in the XYZ lock at b = −90°', () => {
    const { angles, gimbalLock } = toEuler(fromAxisAngle(vec3(0, -1, 0), Math.PI / 2), 'XYZ');
    expect(gimbalLock).toBe(true);
    expect(angles[1]).toBeCloseTo(-Math.PI / 2, 9);
  });
});

describe('lesson 4: every order locks, where the rule says', () => {
  it.each(EULER_ORDERS.flatMap((o) => (['intrinsic', 'extrinsic'] as const).map((f) => [o, f] as const)))('%s %s locks exactly when its body axis lies along its world axis', (order: EulerOrder, frame: EulerFrame) => {
    const { body, world } = lockAxes(order, frame);
    const axis = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) };
    const b = isProperEuler(order) ? 0 : Math.PI / 2;
    for (const [a, c] of [[0.3, 1.1], [-2, 0.5], [1.4, -0.2]]) {
      const q = fromEuler([a!, b, c!], order, frame);
      const image = rotate(q, axis[body]);
      expect(Math.abs(image[world])).toBeCloseTo(1, 9);
      // Away from the lock the body axis leaves the world axis.
      const free = fromEuler([a!, b + 0.3, c!], order, frame);
      expect(Math.abs(rotate(free, axis[body])[world])).toBeLessThan(0.999);
    }
  });
});

describe('lesson 5: Euler\'s theorem and the Rodrigues formula', () => {
  it('Rodrigues (slide 17) is the lab\'s rotation', () => {
    fc.assert(fc.property(unitVec, angle, vector, (n, a, v) => {
      expect(near(rodrigues(n, a, v), rotate(fromAxisAngle(n, a), v), 1e-12)).toBe(true);
    }));
  });
});

describe('lesson 7: the lecture\'s q̄ v q', () => {
  it('q v q̄ is Rodrigues with +θ, the lab\'s rotation', () => {
    fc.assert(fc.property(unitVec, angle, vector, (n, a, v) => {
      expect(near(sandwich(fromAxisAngle(n, a), v), rodrigues(n, a, v), 1e-12)).toBe(true);
    }));
  });
  it('slide 21\'s q̄ v q, expanded honestly, is Rodrigues with −θ: the slide\'s last line (+ (n × v) sin θ) belongs to q v q̄', () => {
    fc.assert(fc.property(unitVec, angle, vector, (n, a, v) => {
      const q = fromAxisAngle(n, a);
      expect(near(lectureSandwich(q, v), rodrigues(n, -a, v), 1e-12)).toBe(true);
    }));
    const q = fromAxisAngle(vec3(0, 0, 1), Math.PI / 2);
    expect(near(lectureSandwich(q, vec3(1, 0, 0)), vec3(0, -1, 0))).toBe(true);
  });
  it('each side contributes half the angle for v⊥ only: q v⊥ is v⊥ turned by θ/2, while q v∥ is not a vector and q v∥ q̄ = v∥', () => {
    fc.assert(fc.property(unitVec, fc.double({ min: 0.1, max: 6, noNaN: true }), vector, (n, a, v) => {
      const q = fromAxisAngle(n, a);
      const along = n.x * v.x + n.y * v.y + n.z * v.z;
      const par = vec3(n.x * along, n.y * along, n.z * along);
      const perp = vec3(v.x - par.x, v.y - par.y, v.z - par.z);
      const left = multiply(q, quat(0, perp.x, perp.y, perp.z));
      expect(Math.abs(left.w)).toBeLessThan(1e-12);
      expect(near(vec3(left.x, left.y, left.z), rotate(fromAxisAngle(n, a / 2), perp), 1e-12)).toBe(true);
      const right = multiply(quat(0, perp.x, perp.y, perp.z), conjugate(q));
      expect(near(vec3(right.x, right.y, right.z), vec3(left.x, left.y, left.z), 1e-12)).toBe(true);
      const leftPar = multiply(q, quat(0, par.x, par.y, par.z));
      expect(leftPar.w).toBeCloseTo(-Math.abs(along) * Math.sign(along) * Math.sin(a / 2), 12);
      expect(near(sandwich(q, par), par, 1e-12)).toBe(true);
    }));
  });
  it('slide 23: a turn by −θ about −n is the same quaternion q, not −q; by θ − 360° about n it is −q', () => {
    fc.assert(fc.property(unitVec, angle, (n, a) => {
      const q = fromAxisAngle(n, a);
      const same = fromAxisAngle(negAxis(n), -a);
      expect(Math.hypot(q.w - same.w, q.x - same.x, q.y - same.y, q.z - same.z)).toBeLessThan(1e-12);
      const other = fromAxisAngle(n, a - 2 * Math.PI);
      expect(Math.hypot(q.w + other.w, q.x + other.x, q.y + other.y, q.z + other.z)).toBeLessThan(1e-12);
    }));
  });
});

describe('lesson 8: composition order', () => {
  it('with q v q̄, "q₁ then q₂" is q₂q₁; with the lecture\'s q̄ v q (slide 23) it is q₁q₂', () => {
    fc.assert(fc.property(unitQuat, unitQuat, vector, (q1, q2, v) => {
      expect(near(sandwich(q2, sandwich(q1, v)), sandwich(multiply(q2, q1), v), 1e-11)).toBe(true);
      expect(near(lectureSandwich(q2, lectureSandwich(q1, v)), lectureSandwich(multiply(q1, q2), v), 1e-11)).toBe(true);
    }));
  });
  it('a turn about the body\'s own axis composes on the right: q₁ q₂ q̄₁ · q₁ = q₁ q₂, as intrinsic Euler angles do', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (q1, q2) => {
      const aboutBody = multiply(multiply(multiply(q1, q2), conjugate(q1)), q1);
      expect(angleBetween(aboutBody, compose(q1, q2, 'body'))).toBeLessThan(1e-9);
    }));
    const [a, b, c] = [0.3, -0.7, 1.2];
    const turn = (axis: Vec3, t: number) => fromAxisAngle(axis, t);
    const X = vec3(1, 0, 0), Y = vec3(0, 1, 0), Z = vec3(0, 0, 1);
    expect(angleBetween(fromEuler([a, b, c], 'XYZ', 'intrinsic'), multiply(multiply(turn(X, a), turn(Y, b)), turn(Z, c)))).toBeLessThan(1e-12);
    expect(angleBetween(fromEuler([a, b, c], 'XYZ', 'extrinsic'), multiply(multiply(turn(Z, c), turn(Y, b)), turn(X, a)))).toBeLessThan(1e-12);
  });
});

describe('lesson 9: the double cover', () => {
  it('q and −q are one rotation', () => {
    fc.assert(fc.property(unitQuat, vector, (q, v) => {
      expect(near(rotate(q, v), rotate(negate(q), v), 1e-12)).toBe(true);
    }));
  });
  it('followed continuously, q is −1 after one full turn and +1 only after two', () => {
    expect(followedQuaternion(360).w).toBeCloseTo(-1, 12);
    expect(followedQuaternion(720).w).toBeCloseTo(1, 12);
    expect(followedQuaternion(540).s).toBeCloseTo(-1, 12);
  });
});

describe('lesson 10: quaternion ↔ matrix', () => {
  it('slide 25\'s matrix is the matrix of q v q̄ (column vectors)', () => {
    fc.assert(fc.property(unitQuat, vector, (q, v) => {
      const M = toMatrix(q);
      const Mv = vec3(M[0] * v.x + M[1] * v.y + M[2] * v.z, M[3] * v.x + M[4] * v.y + M[5] * v.z, M[6] * v.x + M[7] * v.y + M[8] * v.z);
      expect(near(Mv, sandwich(q, v), 1e-11)).toBe(true);
      const { w, x, y, z } = q;
      const printed: Mat3 = [
        1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y,
        2 * x * y + 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * w * x,
        2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, 1 - 2 * x * x - 2 * y * y,
      ];
      expect(matNear(M, printed, 1e-12)).toBe(true);
    }));
  });
  it('slide 26\'s x = (M₂₂ − M₃₃)/4w is a slip; (M₃₂ − M₂₃)/4w is right, and the way back picks w ≥ 0', () => {
    fc.assert(fc.property(unitQuat.filter((q) => Math.abs(q.w) > 0.2), (q) => {
      const m = toMatrix(q);
      const right = wFirstFromMatrix(m);
      const positive = q.w < 0 ? negate(q) : q;
      expect(Math.hypot(right.w - positive.w, right.x - positive.x, right.y - positive.y, right.z - positive.z)).toBeLessThan(1e-9);
      // The slip computes (M₂₂ − M₃₃)/4w = (y² − z²)/2w, which has nothing to do with x.
      expect(lectureFromMatrix(m).x).toBeCloseTo((positive.y ** 2 - positive.z ** 2) / (2 * positive.w), 9);
      expect(fromMatrix(m).w).toBeGreaterThanOrEqual(0);
    }));
    const example = lectureFromMatrix(toMatrix(quat(Math.SQRT1_2, Math.SQRT1_2, 0, 0)));
    expect(example.x).toBeCloseTo(0, 12);
  });
  it('slide 27\'s examples: −90° about z and 90° about x', () => {
    const h = Math.SQRT1_2;
    expect(matNear(toMatrix(quat(h, 0, 0, -h)), [0, 1, 0, -1, 0, 0, 0, 0, 1], 1e-15)).toBe(true);
    expect(matNear(toMatrix(quat(h, h, 0, 0)), [1, 0, 0, 0, 0, -1, 0, 1, 0], 1e-15)).toBe(true);
  });
  it('half turns (slide 28) are ±i, ±j, ±k: both signs give one matrix, w = 0, and the way back makes the largest component positive', () => {
    const units = [quat(0, 1, 0, 0), quat(0, 0, 1, 0), quat(0, 0, 0, 1)];
    const axes = [vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)];
    units.forEach((u, i) => {
      expect(angleBetween(u, fromAxisAngle(axes[i]!, Math.PI))).toBeLessThan(1e-12);
      expect(matNear(toMatrix(u), toMatrix(negate(u)), 0)).toBe(true);
      const m = toMatrix(u);
      expect(m[0] + m[4] + m[8]).toBeCloseTo(-1, 15);
      expect(fromMatrix(m)).toEqual(u);
    });
  });
});

describe('lesson 11: stereographic projection from −1', () => {
  it('puts q at distance tan(θ/4), and −q at −p/|p|²', () => {
    fc.assert(fc.property(unitVec, fc.double({ min: 0.05, max: 2 * Math.PI - 0.05, noNaN: true }), (n, a) => {
      const q = fromAxisAngle(n, a);
      expect(stereographicRadius(q)).toBeCloseTo(Math.tan(a / 4), 9);
      const p = stereographic(q);
      expect(near(stereographic(negate(q)), antipodeImage(p), 1e-9 * (1 + 1 / Math.hypot(p.x, p.y, p.z) ** 2))).toBe(true);
    }));
  });
});

describe('lesson 12: SLERP derived the lecture\'s way', () => {
  const phiU = fc.tuple(fc.double({ min: 0.05, max: Math.PI - 0.05, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }));
  it('α = sin((1−u)φ)/sin φ, β = sin(uφ)/sin φ satisfy both of slide 31\'s conditions, and β² sin²φ = sin² uφ', () => {
    fc.assert(fc.property(phiU, ([phi, u]) => {
      const { alpha, beta } = slerpWeights(phi, u);
      expect(alpha * alpha + beta * beta + 2 * alpha * beta * Math.cos(phi)).toBeCloseTo(1, 12);
      expect(alpha + beta * Math.cos(phi)).toBeCloseTo(Math.cos(u * phi), 12);
      expect(beta * beta * Math.sin(phi) ** 2).toBeCloseTo(Math.sin(u * phi) ** 2, 12);
    }));
  });
  it('slide 32\'s intermediate equation is a slip: at φ = 90° it reads −1 = 0, and the true β does not solve it', () => {
    expect(lectureQuadratic(Math.PI / 2, 0.5, slerpWeights(Math.PI / 2, 0.5).beta)).toBe(-1);
    expect(Math.abs(lectureQuadratic(1, 0.3, slerpWeights(1, 0.3).beta))).toBeGreaterThan(0.1);
  });
  it('α q₀ + β q₁ is the lab\'s direct slerp and q₀ (q₀⁻¹q₁)^u, both taking the long arc when q₀·q₁ < 0', () => {
    const pairs = fc.tuple(unitQuat, unitQuat).filter(([a, b]) => Math.abs(dot(a, b)) < 0.99);
    fc.assert(fc.property(pairs, fc.double({ min: 0, max: 1, noNaN: true }), ([q0, q1], u) => {
      const d = dot(q0, q1);
      const phi = Math.acos(d);
      const { alpha, beta } = slerpWeights(phi, u);
      const blend = quat(alpha * q0.w + beta * q1.w, alpha * q0.x + beta * q1.x, alpha * q0.y + beta * q1.y, alpha * q0.z + beta * q1.z);
      const direct = slerp(q0, q1, u, 'direct');
      const power = multiply(q0, pow(multiply(inverse(q0), q1), u));
      for (const q of [direct, power]) expect(Math.hypot(q.w - blend.w, q.x - blend.x, q.y - blend.y, q.z - blend.z)).toBeLessThan(1e-9);
    }));
    // The long arc: keys 100° apart as rotations, given with q₀·q₁ < 0, turn 260°.
    const q0 = quat(1, 0, 0, 0);
    const q1 = negate(fromAxisAngle(vec3(0, 0, 1), 100 * DEG));
    const half = multiply(q0, pow(multiply(inverse(q0), q1), 0.5));
    expect(toAxisAngle(half).angle / DEG).toBeCloseTo(130, 9);
  });
});

describe('lesson 13: NLERP', () => {
  it('turns as far as the lesson says, lagging in the first half and leading in the second', () => {
    fc.assert(fc.property(fc.double({ min: 5, max: 175, noNaN: true }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (theta, u) => {
      const keys = [{ time: 0, q: quat(1, 0, 0, 0) }, { time: 1, q: fromAxisAngle(vec3(0, 1, 0), theta * DEG) }];
      expect(angleBetween(keys[0]!.q, interpolate(keys, u, 'nlerp')) / DEG).toBeCloseTo(nlerpTurned(theta, u), 9);
      if (u < 0.49) expect(nlerpLead(theta, u)).toBeLessThan(0);
      if (u > 0.51) expect(nlerpLead(theta, u)).toBeGreaterThan(0);
    }));
  });
});

describe('lesson 14: SQUAD is C¹, not C²', () => {
  const { scene } = applySceneInput({ ...severalKeys.preset, lesson: severalKeys.id }, defaultScene(), 0);
  it('keeps its angular velocity continuous at the interior keys, where piecewise SLERP jumps', () => {
    for (const i of [1, 2]) {
      expect(velocityJump(scene, 'squad', i)).toBeLessThan(0.1);
      expect(velocityJump(scene, 'slerp', i)).toBeGreaterThan(10);
    }
  });
  it('still jumps in angular acceleration there', () => {
    for (const i of [1, 2]) expect(accelerationJump(scene, 'squad', i)).toBeGreaterThan(10);
  });
});

describe('lesson 6: the algebra the lesson states', () => {
  it('the conjugate of a product is the product of the conjugates in reverse, and norms multiply', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
      const lhs = conjugate(multiply(a, b));
      const rhs = multiply(conjugate(b), conjugate(a));
      expect(Math.hypot(lhs.w - rhs.w, lhs.x - rhs.x, lhs.y - rhs.y, lhs.z - rhs.z)).toBeLessThan(1e-12);
    }));
    const ij = multiply(quat(0, 1, 0, 0), quat(0, 0, 1, 0));
    const ji = multiply(quat(0, 0, 1, 0), quat(0, 1, 0, 0));
    expect([ij.w, ij.x, ij.y, ij.z].map((c) => c + 0)).toEqual([0, 0, 0, 1]);
    expect([ji.w, ji.x, ji.y, ji.z].map((c) => c + 0)).toEqual([0, 0, 0, -1]);
  });
});

// The statements the lessons correct, each checked against src/math.
describe('statements the lessons correct', () => {
  const cross3 = (a: Vec3, b: Vec3) => vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
  const dot3 = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;

  it('axis-angle: Euler interpolation changes all three angles at once, each linearly, not the rings one after the other', () => {
    const keys = [{ time: 0, angles: [0, 0, 0] as const }, { time: 2, angles: [90 * DEG, 60 * DEG, -30 * DEG] as const }];
    const at = toEuler(interpolateEuler(keys, 0.5, 'XYZ'), 'XYZ').angles;
    expect(at[0]).toBeCloseTo(22.5 * DEG, 12);
    expect(at[1]).toBeCloseTo(15 * DEG, 12);
    expect(at[2]).toBeCloseTo(-7.5 * DEG, 12);
  });

  it('lock-everywhere: extrinsic ABC locks when body A lies along world C; intrinsic ABC when body C lies along world A', () => {
    for (const order of EULER_ORDERS.filter((o) => !isProperEuler(o))) {
      const axis = (letter: string) => vec3(letter === 'X' ? 1 : 0, letter === 'Y' ? 1 : 0, letter === 'Z' ? 1 : 0);
      const [A, , C] = [order[0]!, order[1]!, order[2]!];
      const ext = fromEuler([0.3, Math.PI / 2, 0.7], order, 'extrinsic');
      expect(Math.abs(dot3(rotate(ext, axis(A)), axis(C)))).toBeCloseTo(1, 12);
      const int = fromEuler([0.3, Math.PI / 2, 0.7], order, 'intrinsic');
      expect(Math.abs(dot3(rotate(int, axis(C)), axis(A)))).toBeCloseTo(1, 12);
    }
  });

  it('lock-everywhere: its key 2, locked in XYZ, is 30° from the ZYX lock, the number its text computes', () => {
    expect(KEY2_ZYX_GAP).toBeCloseTo(30, 9);
  });

  it('composition: angles add only about a common axis; the product has the n₁ × n₂ term slide 23 drops', () => {
    fc.assert(
      fc.property(unitVec, unitVec, angle, angle, (n1, n2, t1, t2) => {
        const q = multiply(fromAxisAngle(n1, t1), fromAxisAngle(n2, t2));
        const [s1, c1, s2, c2] = [Math.sin(t1 / 2), Math.cos(t1 / 2), Math.sin(t2 / 2), Math.cos(t2 / 2)];
        const c = cross3(n1, n2);
        expect(q.w).toBeCloseTo(c1 * c2 - s1 * s2 * dot3(n1, n2), 12);
        expect(q.x).toBeCloseTo(n1.x * s1 * c2 + n2.x * c1 * s2 + c.x * s1 * s2, 12);
        expect(q.y).toBeCloseTo(n1.y * s1 * c2 + n2.y * c1 * s2 + c.y * s1 * s2, 12);
        expect(q.z).toBeCloseTo(n1.z * s1 * c2 + n2.z * c1 * s2 + c.z * s1 * s2, 12);
      }),
    );
    // About one axis the angles add; about two axes they do not (90° about x then 90° about y is 120°).
    expect(angleBetween(multiply(fromAxisAngle(vec3(0, 0, 1), 0.4), fromAxisAngle(vec3(0, 0, 1), 0.7)), fromAxisAngle(vec3(0, 0, 1), 1.1))).toBeLessThan(TOL);
    expect(toAxisAngle(multiply(fromAxisAngle(vec3(1, 0, 0), Math.PI / 2), fromAxisAngle(vec3(0, 1, 0), Math.PI / 2))).angle).toBeCloseTo((2 * Math.PI) / 3, 12);
  });

  it('quaternion-rotation: slide 23\'s [cos θ/2, −n sin θ/2] = [cos θ/2, n sin θ/2] is false (it is q̄ = q); (−θ, −n) gives q itself', () => {
    const n = vec3(0, 0.6, 0.8);
    const q = fromAxisAngle(n, 1);
    expect(angleBetween(conjugate(q), q)).toBeGreaterThan(0.9);
    const flipped = fromAxisAngle(vec3(-n.x, -n.y, -n.z), -1);
    expect(Math.max(Math.abs(flipped.w - q.w), Math.abs(flipped.x - q.x), Math.abs(flipped.y - q.y), Math.abs(flipped.z - q.z))).toBeLessThan(TOL);
  });

  it('quaternion-rotation: the invariance proof\'s middle step is [s, −cv]·[0, v] = [c (v·v), s v] (the slide has −c v·v)', () => {
    fc.assert(
      fc.property(vector, fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), (v, s, c) => {
        const middle = multiply(quat(s, -c * v.x, -c * v.y, -c * v.z), quat(0, v.x, v.y, v.z));
        expect(middle.w).toBeCloseTo(c * dot3(v, v), 10);
        expect(middle.x).toBeCloseTo(s * v.x, 10);
        const last = multiply(middle, quat(s, c * v.x, c * v.y, c * v.z));
        expect(last.w).toBeCloseTo(0, 10);
        expect(last.x).toBeCloseTo((s * s + c * c * dot3(v, v)) * v.x, 10);
      }),
    );
  });

  it('double-cover: a closed 360° turn lifts to half a great circle, from q to −q', () => {
    const n = vec3(0, 0, 1);
    const start = fromAxisAngle(n, 0.3);
    const end = multiply(fromAxisAngle(n, 2 * Math.PI), start);
    expect(dot(start, end)).toBeCloseTo(-1, 12);
    // Half-way round the turn, q is a quarter of the circle from both ends.
    const half = multiply(fromAxisAngle(n, Math.PI), start);
    expect(dot(start, half)).toBeCloseTo(0, 12);
  });

  it('sphere: the long arc is a geodesic too, the one direct SLERP follows when q₀·q₁ < 0', () => {
    const q0 = quat(1, 0, 0, 0);
    const q1 = negate(fromAxisAngle(vec3(1, 0, 0), 1));
    expect(dot(q0, q1)).toBeLessThan(0);
    const phi = Math.acos(dot(q0, q1));
    for (const u of [0.25, 0.5, 0.75]) {
      const q = slerp(q0, q1, u, 'direct');
      // On the great circle through q0 and q1, at arc length u·φ from q0 (φ > 90°: the long way).
      expect(Math.acos(Math.min(1, dot(q0, q)))).toBeCloseTo(u * phi, 10);
      expect(q.y).toBeCloseTo(0, 12);
      expect(q.z).toBeCloseTo(0, 12);
    }
    expect(phi).toBeGreaterThan(Math.PI / 2);
  });

  it('slerp-vs-euler: q^u = exp(u log q) = [cos uφ, n sin uφ]', () => {
    const n = vec3(0.48, 0.6, 0.64);
    const phi = 1.1;
    const q = quat(Math.cos(phi), n.x * Math.sin(phi), n.y * Math.sin(phi), n.z * Math.sin(phi));
    for (const u of [0, 0.3, 1, 1.7]) {
      const r = pow(q, u);
      expect(r.w).toBeCloseTo(Math.cos(u * phi), 12);
      expect(r.x).toBeCloseTo(n.x * Math.sin(u * phi), 12);
    }
  });
});
