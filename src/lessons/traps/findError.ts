// "Find the error": a short derivation with numbered lines, with this question's numbers, in
// which one line is false the way a lecture slide is (slide 21's sign, slide 23's θ and −θ,
// its angle sum and invariance proof, slide 26's slip). The student names the first false line
// and gives the number that line should have said. Lines before and after it are true, or
// follow from it by arithmetic.
import type { SceneInput } from '../../model/sceneInput';
import { choiceField, numberField } from '../format';
import { distinctMistakes } from '../judge';
import type { Random } from '../random';
import type { WithheldFact } from '../../model/lessonSession';
import { list, p, type Answer, type Challenge, type NumberField, type TextBlock } from '../types';

export interface Derivation {
  /** What is derived, with the question's numbers. */
  readonly intro: string;
  /** The lines, each one sentence with inline TeX; `wrong` is the first false one. */
  readonly lines: readonly string[];
  readonly wrong: number;
  /** Lines after `wrong` that only carry its error on (true arithmetic from a false line). */
  readonly carried?: readonly number[];
  /** What the student is asked to give as the corrected value, as a question ("what should … be?"). */
  readonly ask: string;
  readonly fix: NumberField;
  /** The corrected value, then any other value that is as right (e.g. −θ and 360° − θ). */
  readonly values: readonly number[];
  /** Wrong values with the right line, each with what it is. */
  readonly slips: readonly { readonly value: number; readonly feedback: string }[];
  /** Why the line is false, without the value. */
  readonly why: string;
  readonly hints: readonly string[];
  /** The worked solution with these numbers. */
  readonly working: readonly TextBlock[];
  readonly reveal?: SceneInput;
  readonly withhold?: readonly WithheldFact[];
}

export const LINE_FIELD = 'line';
export const FIX_FIELD = 'fix';

/** Where `wrong` lands among the true lines: `fixed` lines keep their place at the start; the rest may be dropped. */
export function arrange(random: Random, fixed: readonly string[], optional: readonly string[], wrong: string, after: readonly string[] = []): { lines: string[]; wrong: number; carried: number[] } {
  const kept = optional.filter(() => random.next() < 0.6);
  const lines = [...fixed, ...kept, wrong, ...after];
  const index = fixed.length + kept.length;
  return { lines, wrong: index, carried: after.map((_, i) => index + 1 + i) };
}

export function findErrorChallenge(d: Derivation): Challenge {
  const lineOptions = d.lines.map((_, i) => [String(i + 1), `Line ${i + 1}`] as const);
  const fields = [choiceField(LINE_FIELD, 'First wrong line', lineOptions), { ...d.fix, id: FIX_FIELD }];
  const line = String(d.wrong + 1);
  const solutions: Answer[] = d.values.map((value) => ({ [LINE_FIELD]: line, [FIX_FIELD]: value }));
  const right = d.values[0]!;
  const mistakes = [
    ...d.slips.map((s) => ({ answer: { [LINE_FIELD]: line, [FIX_FIELD]: s.value }, feedback: s.feedback })),
    ...d.lines.flatMap((_, i) => {
      if (i === d.wrong) return [];
      const carried = d.carried?.includes(i) ?? false;
      const feedback = carried
        ? `Line ${i + 1} is false, but only because it carries on an error made earlier: its own step is right. Look for the first line that does not hold.`
        : i < d.wrong
          ? `Line ${i + 1} holds: check it once more with the numbers. The first false line comes later.`
          : `Line ${i + 1} holds on its own, but there is a false line before it.`;
      return [{ answer: { [LINE_FIELD]: String(i + 1), [FIX_FIELD]: right }, feedback }];
    }),
  ];
  return {
    question: [p(d.intro), list(...d.lines.map((text, i) => `Line ${i + 1}: ${text}`)), p(`Which line is the first that is wrong? ${d.ask}`)],
    fields,
    solutions,
    mistakes: distinctMistakes(fields, solutions, mistakes),
    explanation: d.why,
    hints: d.hints,
    working: d.working,
    ...(d.reveal ? { reveal: d.reveal } : {}),
    ...(d.withhold ? { withhold: d.withhold } : {}),
  };
}

/** A number field for the corrected value (its id is set by findErrorChallenge). */
export const fixField = (label: string, tolerance: number, unit?: string, period?: number): NumberField => numberField(FIX_FIELD, label, tolerance, unit, period);
