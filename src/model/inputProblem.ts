// What is wrong with an input, as a message code and its values, so that one problem reads
// in the API's English (the RangeError or TypeError thrown, a contract) and in the page's
// language beside the control or in the link notice. The model throws `inputError(...)`; the
// UI says `errorText(error)`. Both come from the same catalogue message (src/i18n).
import { localDecimals, t, tEnglish, type MessageKey, type MessageValues } from '../i18n';

export interface InputProblem {
  readonly key: MessageKey;
  readonly values: MessageValues;
}

const PROBLEMS = new WeakMap<Error, InputProblem>();

/** A RangeError or TypeError whose message is the problem in English, the problem kept beside it. */
export function inputError<E extends RangeErrorConstructor | TypeErrorConstructor>(kind: E, key: MessageKey, values: MessageValues = {}): InstanceType<E> {
  const error = new kind(tEnglish(key, values)) as InstanceType<E>;
  PROBLEMS.set(error, { key, values });
  return error;
}

export function problemOf(error: unknown): InputProblem | undefined {
  return error instanceof Error ? PROBLEMS.get(error) : undefined;
}

/**
 * A subject as the model names it in English ("keyframes[1].time", "keyframe 2 quaternion",
 * "angle b", "quaternion.w", "time") in the page's language. The forms are the model's own
 * (sceneInput.ts, commands.ts, urlState.ts); anything else is shown as it is.
 */
export function subjectText(what: string): string {
  const listed = /^keyframes\[(\d{1,4})\](?:\.(time|euler|q))?(.*)$/.exec(what);
  if (listed) return t('problem.subject.key', { n: Number(listed[1]) + 1, field: { time: 'time', euler: 'euler', q: 'quaternion' }[listed[2] ?? ''] ?? 'key', part: listed[3]! });
  const linked = /^keyframe (\d{1,4}) (time|Euler angles|quaternion)(.*)$/.exec(what);
  if (linked) return t('problem.subject.key', { n: Number(linked[1]), field: linked[2] === 'Euler angles' ? 'euler' : linked[2]!, part: linked[3]! });
  const plain = /^(time|seed|speed|angle|axis|Euler angles|quaternion)(.*)$/.exec(what);
  if (plain) return t('problem.subject', { field: plain[1] === 'Euler angles' ? 'angles' : plain[1]!, part: plain[2]! });
  return what;
}

/** What the value given was, in the page's language: "an array of 3" is words, the rest is quoted or a type's name. */
function gotText(got: string | number): string | number {
  const array = typeof got === 'string' ? /^an array of (\d+)$/.exec(got) : null;
  return array ? t('problem.array', { count: Number(array[1]) }) : got;
}

/** A problem in the page's language; values named `subject` and `got` are translated too. */
export function problemText(problem: InputProblem): string {
  // The model writes a value as JavaScript does ("1.5"); where the decimal mark is a comma, so is the value's.
  const values = localDecimals(problem.values);
  if (typeof values.subject === 'string') values.subject = subjectText(values.subject);
  if (values.got !== undefined) values.got = gotText(values.got);
  return t(problem.key, values);
}

/** An error's words in the page's language where the model said what it was, else its message. */
export function errorText(error: unknown): string {
  const problem = problemOf(error);
  if (problem) return problemText(problem);
  return error instanceof Error ? error.message : String(error);
}
