// A failed import in two languages: the result's `error` is English (window.gimbalLab.importText
// returns it, a contract), and the problem's code and values are kept beside it so the Share
// panel says it in the page's language. Details that come from deep inside a parser (a VRML
// token, a glTF field) stay in English inside the translated frame ("line 3: …").
import { localDecimals, t, tEnglish, type MessageKey, type MessageValues } from '../i18n';

export interface ImportProblem {
  readonly key: MessageKey;
  readonly values: MessageValues;
}

type Failure = { readonly ok: false; readonly error: string; readonly line: number; readonly where?: string };

const PROBLEMS = new WeakMap<object, ImportProblem>();

/** A failed result whose English error is the catalogue's `key` with `values`. */
export function importFailure(key: MessageKey, values: MessageValues, line: number, where?: string): Failure {
  const result: Failure = where === undefined ? { ok: false, error: tEnglish(key, values), line } : { ok: false, error: tEnglish(key, values), line, where };
  PROBLEMS.set(result, { key, values });
  return result;
}

/** `to` says the same problem as `from` (a copy of a failed result). */
export function sameProblem<T extends object>(from: object, to: T): T {
  const problem = PROBLEMS.get(from);
  if (problem) PROBLEMS.set(to, problem);
  return to;
}

/** A failed result's error in the page's language (as written where no problem was kept). */
export function importErrorText(result: { readonly error: string }): string {
  const problem = PROBLEMS.get(result);
  return problem ? t(problem.key, localDecimals(problem.values)) : result.error;
}
