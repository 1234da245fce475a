// The registries the lesson documents name things from: figures (the generic ones of
// ./figures.ts and each built-in lesson's own, with what each holds back) and the question
// makers of the built-in lessons whose questions are too rich for a template.
import { axisAngleParts } from '../axisAngle';
import { compositionParts } from '../composition';
import { doubleCoverParts } from '../doubleCover';
import { eulerOrderParts } from '../eulerOrder';
import { gimbalLockParts } from '../gimbalLock';
import { lockEverywhereParts } from '../lockEverywhere';
import { nlerpParts } from '../nlerp';
import { quaternionAlgebraParts } from '../quaternionAlgebra';
import { quaternionMatrixParts } from '../quaternionMatrix';
import { quaternionRotationParts } from '../quaternionRotation';
import { severalKeysParts } from '../severalKeys';
import { slerpVsEulerParts } from '../slerpVsEuler';
import { sphereParts } from '../sphere';
import { tweeningParts } from '../tweening';
import type { Generator, LessonParts } from '../types';
import { fixedFigure, GENERIC_FIGURES, type FigureSpec } from './figures';
import type { RegistryNames } from './schema';

export interface Registry extends RegistryNames {
  readonly figures: ReadonlyMap<string, FigureSpec>;
  readonly generators: ReadonlySet<string>;
  readonly makers: ReadonlyMap<string, Generator>;
}

const PARTS: readonly LessonParts[] = [
  tweeningParts, eulerOrderParts, gimbalLockParts, lockEverywhereParts, axisAngleParts, quaternionAlgebraParts, quaternionRotationParts,
  compositionParts, doubleCoverParts, quaternionMatrixParts, sphereParts, slerpVsEulerParts, nlerpParts, severalKeysParts,
];

function build(): Registry {
  const figures = new Map<string, FigureSpec>(Object.entries(GENERIC_FIGURES));
  const makers = new Map<string, Generator>();
  for (const parts of PARTS) {
    for (const [name, block] of Object.entries(parts.figures)) {
      if (figures.has(name)) throw new Error(`two figures are registered as ${name}`);
      figures.set(name, fixedFigure(block.make, block.holds));
    }
    for (const [name, make] of Object.entries(parts.generators ?? {})) {
      if (makers.has(name)) throw new Error(`two question makers are registered as ${name}`);
      makers.set(name, make);
    }
  }
  return { figures, makers, generators: new Set(makers.keys()) };
}

/** Every figure and question maker a document may name. */
export const REGISTRY: Registry = build();
