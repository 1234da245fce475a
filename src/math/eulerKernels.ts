/**
 * Straight-line Euler kernels, one per (order, frame) slot (order index · 2 + extrinsic, in
 * EULER_ORDERS order): the method described at fromEuler and toEuler in `./euler.ts`, with
 * the slot's axes I, J, K, parity p and frame written in (mechanically; keep all 24 pairs in
 * step). Extrinsic 'ABC' (a, b, c) is evaluated as intrinsic 'CBA' (c, b, a); for proper
 * orders K is the axis that neither rotation uses, e_I e_J = p · e_K.
 *
 * fromEuler: (ca + sa e_I)(cb + sb e_J)(cc + sc e_K) (K = I for proper orders).
 * toEuler: with qk = p · q_K, Tait–Bryan pairs s = (w + qj, qi + qk) = P(cos σ, sin σ) and
 * d = (w − qj, qi − qk) = M(cos δ, sin δ), P, M = cos(b/2) ± sin(b/2); proper pairs
 * s = (w, qi) = cos(b/2)(cos σ, sin σ), d = (qj, qk) = sin(b/2)(cos δ, sin δ); σ, δ = the
 * half-sum and half-difference of the outer angles (of a and p·c for Tait–Bryan). The middle
 * angle comes from S = |s|², D = |d|² (S − D = 4(w·qj + qi·qk) for Tait–Bryan, without
 * cancellation), the outer angles σ ± δ from the arguments of s·d and s·conj(d).
 * Each kernel is small enough for V8 to inline (under 460 bytes of bytecode), so a call site
 * that keeps to one order and frame runs straight-line code, with no per-axis branches.
 * Internal to the math module: use fromEuler and toEuler.
 */
import type { Angles, Quat } from './types';
import { checkRotation } from './validate';

/**
 * GIMBAL_LOCK_EPSILON of `./euler.ts` (kept here to avoid an import cycle). The kernels
 * write it, π and π/2 as literals: a bundler turns module constants into `var`s, which
 * V8 then reloads on every call.
 */
const EPS = 1e-7;

type FromKernel = (a0: number, a1: number, a2: number) => Quat;
type ToKernel = (q: Quat) => { angles: Angles; gimbalLock: boolean };

/** atan2 with the result in (−π, π]: atan2(−0, x < 0) gives −π, which is folded to π. */
function atan2Open(y: number, x: number): number {
  const a = Math.atan2(y, x);
  return a === -Math.PI ? Math.PI : a;
}

/** −angle for an angle in (−π, π], kept in (−π, π]. */
function negOpen(angle: number): number {
  return angle !== Math.PI ? -angle : Math.PI;
}

/** sign · angle for an angle in (−π, π], kept in (−π, π]. */
function reflect(sign: number, angle: number): number {
  return sign > 0 || angle !== Math.PI ? sign * angle : Math.PI;
}

/**
 * Inside the lock band only 2σ (band +1) or 2δ (band −1) is determined: the argument of
 * (s1 + i s2)² or (d1 + i d2)². Returns the angle that carries it, which is returned first
 * (the third is 0). The sequence evaluated runs reversed for extrinsic frames, so there it
 * is that sequence's third angle (its first is the one set to 0), reflected as it needs.
 */
function locked(
  proper: boolean, parity: number, extrinsic: boolean, middle: number,
  s1: number, s2: number, d1: number, d2: number,
): number {
  const band = proper ? (Math.abs(middle) < EPS ? 1 : -1) : (middle > 0 ? 1 : -1);
  const determined = band > 0 ? atan2Open(2 * s1 * s2, s1 * s1 - s2 * s2) : atan2Open(2 * d1 * d2, d1 * d1 - d2 * d2);
  if (!extrinsic) return determined;
  return proper ? reflect(band, determined) : reflect(parity * band, determined);
}

/** The result inside the lock band (out of line: rare): first angle as above, third 0. */
function lockedAngles(
  proper: boolean, parity: number, extrinsic: boolean, middle: number,
  s1: number, s2: number, d1: number, d2: number,
): { angles: Angles; gimbalLock: boolean } {
  return { angles: [locked(proper, parity, extrinsic, middle, s1, s2, d1, d2), middle, 0], gimbalLock: true };
}

