// The concept check: the lecture's ideas an item may test, and the known
// misconceptions its wrong options stand for. Pure data: no DOM, no storage. The titles are
// in the page's language; the misconceptions are the teacher's notes, in English.
import { t } from '../i18n';

export const CONCEPT_IDS = [
  'euler-order', 'frames', 'lock', 'double-cover', 'rotation-direction',
  'half-angle', 'quat-matrix', 'interpolation-path', 'smoothness', 'vrml-keys',
] as const;
export type ConceptId = (typeof CONCEPT_IDS)[number];

export interface Concept {
  readonly id: ConceptId;
  readonly title: string;
  /** Lessons (by id, src/lessons/catalogue.ts) that teach it, in teaching order. */
  readonly lessons: readonly string[];
}

export const CONCEPTS: readonly Concept[] = Object.freeze([
  { id: 'euler-order', title: t('concept.euler-order'), lessons: ['euler-order', 'composition'] },
  { id: 'frames', title: t('concept.frames'), lessons: ['euler-order'] },
  { id: 'lock', title: t('concept.lock'), lessons: ['gimbal-lock', 'lock-everywhere'] },
  { id: 'double-cover', title: t('concept.double-cover'), lessons: ['double-cover', 'sphere'] },
  { id: 'rotation-direction', title: t('concept.rotation-direction'), lessons: ['quaternion-rotation', 'composition'] },
  { id: 'half-angle', title: t('concept.half-angle'), lessons: ['axis-angle', 'quaternion-rotation'] },
  { id: 'quat-matrix', title: t('concept.quat-matrix'), lessons: ['quaternion-matrix'] },
  { id: 'interpolation-path', title: t('concept.interpolation-path'), lessons: ['slerp-vs-euler', 'nlerp', 'sphere'] },
  { id: 'smoothness', title: t('concept.smoothness'), lessons: ['several-keys'] },
  { id: 'vrml-keys', title: t('concept.vrml-keys'), lessons: ['tweening'] },
]);

export function conceptById(id: ConceptId): Concept {
  return CONCEPTS.find((c) => c.id === id)!;
}

/** The misconceptions a distractor may stand for, each in the words a teacher would use. */
export const MISCONCEPTIONS = {
  'rotations-commute': 'The order of two rotations does not matter.',
  'order-size-independent': 'The order matters just as much for tiny turns as for large ones.',
  'frames-same': 'Turning about the body’s moved axes is the same as turning about the fixed ones.',
  'frames-unrelated': 'Intrinsic and extrinsic sequences cannot describe the same orientation.',
  'inverse-confusion': 'Changing frames negates the angles.',
  'lock-mechanical': 'Gimbal lock is a mechanical failure of the device.',
  'lock-unreachable': 'In gimbal lock some orientations cannot be reached at all.',
  'no-singularity': 'Three angles always give three independent directions of turning.',
  'order-escapes-lock': 'Some order of the three angles has no gimbal lock.',
  'lock-fixed-angle': 'Every order locks at the same middle angle.',
  'q-minus-q-differ': 'q and −q are different orientations.',
  'sign-breaks-unit': 'Negating a unit quaternion makes it something other than a rotation.',
  'full-turn-identity': 'A 360° turn brings the quaternion back to itself.',
  'full-turn-zero': 'A full turn cancels out to a zero quaternion.',
  'full-turn-conjugate': 'A full turn conjugates the quaternion.',
  'sandwich-same': 'q v q̄ and q̄ v q turn the same way.',
  'sandwich-doubles': 'Swapping the factors of q v q̄ doubles the turn.',
  'sandwich-invalid': 'q̄ v q does not rotate at all.',
  'composition-reading-order': 'The first rotation is written first in the product.',
  'composition-sum': 'Rotations compose by adding their quaternions.',
  'whole-angle': 'The angle inside the quaternion is the whole turn angle.',
  'half-again': 'The angle is halved or doubled once more when the quaternion is applied.',
  'matrix-rows': 'With column vectors, the axes’ images are the rows of the matrix.',
  'matrix-unmoved': 'A turn about one axis leaves the matrix columns in place.',
  'matrix-components': 'The matrix holds the quaternion’s components.',
  'conjugate-same': 'q̄ gives the same matrix as q.',
  'scale-same': 'Any multiple of a quaternion is the same unit rotation.',
  'euler-shortest': 'Interpolating Euler angles is the shortest path.',
  'euler-same-path': 'Euler interpolation and SLERP follow the same path.',
  'path-independent': 'Every method between two keys turns equally far.',
  'nlerp-path-differs': 'NLERP and SLERP follow different paths.',
  'nlerp-same-speed': 'NLERP and SLERP are the same motion.',
  'nlerp-speed-reversed': 'NLERP is faster near the keys than in the middle.',
  'slerp-smooth': 'Piecewise SLERP is smooth across keys.',
  'stops-at-keys': 'The motion stops at every key.',
  'squad-kinks': 'No interpolation passes smoothly through keys.',
  'squad-approximates': 'SQUAD only approaches its keys, like a B-spline.',
  'keys-seconds': 'VRML keys are times in seconds.',
  'keys-even': 'Keys share the cycle evenly whatever their values.',
  'keys-cycles': 'Each key lasts one cycleInterval.',
} as const;
export type MisconceptionId = keyof typeof MISCONCEPTIONS;
