// The lessons in teaching order, following the lecture "Animation and Quaternions" slide by
// slide (each lesson names its slides), with four lessons of our own where the lecture leaves
// an idea implicit: no order escapes the lock, composition, the double cover, and NLERP.
import { axisAngle } from './axisAngle';
import { composition } from './composition';
import { doubleCover } from './doubleCover';
import { eulerOrder } from './eulerOrder';
import { gimbalLock } from './gimbalLock';
import { lockEverywhere } from './lockEverywhere';
import { nlerp } from './nlerp';
import { quaternionAlgebra } from './quaternionAlgebra';
import { quaternionMatrix } from './quaternionMatrix';
import { quaternionRotation } from './quaternionRotation';
import { severalKeys } from './severalKeys';
import { slerpVsEuler } from './slerpVsEuler';
import { sphere } from './sphere';
import { tweening } from './tweening';
import type { Lesson } from './types';

export const LESSONS: readonly Lesson[] = Object.freeze([
  tweening,
  eulerOrder,
  gimbalLock,
  lockEverywhere,
  axisAngle,
  quaternionAlgebra,
  quaternionRotation,
  composition,
  doubleCover,
  quaternionMatrix,
  sphere,
  slerpVsEuler,
  nlerp,
  severalKeys,
]);

export function lessonById(id: string): Lesson | undefined {
  return LESSONS.find((lesson) => lesson.id === id);
}

export function lessonIndex(id: string): number {
  return LESSONS.findIndex((lesson) => lesson.id === id);
}
