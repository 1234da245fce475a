// The range each rig angle is shown in, and fitting a value into it. Ranges follow toEuler
// (src/math/euler.ts): the first and third angles wrap into (−180°, 180°]; the middle angle
// is clamped to [−90°, 90°] (Tait–Bryan) or [0°, 180°] (proper Euler), because past its ends
// the same pose is written with a different first and third angle. Degrees; pure.
import { decimalMark, t } from '../i18n';
import { isProperEuler, type EulerOrder } from '../math';

/** A number as typed back into a field: JavaScript's digits, the locale's decimal mark. */
const typed = (value: number): string => (decimalMark() === ',' ? String(value).replace('.', ',') : String(value));

export interface AngleRange {
  readonly min: number;
  readonly max: number;
  /** 'wrap' for the first and third angles, 'clamp' for the middle one. */
  readonly mode: 'wrap' | 'clamp';
}

export function angleRange(order: EulerOrder, angleIndex: 0 | 1 | 2): AngleRange {
  if (angleIndex !== 1) return { min: -180, max: 180, mode: 'wrap' };
  return isProperEuler(order) ? { min: 0, max: 180, mode: 'clamp' } : { min: -90, max: 90, mode: 'clamp' };
}

/** The value fitted into the range, and a note when it had to change. */
export function fitAngle(value: number, range: AngleRange): { value: number; note: string | null } {
  if (value >= range.min && value <= range.max && !(range.mode === 'wrap' && value === range.min)) {
    return { value, note: null };
  }
  if (range.mode === 'clamp') {
    const clamped = Math.min(range.max, Math.max(range.min, value));
    return { value: clamped, note: t('angle.clamped', { value: typed(clamped), min: typed(range.min), max: typed(range.max) }) };
  }
  const wrapped = value - 360 * Math.ceil((value - 180) / 360);
  const rounded = Number(wrapped.toFixed(9));
  return { value: rounded, note: t('angle.wrapped', { value: typed(rounded) }) };
}
