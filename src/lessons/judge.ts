// Checking a submitted answer against a question: accepted answers first, then the typical
// mistakes the question knows, then which fields are off. Pure; the lesson panel shows the
// verdict and the unit tests drive it directly. No verdict ever states the value asked for.
import { numberLocale, t } from '../i18n';
import type { Answer, AnswerField, Challenge, Mistake, NumberField } from './types';

export interface Verdict {
  readonly correct: boolean;
  readonly feedback: string;
  /** The misconception of the typical mistake the answer was recognised as, when it names one. */
  readonly misconception?: string;
}

function numberMatches(field: NumberField, given: number, wanted: number): boolean {
  let gap = Math.abs(given - wanted);
  if (field.period !== undefined) {
    const r = ((given - wanted) % field.period + field.period) % field.period;
    gap = Math.min(r, field.period - r);
  }
  return gap <= field.tolerance;
}

function fieldMatches(field: AnswerField, given: number | string | undefined, wanted: number | string | undefined): boolean {
  if (given === undefined || wanted === undefined) return false;
  if (field.kind === 'choice') return given === wanted;
  return typeof given === 'number' && typeof wanted === 'number' && numberMatches(field, given, wanted);
}

/** Ids of the fields where `answer` differs from `target` (fields the target leaves out match anything). */
export function fieldsOff(fields: readonly AnswerField[], answer: Answer, target: Answer): string[] {
  return fields.filter((f) => f.id in target && !fieldMatches(f, answer[f.id], target[f.id])).map((f) => f.id);
}

export function matches(fields: readonly AnswerField[], answer: Answer, target: Answer): boolean {
  return fieldsOff(fields, answer, target).length === 0;
}

/** "a, b and c" in the page's language (Intl.ListFormat). */
function listLabels(labels: string[]): string {
  return new Intl.ListFormat(numberLocale(), { style: 'long', type: 'conjunction' }).format(labels);
}

export function judge(challenge: Challenge, raw: Answer): Verdict {
  const answer = challenge.canonical ? challenge.canonical(raw) : raw;
  const { fields } = challenge;
  if (challenge.solutions.some((s) => matches(fields, answer, s))) {
    return { correct: true, feedback: t('judge.right', { explanation: challenge.explanation }) };
  }
  const comment = challenge.comment ? ` ${challenge.comment(raw)}` : '';
  const mistake = challenge.mistakes.find((m) => matches(fields, answer, m.answer));
  if (mistake) {
    const feedback = t('judge.mistake', { feedback: mistake.feedback, comment });
    return mistake.misconception ? { correct: false, feedback, misconception: mistake.misconception } : { correct: false, feedback };
  }
  // Compare with the accepted answer it comes closest to, and name what is off.
  const offs = challenge.solutions.map((s) => fieldsOff(fields, answer, s));
  const fewest = offs.reduce((a, b) => (b.length < a.length ? b : a));
  const labels = fewest.map((id) => fields.find((f) => f.id === id)!.label);
  const right = fields.length - fewest.length;
  return { correct: false, feedback: t('judge.off', { labels: listLabels(labels), count: labels.length, right, comment }) };
}

/**
 * The mistakes worth listing: those that differ from every accepted answer and from the
 * mistakes before them (a computed slip can coincide with the right answer for some numbers).
 */
export function distinctMistakes(fields: readonly AnswerField[], solutions: readonly Answer[], mistakes: readonly Mistake[]): Mistake[] {
  const kept: Mistake[] = [];
  for (const m of mistakes) {
    if (solutions.some((s) => matches(fields, m.answer, s)) || kept.some((k) => matches(fields, m.answer, k.answer))) continue;
    kept.push(m);
  }
  return kept;
}