/**
 * Zero, non-finite, or so small or large that S·D would under- or overflow (out of line:
 * rare): RangeError for the first two, else the slot's kernel on q/‖q‖.
 */
function rescaled(q: Quat, slot: number): { angles: Angles; gimbalLock: boolean } {
  checkRotation('toEuler', 'q', q);
  const n = Math.hypot(q.w, q.x, q.y, q.z);
  return TO_EULER[slot]!({ w: q.w / n, x: q.x / n, y: q.y / n, z: q.z / n });
}

/** XYZ intrinsic. */
function fromXYZi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc - sa * sb * sc;
  const vi = sa * cb * cc + ca * sb * sc;
  const vj = ca * sb * cc - sa * cb * sc;
  const vk = ca * cb * sc + sa * sb * cc;
  return { w, x: vi, y: vj, z: vk };
}

/** XYZ intrinsic. */
function toXYZi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.y, qk = q.z;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 0);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, 1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** XYZ extrinsic. */
function fromXYZe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc + sa * sb * sc;
  const vi = sa * cb * cc - ca * sb * sc;
  const vj = ca * sb * cc + sa * cb * sc;
  const vk = ca * cb * sc - sa * sb * cc;
  return { w, x: vk, y: vj, z: vi };
}

/** XYZ extrinsic. */
function toXYZe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.y, qk = -q.x;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 1);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, -1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = negOpen(diff);
  return { angles: [third, middle, first], gimbalLock: false };
}

/** XZY intrinsic. */
function fromXZYi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc + sa * sb * sc;
  const vi = sa * cb * cc - ca * sb * sc;
  const vj = ca * sb * cc + sa * cb * sc;
  const vk = ca * cb * sc - sa * sb * cc;
  return { w, x: vi, y: vk, z: vj };
}

/** XZY intrinsic. */
function toXZYi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.z, qk = -q.y;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 2);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, -1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = negOpen(diff);
  return { angles: [first, middle, third], gimbalLock: false };
}

/** XZY extrinsic. */
function fromXZYe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc - sa * sb * sc;
  const vi = sa * cb * cc + ca * sb * sc;
  const vj = ca * sb * cc - sa * cb * sc;
  const vk = ca * cb * sc + sa * sb * cc;
  return { w, x: vk, y: vi, z: vj };
}

/** XZY extrinsic. */
function toXZYe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.z, qk = q.x;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 3);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, 1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** YXZ intrinsic. */
function fromYXZi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc + sa * sb * sc;
  const vi = sa * cb * cc - ca * sb * sc;
  const vj = ca * sb * cc + sa * cb * sc;
  const vk = ca * cb * sc - sa * sb * cc;
  return { w, x: vj, y: vi, z: vk };
}

/** YXZ intrinsic. */
function toYXZi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.x, qk = -q.z;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 4);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, -1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = negOpen(diff);
  return { angles: [first, middle, third], gimbalLock: false };
}

/** YXZ extrinsic. */
function fromYXZe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc - sa * sb * sc;
  const vi = sa * cb * cc + ca * sb * sc;
  const vj = ca * sb * cc - sa * cb * sc;
  const vk = ca * cb * sc + sa * sb * cc;
  return { w, x: vj, y: vk, z: vi };
}

/** YXZ extrinsic. */
function toYXZe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.x, qk = q.y;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 5);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, 1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** YZX intrinsic. */
function fromYZXi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc - sa * sb * sc;
  const vi = sa * cb * cc + ca * sb * sc;
  const vj = ca * sb * cc - sa * cb * sc;
  const vk = ca * cb * sc + sa * sb * cc;
  return { w, x: vk, y: vi, z: vj };
}

/** YZX intrinsic. */
function toYZXi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.z, qk = q.x;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 6);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, 1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** YZX extrinsic. */
function fromYZXe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc + sa * sb * sc;
  const vi = sa * cb * cc - ca * sb * sc;
  const vj = ca * sb * cc + sa * cb * sc;
  const vk = ca * cb * sc - sa * sb * cc;
  return { w, x: vi, y: vk, z: vj };
}

