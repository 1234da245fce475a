// The lessons in teaching order, following the lecture (see DESIGN.md, "Lessons follow the seed").
import { axisAngle } from './axisAngle';
import { eulerOrder } from './eulerOrder';
import { gimbalLock } from './gimbalLock';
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
  axisAngle,
  quaternionAlgebra,
  quaternionRotation,
  quaternionMatrix,
  sphere,
  slerpVsEuler,
  severalKeys,
]);

export function lessonById(id: string): Lesson | undefined {
  return LESSONS.find((lesson) => lesson.id === id);
}

export function lessonIndex(id: string): number {
  return LESSONS.findIndex((lesson) => lesson.id === id);
}