/** YZX extrinsic. */
function toYZXe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.z, qk = -q.y;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 7);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, -1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = negOpen(diff);
  return { angles: [third, middle, first], gimbalLock: false };
}

/** ZXY intrinsic. */
function fromZXYi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc - sa * sb * sc;
  const vi = sa * cb * cc + ca * sb * sc;
  const vj = ca * sb * cc - sa * cb * sc;
  const vk = ca * cb * sc + sa * sb * cc;
  return { w, x: vj, y: vk, z: vi };
}

/** ZXY intrinsic. */
function toZXYi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.x, qk = q.y;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 8);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, 1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** ZXY extrinsic. */
function fromZXYe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc + sa * sb * sc;
  const vi = sa * cb * cc - ca * sb * sc;
  const vj = ca * sb * cc + sa * cb * sc;
  const vk = ca * cb * sc - sa * sb * cc;
  return { w, x: vj, y: vi, z: vk };
}

/** ZXY extrinsic. */
function toZXYe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.x, qk = -q.z;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 9);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, -1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = negOpen(diff);
  return { angles: [third, middle, first], gimbalLock: false };
}

/** ZYX intrinsic. */
function fromZYXi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc + sa * sb * sc;
  const vi = sa * cb * cc - ca * sb * sc;
  const vj = ca * sb * cc + sa * cb * sc;
  const vk = ca * cb * sc - sa * sb * cc;
  return { w, x: vk, y: vj, z: vi };
}

/** ZYX intrinsic. */
function toZYXi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.y, qk = -q.x;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 10);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, -1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = negOpen(diff);
  return { angles: [first, middle, third], gimbalLock: false };
}

/** ZYX extrinsic. */
function fromZYXe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = ca * cb * cc - sa * sb * sc;
  const vi = sa * cb * cc + ca * sb * sc;
  const vj = ca * sb * cc - sa * cb * sc;
  const vk = ca * cb * sc + sa * sb * cc;
  return { w, x: vi, y: vj, z: vk };
}

/** ZYX extrinsic. */
function toZYXe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.y, qk = q.z;
  const s1 = w + qj, s2 = qi + qk, d1 = w - qj, d2 = qi - qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 11);
  const r = Math.sqrt(S * D);
  const middle = Math.atan((2 * (w * qj + qi * qk)) / r);
  if (Math.abs(Math.abs(middle) - Math.PI / 2) < 1e-7) return lockedAngles(false, 1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** XYX intrinsic. */
function fromXYXi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = sb * (sa * cc - ca * sc);
  return { w, x: vi, y: vj, z: vk };
}

/** XYX intrinsic. */
function toXYXi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.y, qk = q.z;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 12);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, 1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** XYX extrinsic. */
function fromXYXe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = sb * (sa * cc - ca * sc);
  return { w, x: vi, y: vj, z: vk };
}

/** XYX extrinsic. */
function toXYXe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.y, qk = q.z;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 13);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, 1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** XZX intrinsic. */
function fromXZXi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = -sb * (sa * cc - ca * sc);
  return { w, x: vi, y: vk, z: vj };
}

/** XZX intrinsic. */
function toXZXi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.z, qk = -q.y;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 14);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, -1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** XZX extrinsic. */
function fromXZXe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = -sb * (sa * cc - ca * sc);
  return { w, x: vi, y: vk, z: vj };
}

/** XZX extrinsic. */
function toXZXe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.x, qj = q.z, qk = -q.y;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 15);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, -1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** YXY intrinsic. */
function fromYXYi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = -sb * (sa * cc - ca * sc);
  return { w, x: vj, y: vi, z: vk };
}

/** YXY intrinsic. */
function toYXYi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.x, qk = -q.z;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 16);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, -1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** YXY extrinsic. */
function fromYXYe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = -sb * (sa * cc - ca * sc);
  return { w, x: vj, y: vi, z: vk };
}

/** YXY extrinsic. */
function toYXYe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.x, qk = -q.z;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 17);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, -1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** YZY intrinsic. */
function fromYZYi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = sb * (sa * cc - ca * sc);
  return { w, x: vk, y: vi, z: vj };
}

/** YZY intrinsic. */
function toYZYi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.z, qk = q.x;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 18);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, 1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** YZY extrinsic. */
function fromYZYe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = sb * (sa * cc - ca * sc);
  return { w, x: vk, y: vi, z: vj };
}

/** YZY extrinsic. */
function toYZYe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.y, qj = q.z, qk = q.x;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 19);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, 1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** ZXZ intrinsic. */
function fromZXZi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = sb * (sa * cc - ca * sc);
  return { w, x: vj, y: vk, z: vi };
}

/** ZXZ intrinsic. */
function toZXZi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.x, qk = q.y;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 20);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, 1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** ZXZ extrinsic. */
function fromZXZe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = sb * (sa * cc - ca * sc);
  return { w, x: vj, y: vk, z: vi };
}

/** ZXZ extrinsic. */
function toZXZe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.x, qk = q.y;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 21);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, 1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** ZYZ intrinsic. */
function fromZYZi(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a0, hb = 0.5 * a1, hc = 0.5 * a2;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = -sb * (sa * cc - ca * sc);
  return { w, x: vk, y: vj, z: vi };
}

/** ZYZ intrinsic. */
function toZYZi(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.y, qk = -q.x;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 22);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, -1, false, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [first, middle, third], gimbalLock: false };
}

/** ZYZ extrinsic. */
function fromZYZe(a0: number, a1: number, a2: number): Quat {
  const ha = 0.5 * a2, hb = 0.5 * a1, hc = 0.5 * a0;
  const ca = Math.cos(ha), sa = Math.sin(ha), cb = Math.cos(hb), sb = Math.sin(hb), cc = Math.cos(hc), sc = Math.sin(hc);
  const w = cb * (ca * cc - sa * sc);
  const vi = cb * (sa * cc + ca * sc);
  const vj = sb * (ca * cc + sa * sc);
  const vk = -sb * (sa * cc - ca * sc);
  return { w, x: vk, y: vj, z: vi };
}

/** ZYZ extrinsic. */
function toZYZe(q: Quat): { angles: Angles; gimbalLock: boolean } {
  const w = q.w, qi = q.z, qj = q.y, qk = -q.x;
  const s1 = w, s2 = qi, d1 = qj, d2 = qk;
  const S = s1 * s1 + s2 * s2, D = d1 * d1 + d2 * d2;
  if (!(S + D > 1e-150 && S + D < 1e150)) return rescaled(q, 23);
  const r = Math.sqrt(S * D);
  const middle = Math.atan2(2 * r, S - D);
  if (Math.abs(middle) < 1e-7 || Math.abs(middle - Math.PI) < 1e-7) return lockedAngles(true, -1, true, middle, s1, s2, d1, d2);
  const first = atan2Open(s1 * d2 + s2 * d1, s1 * d1 - s2 * d2);
  const diff = atan2Open(s2 * d1 - s1 * d2, s1 * d1 + s2 * d2);
  const third = diff;
  return { angles: [third, middle, first], gimbalLock: false };
}

/** fromEuler kernels by slot (order index · 2 + extrinsic). */
export const FROM_EULER: readonly FromKernel[] = Object.freeze([
  fromXYZi, fromXYZe,
  fromXZYi, fromXZYe,
  fromYXZi, fromYXZe,
  fromYZXi, fromYZXe,
  fromZXYi, fromZXYe,
  fromZYXi, fromZYXe,
  fromXYXi, fromXYXe,
  fromXZXi, fromXZXe,
  fromYXYi, fromYXYe,
  fromYZYi, fromYZYe,
  fromZXZi, fromZXZe,
  fromZYZi, fromZYZe,
]);

/** toEuler kernels by slot (order index · 2 + extrinsic). */
export const TO_EULER: readonly ToKernel[] = Object.freeze([
  toXYZi, toXYZe,
  toXZYi, toXZYe,
  toYXZi, toYXZe,
  toYZXi, toYZXe,
  toZXYi, toZXYe,
  toZYXi, toZYXe,
  toXYXi, toXYXe,
  toXZXi, toXZXe,
  toYXYi, toYXYe,
  toYZYi, toYZYe,
  toZXZi, toZXZe,
  toZYZi, toZYZe,
]);
